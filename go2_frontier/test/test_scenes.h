// Small synthetic scenes whose right answers are known (see each test).
#pragma once

#include <go2_frontier/occupancy_grid.h>

namespace go2_frontier_test {

using go2_frontier::OccupancyGrid;

// 16 x 8 m at 0.1 m, unknown everywhere but a free corridor x in [5, 11],
// y in [3, 5] with walls along y = 3 and y = 5; it opens on unknown at both
// ends (frontiers at x ~ 5 and x ~ 11).
inline OccupancyGrid corridorMap() {
  OccupancyGrid map(160, 80, 0.1, Eigen::Vector2d::Zero(), OccupancyGrid::kUnknown);
  map.fillBox({5.0, 3.0}, {11.0, 5.0}, 0);
  map.fillBox({5.0, 2.8}, {11.0, 3.0}, 100);
  map.fillBox({5.0, 5.0}, {11.0, 5.2}, 100);
  return map;
}

// Terrain for corridorMap: 0 in the corridor, `rubble` in x in [5, 7].
inline OccupancyGrid corridorTerrain(int8_t rubble) {
  OccupancyGrid t(160, 80, 0.1, Eigen::Vector2d::Zero(), OccupancyGrid::kUnknown);
  t.fillBox({5.0, 3.0}, {11.0, 5.0}, 0);
  t.fillBox({5.0, 3.0}, {7.0, 5.0}, rubble);
  return t;
}

// "Behind the wall": 8 x 13 m, origin (0, -3). Robot room x in [0.2, 3.9],
// y in [0.2, 9.8]; a wall at x in [3.9, 4.1] up to y = 9 separates it from a
// strip x in [4.1, 6] reached only over the wall's top end. Frontier A is the
// strip's open side at x = 6 (y < 6): close in a straight line from (2, 5) but
// ~11 m by path. Frontier B is a 2 m gap in the south wall at y = 0 (x in
// [1, 3]): farther in a straight line (~4.9 m) but ~4.9 m by path.
inline OccupancyGrid behindWallMap() {
  OccupancyGrid map(80, 130, 0.1, Eigen::Vector2d(0.0, -3.0), OccupancyGrid::kUnknown);
  map.fillBox({0.0, 0.0}, {6.0, 10.0}, 100);  // solid block, carved below
  map.fillBox({0.2, 0.2}, {3.9, 9.8}, 0);     // robot room
  map.fillBox({4.1, 0.2}, {6.0, 9.8}, 0);     // strip behind the wall
  map.fillBox({3.9, 9.0}, {4.1, 9.8}, 0);     // passage over the wall's end
  map.fillBox({5.8, 6.0}, {6.0, 9.8}, 100);   // the strip's east wall above y = 6
  map.fillBox({6.0, 0.2}, {8.0, 6.0}, OccupancyGrid::kUnknown);  // unknown east of A
  map.fillBox({1.0, 0.0}, {3.0, 0.2}, 0);                        // gap in the south wall (B)
  return map;
}

}  // namespace go2_frontier_test
