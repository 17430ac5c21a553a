// Writes test/data/s2_map_sequence.bin: the projected maps that go2_mapping's
// OccupancyMapper (default config = the node's) builds from the simulator's own
// lidar model (go2_sim_bullet LidarModel, default 16 x 360 beams, Embree ray
// caster) on the real S2 scenario, while the Go2 base walks a fixed route through
// all of S2's pinch points: beside crate_corridor_w, past pillar_w (0.725 m gap),
// down the north-south corridor past drum_ns (0.625 m) and back, east past
// pillar_e (0.725 m) and crate_corridor_e. One map every `every` scans.
// Developer tool (not run by the tests, which read the committed file):
//   record_s2_map_sequence <s2.yaml> <go2.urdf> <out.bin> [every=5]
#include <go2_mapping/occupancy_mapper.h>
#include <go2_sim_bullet/lidar_model.h>
#include <go2_sim_bullet/ray_caster.h>
#include <go2_sim_bullet/robot_model.h>
#include <go2_sim_bullet/scenario_loader.h>
#include <go2_sim_bullet/trot_controller.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "s2_map_sequence.h"

namespace {

// Route through S2 (go2_rescue/scenarios/s2.yaml), in the middle of each gap.
const std::vector<Eigen::Vector2d> kRoute = {
    {1.2, 10.0},   {4.0, 9.5},    {6.0, 9.5},   {9.0, 9.44},  {11.0, 9.44},
    {13.9, 10.0},  {13.39, 8.0},  {13.39, 5.6}, {13.39, 8.0}, {14.1, 10.0},
    {19.5, 10.56}, {21.5, 10.56}, {26.5, 10.4}};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::cerr << "usage: record_s2_map_sequence <s2.yaml> <go2.urdf> <out.bin> [every=5]\n";
    return 2;
  }
  const int every = argc > 4 ? std::max(1, std::atoi(argv[4])) : 5;
  const go2_sim_bullet::Scenario scenario = go2_sim_bullet::ScenarioLoader::loadFile(argv[1]);
  // Lidar mounting from the URDF; base height from the gait's body height.
  const go2_sim_bullet::RobotModel robot = go2_sim_bullet::RobotModel::fromUrdfFile(argv[2]);
  const int lidar_link = robot.linkIndex("lidar_link");
  if (lidar_link < 0) {
    std::cerr << argv[2] << ": no lidar_link\n";
    return 1;
  }
  const Eigen::Isometry3d T_base_lidar =
      robot.linkPoseInRoot(lidar_link, Eigen::VectorXd::Zero(robot.numActuated()));
  const double base_height_m = go2_sim_bullet::TrotParams().body_height_m;

  const auto caster = go2_sim_bullet::makeRayCaster(scenario.world);
  go2_sim_bullet::LidarModel lidar{go2_sim_bullet::LidarConfig()};
  go2_mapping::OccupancyMapper mapper{go2_mapping::MapperConfig()};
  go2_sim_bullet::LidarScan scan;
  std::vector<go2_frontier_test::RecordedMap> maps;
  std::vector<octomap::point3d> points;
  const double step_m = 0.1;  // 1 m/s at the 10 Hz lidar rate
  int n = 0;
  for (size_t seg = 0; seg + 1 < kRoute.size(); ++seg) {
    const Eigen::Vector2d a = kRoute[seg];
    const Eigen::Vector2d d = kRoute[seg + 1] - a;
    const double yaw = std::atan2(d.y(), d.x());
    const int steps = std::max(1, static_cast<int>(std::ceil(d.norm() / step_m)));
    for (int k = 0; k < steps; ++k, ++n) {
      const Eigen::Vector2d p = a + d * (static_cast<double>(k) / steps);
      Eigen::Isometry3d T_map_base = Eigen::Isometry3d::Identity();
      T_map_base.translation() = Eigen::Vector3d(p.x(), p.y(), base_height_m);
      T_map_base.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).matrix();
      const Eigen::Isometry3d T_map_lidar = T_map_base * T_base_lidar;
      lidar.scan(*caster, T_map_lidar, scan);
      points.clear();
      for (const auto& q : scan.points) {
        const Eigen::Vector3d w = T_map_lidar * Eigen::Vector3d(q.x, q.y, q.z);
        points.emplace_back(static_cast<float>(w.x()), static_cast<float>(w.y()),
                            static_cast<float>(w.z()));
      }
      const Eigen::Vector3d o = T_map_lidar.translation();
      mapper.insertScan(octomap::point3d(static_cast<float>(o.x()), static_cast<float>(o.y()),
                                         static_cast<float>(o.z())),
                        points);
      if (n % every != 0) {
        continue;
      }
      const go2_mapping::CellBox box = mapper.extent();
      const int w = box.max_x - box.min_x + 1;
      const int h = box.max_y - box.min_y + 1;
      std::vector<int8_t> data(static_cast<size_t>(w) * static_cast<size_t>(h));
      for (int y = box.min_y; y <= box.max_y; ++y) {
        for (int x = box.min_x; x <= box.max_x; ++x) {
          data[static_cast<size_t>((y - box.min_y) * w + (x - box.min_x))] = mapper.projected(x, y);
        }
      }
      const double res = mapper.resolution();
      go2_frontier_test::RecordedMap r;
      r.scan = n;
      r.robot_m = p;
      r.map = go2_frontier::OccupancyGrid(w, h, res,
                                          Eigen::Vector2d(mapper.keyToCoord(box.min_x) - 0.5 * res,
                                                          mapper.keyToCoord(box.min_y) - 0.5 * res),
                                          std::move(data));
      maps.push_back(std::move(r));
    }
  }
  go2_frontier_test::writeMapSequence(argv[3], maps);
  std::printf("%zu maps from %d scans -> %s\n", maps.size(), n, argv[3]);
  return 0;
}
