// Closed-loop exploration of a SyntheticScene with the core only (test and
// benchmark support, not part of the node): plan, walk the plan revealing the
// ground truth with a 360 degree range sensor, report REACHED, repeat. A cue is
// handed to the planner once its cell is known. Kinematic: no time, no control.
#pragma once

#include <memory>

#include "go2_frontier/frontier_planner_core.h"
#include "synthetic_building.h"

namespace go2_frontier {

struct ExplorationRun {
  bool finished = false;  // no frontier left
  int cycles = 0;
  double path_m = 0.0;                // sum of the plan lengths walked
  double known_fraction = 0.0;        // of the truth's free cells the robot can reach
  double path_to_first_cue_m = -1.0;  // walked until within 2 m of cue 0 (-1: never)
  int plans_through_obstacles = 0;    // plan cells that are occupied in the truth
};

ExplorationRun simulateExploration(const SyntheticScene& scene, const FrontierPlannerParams& params,
                                   std::shared_ptr<const FrontierScorer> scorer, int max_cycles,
                                   double sensor_range_m);

}  // namespace go2_frontier
