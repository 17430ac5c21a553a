// Box room (test/box_room.yaml, the simulator's lidar) -> expected free / occupied
// voxels and 2-D projection; incremental 2-D layers equal layers rebuilt from the
// tree (S2 scans).
#include <gtest/gtest.h>

#include "go2_mapping/occupancy_mapper.h"
#include "s2_recording.h"  // bench/: the simulator's lidar on a scenario
#include "test_worlds.h"

using go2_mapping::MapperConfig;
using go2_mapping::OccupancyMapper;

namespace {

// One scan of a level lidar kRoomLidarHeightM above the floor at (x, y) heading yaw.
void insertPose(OccupancyMapper& m, go2_mapping_bench::SimLidar& lidar, double x_m, double y_m,
                double yaw_rad) {
  const auto s = lidar.scan(x_m, y_m, go2_mapping_test::kRoomLidarHeightM, yaw_rad);
  m.insertScan(s.origin, s.points);
}

}  // namespace

TEST(Projection, BoxRoomFreeInsideWallsOccupiedOutsideUnknown) {
  // Room [0,6] x [0,4], walls 0.2 m thick and 2 m high, lidar in the middle.
  // Range noise off: the floor z = 0 lies on a voxel boundary, and 0.01 m of range
  // noise puts floor hits on both sides of it (0.1 m "steps" in the terrain layer on
  // a flat floor); this test checks the layers against exact geometry.
  go2_sim_bullet::LidarConfig exact;
  exact.range_noise_stddev_m = 0.0;
  go2_mapping_bench::SimLidar lidar(go2_mapping_test::loadBoxRoom().world, exact);
  OccupancyMapper m{MapperConfig()};
  for (int i = 0; i < 4; ++i)
    insertPose(m, lidar, 3.0, 2.0, 0.4 * i);
  const octomap::OcTree& tree = m.tree();

  // 3-D: a voxel 1 m from the lidar at 0.55 m is free, the wall surface is occupied.
  const octomap::OcTreeNode* n = tree.search(4.05, 2.05, 0.55);
  ASSERT_NE(n, nullptr);
  EXPECT_FALSE(tree.isNodeOccupied(n));
  n = tree.search(6.05, 2.05, 0.55);
  ASSERT_NE(n, nullptr);
  EXPECT_TRUE(tree.isNodeOccupied(n));
  EXPECT_EQ(tree.search(7.05, 2.05, 0.55), nullptr);  // behind the wall: unknown

  // 2-D: interior (>= 0.2 m from the walls) free, wall faces occupied, outside unknown.
  int interior = 0, interior_free = 0, interior_occ = 0;
  for (double x = 0.25; x < 5.75; x += 0.1) {
    for (double y = 0.25; y < 3.75; y += 0.1) {
      const int8_t v = m.projected(m.coordToKey(x), m.coordToKey(y));
      ++interior;
      interior_free += v == 0;
      interior_occ += v == 100;
    }
  }
  EXPECT_EQ(interior_occ, 0);
  EXPECT_GE(interior_free, int(0.99 * interior));
  // Wall faces (y = 0, y = 4): hits land on either side of the face's voxel
  // boundary, so one of the two cells at the face is occupied.
  int wall = 0, wall_occ = 0;
  for (double x = 0.25; x < 5.75; x += 0.1) {
    for (double y : {0.0, 4.0}) {
      ++wall;
      wall_occ += m.projected(m.coordToKey(x), m.coordToKey(y - 0.05)) == 100 ||
                  m.projected(m.coordToKey(x), m.coordToKey(y + 0.05)) == 100;
    }
  }
  EXPECT_GE(wall_occ, int(0.95 * wall));
  for (double x = -2.0; x < 8.0; x += 0.1) {
    EXPECT_EQ(m.projected(m.coordToKey(x), m.coordToKey(-0.55)), -1) << "x=" << x;
    EXPECT_EQ(m.projected(m.coordToKey(x), m.coordToKey(4.75)), -1) << "x=" << x;
  }
  // Terrain: obstacles are 100; the floor seen by the lidar is flat (0).
  int floor_known = 0, floor_flat = 0, obstacles = 0;
  const go2_mapping::CellBox box = m.extent();
  for (int y = box.min_y; y <= box.max_y; ++y) {
    for (int x = box.min_x; x <= box.max_x; ++x) {
      const int8_t t = m.terrain(x, y);
      if (m.projected(x, y) == 100) {
        EXPECT_EQ(t, 100);
        ++obstacles;
        continue;
      }
      const double xm = m.keyToCoord(x), ym = m.keyToCoord(y);
      if (xm < 0.3 || xm > 5.7 || ym < 0.3 || ym > 3.7 || t < 0)
        continue;
      ++floor_known;
      floor_flat += t == 0;
    }
  }
  EXPECT_GT(obstacles, 100);
  EXPECT_GT(floor_known, 200);
  EXPECT_GE(floor_flat, int(0.95 * floor_known)) << floor_flat << " of " << floor_known;
}

TEST(Projection, IncrementalLayersEqualRebuild) {
  // 60 scans of the simulator's lidar on S2, 0.3 m apart along the bench's walk.
  go2_mapping_bench::WalkOptions opt;
  opt.poses = 60;
  opt.step_m = 0.3;
  const auto rec = go2_mapping_bench::recordS2(go2_mapping_bench::defaultS2ScenarioPath(), opt, 0);
  ASSERT_EQ(rec.scans.size(), 60u);
  OccupancyMapper m{MapperConfig()};
  for (const auto& s : rec.scans)
    m.insertScan(s.origin, s.points);
  const go2_mapping::CellBox box = m.extent();
  ASSERT_FALSE(box.empty());
  std::vector<int8_t> proj, terr;
  for (int y = box.min_y; y <= box.max_y; ++y) {
    for (int x = box.min_x; x <= box.max_x; ++x) {
      proj.push_back(m.projected(x, y));
      terr.push_back(m.terrain(x, y));
    }
  }
  m.rebuildLayers();
  size_t i = 0, known = 0, proj_diff = 0, terr_diff = 0;
  for (int y = box.min_y; y <= box.max_y; ++y) {
    for (int x = box.min_x; x <= box.max_x; ++x, ++i) {
      known += proj[i] != -1;
      proj_diff += proj[i] != m.projected(x, y);
      terr_diff += terr[i] != m.terrain(x, y);
    }
  }
  EXPECT_GT(known, 10000u) << known;
  EXPECT_EQ(proj_diff, 0u);
  EXPECT_EQ(terr_diff, 0u);
}

TEST(Projection, ResetClearsEverything) {
  go2_mapping_bench::SimLidar lidar(go2_mapping_test::loadBoxRoom().world);
  OccupancyMapper m{MapperConfig()};
  insertPose(m, lidar, 3.0, 2.0, 0.0);
  ASSERT_EQ(m.projected(m.coordToKey(3.05), m.coordToKey(2.05)), 0);
  m.reset();
  EXPECT_EQ(m.tree().size(), 0u);
  EXPECT_TRUE(m.extent().empty());
  EXPECT_EQ(m.projected(m.coordToKey(3.05), m.coordToKey(2.05)), -1);
  EXPECT_EQ(m.terrain(m.coordToKey(3.05), m.coordToKey(2.05)), -1);
}
