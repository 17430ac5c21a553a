#include "s2_recording.h"

#include <go2_params/package_path.h>
#include <go2_sim_bullet/camera_model.h>
#include <go2_sim_bullet/lidar_model.h>
#include <go2_sim_bullet/ray_caster.h>
#include <go2_sim_bullet/robot_model.h>
#include <go2_sim_bullet/scenario_loader.h>
#include <go2_sim_bullet/sensor_bench_world.h>
#include <go2_sim_bullet/trot_controller.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>
#include <utility>

namespace go2_mapping_bench {
namespace {

// Pose of a link fixed to the base (sensor frames), from the URDF.
Eigen::Isometry3d baseToLink(const go2_sim_bullet::RobotModel& model, const std::string& link) {
  const int i = model.linkIndex(link);
  if (i < 0)
    throw std::runtime_error("URDF has no link '" + link + "'");
  return model.linkPoseInRoot(i, Eigen::VectorXd::Zero(model.numActuated()));
}

class Grid {
 public:
  Grid(const go2_sim_bullet::World& w, double res_m, double clearance_m)
      : x0_(w.min_x_m), y0_(w.min_y_m), res_(res_m) {
    nx_ = std::max(1, int(std::ceil((w.max_x_m - w.min_x_m) / res_m)));
    ny_ = std::max(1, int(std::ceil((w.max_y_m - w.min_y_m) / res_m)));
    free_.assign(size_t(nx_) * size_t(ny_), 0);
    for (int j = 0; j < ny_; ++j) {
      for (int i = 0; i < nx_; ++i) {
        const Eigen::Vector2d p = centre(i, j);
        bool clear = true;
        // Same footprint test as go2_sim_bullet::freeSensorPoses (oriented
        // rectangle; bounding square for cylinders).
        for (const auto& o : w.objects) {
          const Eigen::Vector2d d = Eigen::Rotation2Dd(-o.yaw_rad) * (p - o.centre_m.head<2>());
          const Eigen::Vector2d gap = d.cwiseAbs() - 0.5 * o.size_m.head<2>();
          if (gap.x() < clearance_m && gap.y() < clearance_m) {
            clear = false;
            break;
          }
        }
        free_[index(i, j)] = clear ? 1 : 0;
      }
    }
  }
  int nx() const { return nx_; }
  int ny() const { return ny_; }
  size_t size() const { return free_.size(); }
  size_t index(int i, int j) const { return size_t(j) * size_t(nx_) + size_t(i); }
  bool inside(int i, int j) const { return i >= 0 && j >= 0 && i < nx_ && j < ny_; }
  bool isFree(int i, int j) const { return inside(i, j) && free_[index(i, j)] != 0; }
  bool isFree(size_t c) const { return free_[c] != 0; }
  Eigen::Vector2d centre(int i, int j) const {
    return {x0_ + (i + 0.5) * res_, y0_ + (j + 0.5) * res_};
  }
  Eigen::Vector2d centre(size_t c) const { return centre(int(c % size_t(nx_)), int(c / nx_)); }
  std::pair<int, int> cellOf(const Eigen::Vector2d& p) const {
    return {int(std::floor((p.x() - x0_) / res_)), int(std::floor((p.y() - y0_) / res_))};
  }
  // Free cell nearest to p (brute force; the grid is small), or size() if none.
  size_t nearestFree(const Eigen::Vector2d& p) const {
    size_t best = size();
    double best_d = std::numeric_limits<double>::infinity();
    for (size_t c = 0; c < size(); ++c) {
      if (!isFree(c))
        continue;
      const double d = (centre(c) - p).squaredNorm();
      if (d < best_d) {
        best_d = d;
        best = c;
      }
    }
    return best;
  }
  // Every sample of the segment (res/4 apart) lies in a free cell.
  bool lineOfSight(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
    const double len = (b - a).norm();
    const int n = std::max(1, int(std::ceil(len / (0.25 * res_))));
    for (int k = 0; k <= n; ++k) {
      const auto [i, j] = cellOf(a + (b - a) * (double(k) / n));
      if (!isFree(i, j))
        return false;
    }
    return true;
  }
  // Dijkstra (8-connected, no corner cutting) from `src`: distances [m] and parents.
  void dijkstra(size_t src, std::vector<double>* dist, std::vector<size_t>* parent) const {
    dist->assign(size(), std::numeric_limits<double>::infinity());
    parent->assign(size(), size());
    using Item = std::pair<double, size_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
    (*dist)[src] = 0;
    open.push({0.0, src});
    while (!open.empty()) {
      const auto [d, c] = open.top();
      open.pop();
      if (d > (*dist)[c])
        continue;
      const int i = int(c % size_t(nx_)), j = int(c / nx_);
      for (int dj = -1; dj <= 1; ++dj) {
        for (int di = -1; di <= 1; ++di) {
          if ((di == 0 && dj == 0) || !isFree(i + di, j + dj))
            continue;
          if (di != 0 && dj != 0 && (!isFree(i + di, j) || !isFree(i, j + dj)))
            continue;
          const size_t n = index(i + di, j + dj);
          const double nd = d + res_ * ((di != 0 && dj != 0) ? M_SQRT2 : 1.0);
          if (nd < (*dist)[n]) {
            (*dist)[n] = nd;
            (*parent)[n] = c;
            open.push({nd, n});
          }
        }
      }
    }
  }

 private:
  double x0_, y0_, res_;
  int nx_ = 0, ny_ = 0;
  std::vector<uint8_t> free_;
};

double wrapAngle(double a) {
  return std::atan2(std::sin(a), std::cos(a));
}

Eigen::Isometry3d baseTransform(const BasePose& p, double height_m) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(p.x_m, p.y_m, height_m);
  T.linear() = Eigen::AngleAxisd(p.yaw_rad, Eigen::Vector3d::UnitZ()).matrix();
  return T;
}

}  // namespace

std::vector<BasePose> freeSpaceWalk(const go2_sim_bullet::World& world, const BasePose& start,
                                    const WalkOptions& opt, WalkInfo* info) {
  const Grid grid(world, opt.grid_m, opt.clearance_m);
  WalkInfo local;
  for (size_t c = 0; c < grid.size(); ++c)
    local.free_cells += grid.isFree(c) ? 1 : 0;
  const Eigen::Vector2d start_xy(start.x_m, start.y_m);
  size_t cur = grid.nearestFree(start_xy);
  if (cur == grid.size())
    throw std::runtime_error("freeSpaceWalk: no free cell in the world");
  std::vector<double> dist;
  std::vector<size_t> parent;
  grid.dijkstra(cur, &dist, &parent);
  for (double d : dist)
    local.reachable_cells += std::isfinite(d) ? 1 : 0;

  // Seeded free-space waypoints (go2_sim_bullet's helper, same clearance).
  std::vector<size_t> candidates;
  for (const auto& T :
       go2_sim_bullet::freeSensorPoses(world, opt.waypoints, 0.0, opt.clearance_m, opt.seed)) {
    const auto [i, j] = grid.cellOf(T.translation().head<2>());
    if (grid.isFree(i, j) && std::isfinite(dist[grid.index(i, j)]))
      candidates.push_back(grid.index(i, j));
  }

  // Polyline: start, then the shortcut grid path to each nearest waypoint.
  const double needed_m = opt.step_m * std::max(0, opt.poses - 1);
  std::vector<Eigen::Vector2d> line{start_xy};
  double length = 0;
  std::vector<bool> visited(candidates.size(), false);
  while (length < needed_m) {
    grid.dijkstra(cur, &dist, &parent);
    size_t best = candidates.size();
    for (size_t k = 0; k < candidates.size(); ++k) {
      if (visited[k])
        continue;
      if (dist[candidates[k]] < 1.0) {  // already there
        visited[k] = true;
        continue;
      }
      if (best == candidates.size() || dist[candidates[k]] < dist[candidates[best]])
        best = k;
    }
    if (best == candidates.size())
      break;
    visited[best] = true;
    ++local.waypoints_visited;
    std::vector<Eigen::Vector2d> cells;
    for (size_t c = candidates[best]; c != grid.size(); c = parent[c])
      cells.push_back(grid.centre(c));
    std::reverse(cells.begin(), cells.end());
    // String pulling: from the last polyline vertex, jump to the farthest cell in sight.
    size_t k = 0;
    while (k + 1 < cells.size()) {
      size_t far = k + 1;
      for (size_t m = cells.size() - 1; m > k + 1; --m) {
        if (grid.lineOfSight(line.back(), cells[m])) {
          far = m;
          break;
        }
      }
      length += (cells[far] - line.back()).norm();
      line.push_back(cells[far]);
      k = far;
    }
    cur = candidates[best];
  }
  local.length_m = length;

  // Resample every step_m; heading along the path, at most max_turn_rad per pose.
  std::vector<BasePose> poses;
  double yaw = start.yaw_rad;
  size_t seg = 0;
  double s_in_seg = 0;
  for (int n = 0; n < opt.poses; ++n) {
    while (seg + 1 < line.size()) {
      const double len = (line[seg + 1] - line[seg]).norm();
      if (len > 1e-9 && s_in_seg <= len)
        break;
      s_in_seg -= len;
      ++seg;
    }
    if (seg + 1 >= line.size())
      break;
    const Eigen::Vector2d d = line[seg + 1] - line[seg];
    const Eigen::Vector2d p = line[seg] + d.normalized() * s_in_seg;
    const double want = std::atan2(d.y(), d.x());
    yaw = wrapAngle(yaw + std::clamp(wrapAngle(want - yaw), -opt.max_turn_rad, opt.max_turn_rad));
    poses.push_back({p.x(), p.y(), yaw});
    s_in_seg += opt.step_m;
  }
  if (info != nullptr)
    *info = local;
  return poses;
}

SimLidar::SimLidar(const go2_sim_bullet::World& world, const go2_sim_bullet::LidarConfig& config)
    : caster_(go2_sim_bullet::makeRayCaster(world)), lidar_(config) {}

BenchScan SimLidar::scan(const Eigen::Isometry3d& T_map_lidar) {
  lidar_.scan(*caster_, T_map_lidar, scratch_);
  hits_ += scratch_.hits;
  misses_ += scratch_.misses;
  too_close_ += scratch_.too_close;
  // Sensor frame -> map exactly as OctomapServer does (float R * p + t).
  const Eigen::Matrix3f R = T_map_lidar.linear().cast<float>();
  const Eigen::Vector3f t = T_map_lidar.translation().cast<float>();
  BenchScan s;
  s.origin = octomap::point3d(t.x(), t.y(), t.z());
  s.points.reserve(scratch_.points.size());
  for (const auto& p : scratch_.points) {
    const Eigen::Vector3f q = R * Eigen::Vector3f(p.x, p.y, p.z) + t;
    s.points.emplace_back(q.x(), q.y(), q.z());
  }
  return s;
}

BenchScan SimLidar::scan(double x_m, double y_m, double z_m, double yaw_rad) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(x_m, y_m, z_m);
  T.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).matrix();
  return scan(T);
}

std::string defaultS2ScenarioPath() {
  return go2_params::findPackageFile("go2_rescue", "scenarios/s2.yaml");
}

std::string defaultUrdfPath() {
  return go2_params::findPackageFile("go2_sim_bullet", "urdf/go2.urdf");
}

S2Recording recordS2(const std::string& scenario_path, const WalkOptions& opt, int depth_every,
                     const std::string& urdf_path) {
  const go2_sim_bullet::Scenario scenario = go2_sim_bullet::ScenarioLoader::loadFile(scenario_path);
  const go2_sim_bullet::RobotModel model = go2_sim_bullet::RobotModel::fromUrdfFile(urdf_path);
  const Eigen::Isometry3d T_base_lidar = baseToLink(model, "lidar_link");
  const Eigen::Isometry3d T_base_optical = baseToLink(model, "camera_optical_frame");
  const double base_height_m = go2_sim_bullet::TrotParams().body_height_m;  // walking
  S2Recording rec;
  rec.scenario = scenario.name;
  const go2_sim_bullet::Pose2D spawn =
      go2_sim_bullet::perturbedSpawn(scenario.spawn, scenario.seed);
  rec.walk =
      freeSpaceWalk(scenario.world, {spawn.x_m, spawn.y_m, spawn.yaw_rad}, opt, &rec.walk_info);

  SimLidar lidar(scenario.world);  // the simulator's defaults, Embree
  rec.miss_range_m = lidar.missRange();
  rec.lidar_height_m = base_height_m + T_base_lidar.translation().z();
  const go2_sim_bullet::CameraModel camera{go2_sim_bullet::CameraConfig(), scenario.world};
  rec.camera = camera.intrinsics();

  go2_sim_bullet::CameraFrame frame;
  for (size_t n = 0; n < rec.walk.size(); ++n) {
    const Eigen::Isometry3d T_map_base = baseTransform(rec.walk[n], base_height_m);
    rec.scans.push_back(lidar.scan(T_map_base * T_base_lidar));
    if (depth_every > 0 && n % size_t(depth_every) == 0) {
      BenchDepthFrame f;
      f.T_map_optical = T_map_base * T_base_optical;
      camera.render(lidar.caster(), f.T_map_optical, frame);
      f.depth = frame.depth_m;
      rec.depth.push_back(std::move(f));
    }
  }
  rec.hits = lidar.hits();
  rec.misses = lidar.misses();
  rec.too_close = lidar.tooClose();
  return rec;
}

}  // namespace go2_mapping_bench
