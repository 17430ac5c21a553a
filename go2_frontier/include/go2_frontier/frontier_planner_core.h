// One planning cycle of the frontier planner, ROS-free: cost grid, Dijkstra from
// the robot, extract frontiers, assign goals, compute and normalise features,
// score with the active scorer, choose the goal, A* plan to it.
//
// Core API (used by the ROS shell and in-process by the mission runner; the
// mission logic across cycles is FrontierMission, frontier_mission.h):
//   FrontierPlannerCore core(params, scorer);   // scorer: any FrontierScorer
//   CycleResult r = core.runCycle({&map, coverage, terrain, cues, robot_m, now_s});
// runCycle never throws on map contents (only on a missing map).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <unordered_map>
#include <vector>

#include "go2_frontier/feature_computer.h"
#include "go2_frontier/feature_normalizer.h"
#include "go2_frontier/frontier_extractor.h"
#include "go2_frontier/frontier_scorer.h"
#include "go2_frontier/goal_selector.h"
#include "go2_frontier/grid_planner.h"

namespace go2_frontier {

struct FrontierPlannerParams {
  GridPlannerParams planner;
  FrontierExtractorParams extractor;
  FeatureComputerParams features;
  NormalizerParams normalizer;
  GoalSelectorParams selector;
  // Unknown cells this close to the robot count as free: the robot stands on
  // them (a lidar's blind zone would otherwise leave a frontier ring around it).
  double footprint_free_radius_m = 0.4;
  // FrontierExtractor::extractIncremental and the I cache (same results).
  bool incremental_extraction = true;
  // A candidate of the last cycle whose frontier is still there but has become
  // unreachable stays a candidate (last features, `reachable` false) for this
  // many cycles: a single-cell map change cannot drop it (0 = off).
  int unreachable_hold_cycles = 3;
};

struct FrontierCandidate {
  FrontierCluster cluster;
  FrontierFeatures features;  // raw terms as of the last cycle it was reachable when held
  double score = 0.0;
  bool blacklisted = false;
  bool suppressed = false;     // recently abandoned (GoalSelector)
  bool reachable = true;       // false: held although unreachable now (no path this cycle)
  int unreachable_cycles = 0;  // consecutive cycles unreachable while held
};

struct CycleInput {
  const OccupancyGrid* map = nullptr;       // projected map (required)
  const OccupancyGrid* coverage = nullptr;  // optional
  const OccupancyGrid* terrain = nullptr;   // optional
  std::vector<VictimCuePoint> cues;
  Eigen::Vector2d robot_m = Eigen::Vector2d::Zero();
  double now_s = 0.0;
  // Places the robot got stuck at (FrontierMission's blocked spots): not traversable
  // within blocked_radius_m.
  std::vector<Eigen::Vector2d> blocked_m;
  double blocked_radius_m = 0.0;
};

struct CycleResult {
  enum class Status { kGoalSelected, kNoFrontier, kRobotBlocked };
  Status status = Status::kNoFrontier;
  std::vector<FrontierCandidate> candidates;  // candidate id = index
  int selected = -1;
  bool goal_changed = false;
  bool goal_timed_out = false;
  bool blacklist_cleared = false;  // only blacklisted frontiers were left: tried again
  // The goal aborted since the last cycle lies in or beside an obstacle on this map: it was
  // dropped, not blacklisted (GoalSelectorParams::blacklist_occupied_aborts false).
  bool abort_withdrawn = false;
  GoalSwitchReason switch_reason = GoalSwitchReason::kNone;  // why, when goal_changed
  std::vector<Eigen::Vector2d> plan_m;  // robot .. goal, cell centres; empty when the
                                        // selected candidate is held (unreachable now)
  double plan_length_m = 0.0;
  double plan_cost_m = 0.0;
  int clusters_found = 0;
  int unreachable_dropped = 0;
  // Frontier clusters without a reachable goal that are joined to the robot by
  // known-free cells (a passage too narrow for the footprint), not counting
  // those at a blacklisted goal: > 0 means the map is not closed. Pockets
  // closed in by obstacles, or seen beyond a wall, do not count.
  int open_unreachable = 0;
  int held = 0;  // candidates held although unreachable
  int non_finite_features = 0;
  int info_gain_reused = 0;  // candidates whose I came from the cache
};

class FrontierPlannerCore {
 public:
  // Throws std::invalid_argument on a bad parameter or a null scorer.
  FrontierPlannerCore(const FrontierPlannerParams& params,
                      std::shared_ptr<const FrontierScorer> scorer);

  CycleResult runCycle(const CycleInput& input);
  // A* from the robot to any point on the last map (return to start).
  bool planTo(const Eigen::Vector2d& robot_m, const Eigen::Vector2d& goal_m,
              std::vector<Eigen::Vector2d>& plan_m, double& length_m);

  GoalSelector& selector() { return selector_; }
  const GoalSelector& selector() const { return selector_; }
  const GridPlanner& planner() const { return planner_; }
  const FrontierPlannerParams& params() const { return params_; }

 private:
  struct Remembered {
    FrontierCluster cluster;  // cells as world points in cells_m
    std::vector<Eigen::Vector2d> cells_m;
    FrontierFeatures features;
    int unreachable_cycles = 0;
  };
  const OccupancyGrid& withFootprintCleared(const OccupancyGrid& map,
                                            const Eigen::Vector2d& robot_m);
  // component_[c] == component_stamp_ for the known-free cells 4-connected to start_cell.
  void markFreeComponent(const OccupancyGrid& map, int start_cell);

  FrontierPlannerParams params_;
  std::shared_ptr<const FrontierScorer> scorer_;
  GridPlanner planner_;
  FrontierExtractor extractor_;
  FeatureComputer features_;
  FeatureNormalizer normalizer_;
  GoalSelector selector_;
  OccupancyGrid footprint_map_;                 // the map with the footprint cleared, when needed
  std::unordered_map<int, double> gain_cache_;  // I per goal cell of the last cycle
  std::vector<Remembered> remembered_;          // last cycle's candidates (holds)
  std::vector<int> component_;                  // markFreeComponent's stamps
  int component_stamp_ = 0;
};

}  // namespace go2_frontier
