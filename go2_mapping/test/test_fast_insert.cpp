// FastScanInserter must build exactly the tree of OcTree::insertPointCloud.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <unordered_map>

#include "go2_mapping/fast_scan_inserter.h"
#include "go2_mapping/occupancy_mapper.h"
#include "go2_mapping/tree_comparison.h"
#include "s2_recording.h"  // bench/: the simulator's lidar on a scenario
#include "test_worlds.h"

using go2_mapping::FastScanInserter;
using go2_mapping::VoxelChange;

namespace {

octomap::Pointcloud toCloud(const std::vector<octomap::point3d>& pts) {
  octomap::Pointcloud pc;
  for (const auto& p : pts)
    pc.push_back(p);
  return pc;
}

void expectIdentical(const octomap::OcTree& a, const octomap::OcTree& b) {
  const go2_mapping::TreeComparison c = go2_mapping::compareTrees(a, b);
  EXPECT_GT(c.known_either, 0u);
  EXPECT_EQ(c.different_value, 0u);
  EXPECT_EQ(c.same_class, c.known_either);
  EXPECT_EQ(a.size(), b.size());
  EXPECT_EQ(a.getNumLeafNodes(), b.getNumLeafNodes());
}

void randomScansAgree(double max_range, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0), r(0.2, 15.0);
  octomap::OcTree plain(0.1), fast(0.1);
  FastScanInserter inserter;
  for (int scan = 0; scan < 25; ++scan) {
    // A few origins repeat so that voxels saturate, get pruned and re-expanded.
    const octomap::point3d origin(float(2.0 * u(rng)) * (scan % 3), float(2.0 * u(rng)),
                                  float(0.5 + 0.2 * u(rng)));
    std::vector<octomap::point3d> pts;
    for (int i = 0; i < 2000; ++i) {
      octomap::point3d d(float(u(rng)), float(u(rng)), float(0.3 * u(rng)));
      if (d.norm() < 1e-3)
        continue;
      d.normalize();
      pts.push_back(origin + d * float(r(rng)));
    }
    plain.insertPointCloud(toCloud(pts), origin, max_range);
    inserter.insert(fast, origin, pts, {}, max_range, nullptr);
  }
  expectIdentical(plain, fast);
}

}  // namespace

TEST(FastScanInserter, MortonRoundTrip) {
  const octomap::OcTreeKey k(12345, 32768, 65535);
  const octomap::OcTreeKey back = go2_mapping::mortonDecode(go2_mapping::mortonEncode(k));
  EXPECT_EQ(back, k);
  // Octree order: the top level (bit 15 of z, y, x) decides before every lower level.
  EXPECT_LT(go2_mapping::mortonEncode(octomap::OcTreeKey(65535, 65535, 32767)),
            go2_mapping::mortonEncode(octomap::OcTreeKey(0, 0, 32768)));
  EXPECT_LT(go2_mapping::mortonEncode(octomap::OcTreeKey(32767, 32767, 32767)),
            go2_mapping::mortonEncode(octomap::OcTreeKey(32768, 0, 0)));
}

TEST(FastScanInserter, RandomScansMatchInsertPointCloudWithMaxRange) {
  randomScansAgree(10.0, 1);
}

TEST(FastScanInserter, RandomScansMatchInsertPointCloudUnlimitedRange) {
  randomScansAgree(-1.0, 2);
}

TEST(FastScanInserter, BuildingScansMatchInsertPointCloud) {
  // 40 scans of the simulator's lidar on S2, 0.25 m apart along the bench's walk.
  go2_mapping_bench::WalkOptions opt;
  opt.poses = 40;
  opt.step_m = 0.25;
  const auto rec = go2_mapping_bench::recordS2(go2_mapping_bench::defaultS2ScenarioPath(), opt, 0);
  ASSERT_EQ(rec.scans.size(), 40u);
  const double max_range_m = go2_sim_bullet::LidarConfig().max_range_m;
  octomap::OcTree plain(0.1), fast(0.1);
  FastScanInserter inserter;
  for (const auto& s : rec.scans) {
    plain.insertPointCloud(toCloud(s.points), s.origin, max_range_m);
    inserter.insert(fast, s.origin, s.points, {}, max_range_m, nullptr);
  }
  expectIdentical(plain, fast);
}

TEST(FastScanInserter, SkipsClampedFreeVoxelsAndStillMatches) {
  // 30 scans from nearly the same spot: the free space saturates at clamp_min, so
  // later scans drop most of their free keys before the tree pass; the tree stays
  // OctoMap's. An obstacle then appears inside the clamped free space (a hit on a
  // remembered voxel must clear its memory) and the scans go on.
  octomap::OcTree plain(0.1), fast(0.1);
  FastScanInserter inserter;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  size_t skipped_late = 0, free_late = 0;
  for (int scan = 0; scan < 30; ++scan) {
    const octomap::point3d origin(float(0.05 * u(rng)), float(0.05 * u(rng)), 0.5f);
    std::vector<octomap::point3d> pts;
    for (int i = 0; i < 1500; ++i) {
      const double a = 2.0 * M_PI * i / 1500.0;
      pts.emplace_back(float(4.0 * std::cos(a)), float(3.0 * std::sin(a)),
                       float(0.5 + 0.3 * u(rng)));
    }
    if (scan >= 20)  // a box 2 m away, inside what was clamped free
      for (int i = 0; i < 50; ++i)
        pts.emplace_back(float(2.0 + 0.02 * i), 0.05f, 0.5f);
    plain.insertPointCloud(toCloud(pts), origin, 10.0);
    const auto st = inserter.insert(fast, origin, pts, {}, 10.0, nullptr);
    if (scan >= 15) {
      skipped_late += st.skipped_clamped;
      free_late += st.free_keys + st.skipped_clamped;
    }
    expectIdentical(plain, fast);
  }
  EXPECT_GT(inserter.rememberedClampedFree(), 1000u);
  EXPECT_GT(skipped_late, free_late / 2);  // most free keys were no-ops
}

TEST(FastScanInserter, ForgetsWhatItRememberedForAnotherTree) {
  // The same inserter on a second tree (and on a tree changed behind its back, after
  // forget()) must not skip keys that are not clamped there.
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<octomap::point3d> pts;
  for (int i = 0; i < 800; ++i) {
    const double a = 2.0 * M_PI * i / 800.0;
    pts.emplace_back(float(3.0 * std::cos(a)), float(3.0 * std::sin(a)), float(0.5 + 0.2 * u(rng)));
  }
  const octomap::point3d origin(0.0f, 0.0f, 0.5f);
  octomap::OcTree first(0.1), second(0.1), plain_first(0.1), plain_second(0.1);
  FastScanInserter inserter;
  for (int i = 0; i < 12; ++i) {
    inserter.insert(first, origin, pts, {}, -1.0, nullptr);
    plain_first.insertPointCloud(toCloud(pts), origin, -1.0);
  }
  ASSERT_GT(inserter.rememberedClampedFree(), 100u);
  inserter.insert(second, origin, pts, {}, -1.0, nullptr);
  plain_second.insertPointCloud(toCloud(pts), origin, -1.0);
  expectIdentical(plain_second, second);
  // Back on the first tree, which OctoMap then changes directly: obstacles in its free space.
  for (int i = 0; i < 12; ++i) {
    inserter.insert(first, origin, pts, {}, -1.0, nullptr);
    plain_first.insertPointCloud(toCloud(pts), origin, -1.0);
  }
  for (int k = 0; k < 20; ++k) {
    for (octomap::OcTree* t : {&first, &plain_first})
      t->updateNode(octomap::point3d(1.0f + 0.1f * k, 0.05f, 0.55f), true);
  }
  inserter.forget();
  EXPECT_EQ(inserter.rememberedClampedFree(), 0u);
  for (int i = 0; i < 3; ++i) {
    inserter.insert(first, origin, pts, {}, -1.0, nullptr);
    plain_first.insertPointCloud(toCloud(pts), origin, -1.0);
  }
  expectIdentical(plain_first, first);
}

TEST(FastScanInserter, HugeScanBoxFallsBackToSortingAndStillMatches) {
  // Points 1 km apart: the block table would be too large, every key goes
  // through the radix-sort + merge path (duplicates, occupied wins over free).
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  octomap::OcTree plain(0.1), fast(0.1);
  FastScanInserter inserter;
  size_t overflow = 0;
  for (int scan = 0; scan < 2; ++scan) {
    const octomap::point3d origin(float(u(rng)), float(u(rng)), 0.5f);
    std::vector<octomap::point3d> pts;
    for (int i = 0; i < 20; ++i) {
      pts.emplace_back(float(1000 * u(rng)), float(1000 * u(rng)), float(100 * u(rng)));
      pts.emplace_back(float(5 * u(rng)), float(5 * u(rng)), float(u(rng)));
    }
    pts.push_back(pts.back());  // a duplicate endpoint
    plain.insertPointCloud(toCloud(pts), origin, -1.0);
    overflow += inserter.insert(fast, origin, pts, {}, -1.0, nullptr).bbox_overflow;
  }
  EXPECT_GT(overflow, 0u);
  expectIdentical(plain, fast);
}

TEST(FastScanInserter, ReportsEveryClassChange) {
  // Replaying the reported changes on an empty voxel map must give the tree's classes.
  go2_mapping_bench::SimLidar lidar(go2_mapping_test::loadBoxRoom().world);
  octomap::OcTree tree(0.1);
  FastScanInserter inserter;
  std::unordered_map<octomap::OcTreeKey, go2_mapping::VoxelClass, octomap::OcTreeKey::KeyHash>
      classes;
  for (int i = 0; i < 6; ++i) {
    const auto s =
        lidar.scan(1.0 + 0.7 * i, 1.0 + 0.3 * i, go2_mapping_test::kRoomLidarHeightM, 0.3 * i);
    std::vector<VoxelChange> changes;
    inserter.insert(tree, s.origin, s.points, {}, lidar.config().max_range_m, &changes);
    for (const VoxelChange& c : changes) {
      const auto it = classes.find(c.key);
      const auto before = it == classes.end() ? go2_mapping::VoxelClass::kUnknown : it->second;
      ASSERT_EQ(before, c.before);
      ASSERT_NE(c.before, c.after);
      classes[c.key] = c.after;
    }
  }
  size_t checked = 0;
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) {
    if (it.getDepth() != 16)
      continue;  // pruned nodes: checked through their voxels below
    const auto c = classes.find(it.getKey());
    ASSERT_TRUE(c != classes.end());
    EXPECT_EQ(c->second == go2_mapping::VoxelClass::kOccupied, tree.isNodeOccupied(*it));
    ++checked;
  }
  EXPECT_GT(checked, 1000u);
  for (const auto& kv : classes) {
    const octomap::OcTreeNode* n = tree.search(kv.first);
    ASSERT_NE(n, nullptr);
    EXPECT_EQ(kv.second == go2_mapping::VoxelClass::kOccupied, tree.isNodeOccupied(n));
  }
}

TEST(FastScanInserter, BeyondMaxRangeOnlyClearsSpace) {
  octomap::OcTree tree(0.1);
  FastScanInserter inserter;
  const octomap::point3d o(0.05f, 0.05f, 0.05f);
  const std::vector<octomap::point3d> pts = {octomap::point3d(15.05f, 0.05f, 0.05f),
                                             octomap::point3d(0.05f, 3.05f, 0.05f)};
  const auto s = inserter.insert(tree, o, pts, {}, 10.0, nullptr);
  EXPECT_EQ(s.truncated, 1u);
  EXPECT_EQ(s.occupied_keys, 1u);
  // Free up to 10 m along x, nothing at or beyond 10 m, no obstacle at 15 m.
  const octomap::OcTreeNode* n = tree.search(9.85, 0.05, 0.05);
  ASSERT_NE(n, nullptr);
  EXPECT_FALSE(tree.isNodeOccupied(n));
  EXPECT_EQ(tree.search(10.25, 0.05, 0.05), nullptr);
  EXPECT_EQ(tree.search(15.05, 0.05, 0.05), nullptr);
  // The in-range hit is an obstacle.
  n = tree.search(0.05, 3.05, 0.05);
  ASSERT_NE(n, nullptr);
  EXPECT_TRUE(tree.isNodeOccupied(n));
}

TEST(OccupancyMapper, NonFinitePointsAreSkippedAndCounted) {
  go2_mapping::MapperConfig cfg;
  go2_mapping::OccupancyMapper mapper(cfg);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  std::vector<octomap::point3d> pts(100, octomap::point3d(nan, 0, 0));
  pts.push_back(octomap::point3d(1, inf, 0));
  pts.push_back(octomap::point3d(1, 0, -inf));
  const auto u = mapper.insertScan(octomap::point3d(0, 0, 0.5), pts);
  EXPECT_EQ(mapper.stats().points_nonfinite, 102u);
  EXPECT_EQ(mapper.stats().points_inserted, 0u);
  EXPECT_EQ(u.voxel_changes, 0u);
  EXPECT_EQ(mapper.tree().size(), 0u);
  EXPECT_TRUE(mapper.extent().empty());
}

TEST(OccupancyMapper, PointcloudZBandDropsPoints) {
  go2_mapping::MapperConfig cfg;
  cfg.occupancy.pointcloud_min_z_m = 0.0;
  cfg.occupancy.pointcloud_max_z_m = 2.0;
  go2_mapping::OccupancyMapper mapper(cfg);
  const std::vector<octomap::point3d> pts = {
      octomap::point3d(2, 0, -0.5), octomap::point3d(2, 0, 0.5), octomap::point3d(2, 0, 3.0)};
  mapper.insertScan(octomap::point3d(0, 0, 0.5), pts);
  EXPECT_EQ(mapper.stats().points_outside_z, 2u);
  EXPECT_EQ(mapper.stats().points_inserted, 1u);
}

TEST(OccupancyMapper, GroundPointsOnlyClearSpace) {
  go2_mapping::MapperConfig cfg;
  go2_mapping::OccupancyMapper mapper(cfg);
  const std::vector<octomap::point3d> pts = {octomap::point3d(2.05f, 0.05f, 0.05f)};
  const std::vector<uint8_t> ground = {1};
  mapper.insertScan(octomap::point3d(0.05f, 0.05f, 0.05f), pts, &ground);
  EXPECT_EQ(mapper.tree().search(2.05, 0.05, 0.05), nullptr);
  const octomap::OcTreeNode* n = mapper.tree().search(1.05, 0.05, 0.05);
  ASSERT_NE(n, nullptr);
  EXPECT_FALSE(mapper.tree().isNodeOccupied(n));
}
