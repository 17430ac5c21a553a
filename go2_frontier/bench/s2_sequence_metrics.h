// Stability of the planner over a recorded S2 map sequence (s2_map_sequence.h),
// shared by the gtest (test_s2_sequence.cpp) and bench_frontier:
// - reachability / D over fixed targets from a fixed origin, map after map;
// - the goal choice of a full FrontierPlannerCore with the robot at the
//   recorded poses: switches, their reasons, and flip-flops (a return to a goal
//   abandoned within the last 5 decisions, the closed-loop bench's definition).
#pragma once

#include <go2_frontier/frontier_planner_core.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "s2_map_sequence.h"

namespace go2_frontier {

struct ReachabilityStability {
  int targets = 0;         // target points (on a grid) known free in some map
  int observations = 0;    // (target, consecutive map pair) both known free and clear
  int lost = 0;            // reachable in map k, unreachable in map k+1 (target still free, clear)
  int reach_flickers = 0;  // of those, reachable again within the next 5 maps
  int d_jumps = 0;         // D grew by more than 0.5 m from one map to the next
  int d_flickers = 0;      // D changed by > 0.5 m and a map within the next 5 undid it
  double max_d_increase_m = 0.0;
  double cycle_ms_mean = 0.0;  // setMap + Dijkstra per map (CPU)
};

// Targets every `spacing_m` over the last map's extent; a target counts in a
// map pair when its cell is known free with clearance > `target_clearance_m`
// in both (so the target itself is not what changed).
ReachabilityStability reachabilityOverSequence(
    const std::vector<go2_frontier_test::RecordedMap>& maps, const GridPlannerParams& params,
    const Eigen::Vector2d& origin_m, double spacing_m, double target_clearance_m);

struct GoalStability {
  int cycles = 0;
  int switches = 0;
  int flip_flops = 0;                  // switches to a goal abandoned within the last 5 decisions
  std::map<std::string, int> reasons;  // toString(GoalSwitchReason) -> count
  double cycle_ms_mean = 0.0;          // whole runCycle (CPU)
};

// One runCycle per map (sim time 0.5 s apart) with the robot at the recorded pose.
GoalStability goalsOverSequence(const std::vector<go2_frontier_test::RecordedMap>& maps,
                                const FrontierPlannerParams& params,
                                std::shared_ptr<const FrontierScorer> scorer);

// The planner of the landed code (issue 15's measurement): binary clearance
// > 0.3 m, no cost, and no holds, confirmation or memory of abandoned goals.
FrontierPlannerParams legacyParams();

}  // namespace go2_frontier
