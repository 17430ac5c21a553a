// Deterministic synthetic scene for the benchmark and the core tests: a
// building of rooms and corridors partially explored along a seeded robot
// route (projected, coverage and terrain grids plus victim cues).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "go2_frontier/occupancy_grid.h"
#include "go2_frontier/victim_cue_point.h"

namespace go2_frontier {

struct SyntheticScene {
  OccupancyGrid truth;          // ground-truth occupancy (0 / 100)
  OccupancyGrid map;            // partially explored projection (-1 / 0 / 100)
  OccupancyGrid coverage;       // 0 seen by the camera, 100 not yet, -1 unknown
  OccupancyGrid terrain;        // difficulty 0..100 where known, -1 unknown
  OccupancyGrid terrain_truth;  // difficulty 0..100 everywhere
  std::vector<VictimCuePoint> cues;
  Eigen::Vector2d robot_m = Eigen::Vector2d::Zero();
};

// width_m x height_m at resolution_m; rooms of room_m with 1 m doors; the
// robot route visits `explored_fraction` of the building from the left.
SyntheticScene makeSyntheticBuilding(double width_m, double height_m, double resolution_m,
                                     uint32_t seed, double explored_fraction = 0.5);

// Marks what a 360 degree range sensor at `p_m` sees in `truth` into `map`
// (free / occupied), up to range_m.
void revealFrom(const OccupancyGrid& truth, const Eigen::Vector2d& p_m, double range_m,
                OccupancyGrid& map);

}  // namespace go2_frontier
