// gtest of the benchmark's S2 input (bench/s2_recording.h): the walk stays in
// free space and is continuous, the recording is deterministic, misses lie
// beyond max range, and the fast inserter gives OctoMap's tree on these scans.
#include <gtest/gtest.h>

#include <go2_sim_bullet/scenario_loader.h>

#include <cmath>

#include "go2_mapping/occupancy_mapper.h"
#include "go2_mapping/tree_comparison.h"
#include "s2_recording.h"  // bench/

namespace {

using go2_mapping_bench::recordS2;
using go2_mapping_bench::WalkOptions;

// Footprint gap of point p to object o (as freeSensorPoses measures it).
bool insideClearance(const go2_sim_bullet::WorldObject& o, const Eigen::Vector2d& p, double c) {
  const Eigen::Vector2d d = Eigen::Rotation2Dd(-o.yaw_rad) * (p - o.centre_m.head<2>());
  const Eigen::Vector2d gap = d.cwiseAbs() - 0.5 * o.size_m.head<2>();
  return gap.x() < c && gap.y() < c;
}

TEST(S2Recording, WalkStaysInFreeSpaceAndIsContinuous) {
  const auto scenario =
      go2_sim_bullet::ScenarioLoader::loadFile(go2_mapping_bench::defaultS2ScenarioPath());
  WalkOptions opt;
  opt.poses = 400;
  go2_mapping_bench::WalkInfo info;
  const auto s = go2_sim_bullet::perturbedSpawn(scenario.spawn, scenario.seed);
  const auto walk =
      go2_mapping_bench::freeSpaceWalk(scenario.world, {s.x_m, s.y_m, s.yaw_rad}, opt, &info);
  ASSERT_EQ(walk.size(), 400u);
  EXPECT_GE(info.waypoints_visited, 3);
  for (size_t i = 0; i < walk.size(); ++i) {
    const Eigen::Vector2d p(walk[i].x_m, walk[i].y_m);
    // Grid cells are free at their centres; allow half a cell diagonal.
    for (const auto& o : scenario.world.objects)
      ASSERT_FALSE(insideClearance(o, p, opt.clearance_m - 0.075))
          << "pose " << i << " in " << o.name;
    if (i > 0) {
      const Eigen::Vector2d q(walk[i - 1].x_m, walk[i - 1].y_m);
      EXPECT_LE((p - q).norm(), opt.step_m + 1e-6) << "pose " << i;
      EXPECT_LE(std::abs(std::remainder(walk[i].yaw_rad - walk[i - 1].yaw_rad, 2 * M_PI)),
                opt.max_turn_rad + 1e-9);
    }
  }
}

TEST(S2Recording, DeterministicMissesBeyondMaxRangeAndFastInsertMatchesOctomap) {
  WalkOptions opt;
  opt.poses = 15;
  const auto a = recordS2(go2_mapping_bench::defaultS2ScenarioPath(), opt, 0);
  const auto b = recordS2(go2_mapping_bench::defaultS2ScenarioPath(), opt, 0);
  ASSERT_EQ(a.scans.size(), 15u);
  ASSERT_EQ(b.scans.size(), a.scans.size());
  EXPECT_NEAR(a.lidar_height_m, 0.41, 1e-9);
  EXPECT_GT(a.misses, 0u);
  for (size_t i = 0; i < a.scans.size(); ++i) {
    ASSERT_EQ(a.scans[i].points.size(), b.scans[i].points.size());
    EXPECT_NEAR(a.scans[i].origin.z(), 0.41, 1e-5);
    for (size_t k = 0; k < a.scans[i].points.size(); ++k) {
      ASSERT_EQ(a.scans[i].points[k].x(), b.scans[i].points[k].x());
      ASSERT_EQ(a.scans[i].points[k].z(), b.scans[i].points[k].z());
      const double r = (a.scans[i].points[k] - a.scans[i].origin).norm();
      // Hits within 12 m (+ float rounding), misses at 13 m.
      ASSERT_TRUE(r <= 12.0 + 1e-3 || std::abs(r - a.miss_range_m) < 1e-3) << r;
    }
  }
  go2_mapping::MapperConfig cfg;
  cfg.occupancy.max_range_m = 12.0;
  octomap::OcTree plain(cfg.occupancy.resolution_m);
  plain.setProbHit(cfg.occupancy.prob_hit);
  plain.setProbMiss(cfg.occupancy.prob_miss);
  plain.setClampingThresMin(cfg.occupancy.clamp_min);
  plain.setClampingThresMax(cfg.occupancy.clamp_max);
  go2_mapping::OccupancyMapper mapper(cfg);
  for (const auto& s : a.scans) {
    octomap::Pointcloud pc;
    for (const auto& p : s.points)
      pc.push_back(p);
    plain.insertPointCloud(pc, s.origin, 12.0);
    mapper.insertVoxels(s.origin, s.points, nullptr);
  }
  const auto cmp = go2_mapping::compareTrees(plain, mapper.tree());
  EXPECT_GT(cmp.known_either, 10000u);
  EXPECT_EQ(cmp.different_value, 0u);
  EXPECT_EQ(plain.size(), mapper.tree().size());
  // No voxel is occupied farther than 12 m (+ one voxel) from every origin: misses only clear.
  for (auto it = mapper.tree().begin_leafs(); it != mapper.tree().end_leafs(); ++it) {
    if (!mapper.tree().isNodeOccupied(*it))
      continue;
    double nearest = 1e9;
    for (const auto& s : a.scans)
      nearest = std::min(nearest, double((it.getCoordinate() - s.origin).norm()));
    ASSERT_LE(nearest, 12.0 + 0.2);
  }
}

}  // namespace
