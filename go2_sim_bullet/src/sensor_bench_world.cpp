#include <go2_sim_bullet/sensor_bench_world.h>

#include <cmath>
#include <random>

namespace go2_sim_bullet {

std::vector<Eigen::Isometry3d> freeSensorPoses(const World& world, int count, double height_m,
                                               double clearance_m, std::uint32_t seed) {
  std::vector<Eigen::Isometry3d> poses;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  // Distance test against each object's footprint (oriented rectangle; the
  // bounding square for cylinders).
  auto clear = [&](const Eigen::Vector2d& p) {
    for (const WorldObject& o : world.objects) {
      const Eigen::Vector2d d = Eigen::Rotation2Dd(-o.yaw_rad) * (p - o.centre_m.head<2>());
      const Eigen::Vector2d gap = d.cwiseAbs() - 0.5 * o.size_m.head<2>();
      if (gap.x() < clearance_m && gap.y() < clearance_m)
        return false;
    }
    return true;
  };
  for (int i = 0; static_cast<int>(poses.size()) < count && i < 1000 * count; ++i) {
    const Eigen::Vector2d p(world.min_x_m + (world.max_x_m - world.min_x_m) * u01(rng),
                            world.min_y_m + (world.max_y_m - world.min_y_m) * u01(rng));
    const double yaw = 2 * M_PI * u01(rng);
    if (!clear(p))
      continue;
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = Eigen::Vector3d(p.x(), p.y(), height_m);
    T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).matrix();
    poses.push_back(T);
  }
  return poses;
}

}  // namespace go2_sim_bullet
