// The planner's mission logic across cycles, ROS-free (was in the ROS shell):
// which plan is in force and when a new one is made, the plan id, controller
// feedback, "exploration finished" and the return to the start.
//
//   FrontierMission mission(config.core, config.mission, scorer);
//   MissionStep s = mission.step(input);            // one cycle at input.now_s (sim time)
//   if (s.new_plan) publish(s.plan);                // s.plan is always the plan in force
//   if (mission.onControllerStatus(state, stamp)) { /* REACHED/ABORTED: replan now */ }
//
// Plan id: every plan (including the empty "stop" plan) gets stamp_ns = the
// cycle's sim time in ns, bumped by 1 ns when it would not be strictly greater
// than the previous plan's; the ROS shell writes it into Path.header.stamp and
// matches ControllerStatus.plan_stamp against it (never header.seq).
//
// Republish rule: a new plan when the goal changed, after REACHED/ABORTED of the
// plan in force, when the kept goal drifted by more than goal_replan_shift_m, or
// when there was no plan; a goal held although unreachable keeps its plan.
// Finished: no reachable, non-blacklisted frontier for finished_after_cycles
// cycles *and* no frontier joined to the robot by known-free cells but too
// narrow for the footprint (CycleResult::open_unreachable);
// with frontiers left but none reachable the state is kNoReachableFrontier
// (not finished; after unreachable_finish_s of it, finished with them given up). Either way the
// plan becomes the empty plan (or, when finished with return_to_start, one plan back to the first
// robot position). New frontiers resume exploration.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "go2_frontier/frontier_planner_core.h"

namespace go2_frontier {

struct MissionParams {
  int finished_after_cycles = 3;     // cycles without a reachable frontier before "finished"
  bool return_to_start = false;      // when finished, one plan back to the first position
  double goal_replan_shift_m = 0.5;  // kept goal moved this far: a new plan
  // Blocked spots: when the controller aborts the plan in force (or, with
  // blocked_spot_on_timeout, the selector's progress timeout blacklists its goal) while
  // the robot moved less than stuck_max_move_m in the last stuck_window_s (stuck, not a
  // goal seen inside an obstacle), the plan's point blocked_spot_ahead_m beyond the robot is not
  // traversable within blocked_spot_radius_m for blocked_spot_s (0 = off): the next
  // plans route around where the robot could not pass although the map shows it free.
  double blocked_spot_s = 300.0;
  double blocked_spot_radius_m = 0.3;
  double blocked_spot_ahead_m = 0.5;
  double stuck_window_s = 30.0;
  double stuck_max_move_m = 0.75;
  // On by default since 2026-12-24 (84-mission bench: standstill 61 -> 50 s, collisions
  // 10 -> 0, flip-flops 20 either way; docs/exploration.md, seventh run). In 2026-12-19's
  // 28-mission bench it had made 21 more flip-flops, before the goal-cell fixes.
  bool blocked_spot_on_timeout = true;
  // A cycle finds no reachable frontier while frontiers joined to the robot by known-free
  // cells are left (CycleResult::open_unreachable > 0) and blocked spots are in force: they
  // are all lifted and the next cycle plans without them. Blocked spots exist to route
  // around a place; they must never end the exploration (study trial s1.sa.r14: two spots
  // across the only door of a room, no goal for 226 s until the first one expired).
  bool blocked_spot_lift = true;
  // No reachable frontier for this long (sim s) while the frontiers left are all behind
  // passages too narrow for the footprint (CycleResult::open_unreachable > 0) and no blocked
  // spot is in force: finished, those frontiers given up (MissionStep::unreachable_left).
  // The robot stands still with nothing to go to, so the map no longer changes: generated
  // hard world 21 with nf (spawn 2) stood 340 s so, until the budget ran out. 0 = never
  // (kNoReachableFrontier until a frontier becomes reachable).
  double unreachable_finish_s = 30.0;
  // While the controller reports RECOVERING for the plan in force, each cycle sends the
  // cycle's fresh A* path to the same goal (the goal moved at most
  // recovery_replan_max_shift_m): the ladder's re-approach then tracks a path that starts
  // where the back-off and the turn left the robot, not the old one it had strayed from.
  // The controller continues a plan to the same goal (same_goal_radius_m), so its ladder
  // count is kept. On by default since 2026-12-24 (84-mission bench: standstill 50.9 ->
  // 38.4 s, victims 175 -> 177, collisions 4 -> 2, flip-flops 18 -> 41; docs/exploration.md,
  // eighth run).
  bool replan_while_recovering = true;
  double recovery_replan_max_shift_m = 0.25;
};

struct BlockedSpot {
  Eigen::Vector2d centre_m = Eigen::Vector2d::Zero();
  double until_s = 0.0;  // sim time it expires at
};

// go2_msgs/ControllerStatus states (same values).
enum class ControllerState : uint8_t {
  kIdle = 0,
  kActive = 1,
  kReached = 2,
  kAborted = 3,
  kPreempted = 4,
  kRecovering = 5
};

struct Plan {
  int64_t stamp_ns = 0;                  // the plan id (0: no plan made yet)
  std::vector<Eigen::Vector2d> poses_m;  // robot .. goal (cell centres); empty = stop
  Eigen::Vector2d goal_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d look_at_m = Eigen::Vector2d::Zero();  // the last pose faces this
  double length_m = 0.0;
  bool to_start = false;  // the return-to-start plan
  bool valid() const { return stamp_ns > 0; }
};

enum class MissionState {
  kWaiting,              // no cycle has run yet
  kExploring,            // a goal is in force
  kRobotBlocked,         // the robot is not on a traversable cell: the plan stays
  kNoReachableFrontier,  // frontiers are left, none reachable and not blacklisted
  kFinished,             // the map is closed (no frontier left, reachable or not)
};
const char* toString(MissionState state);

struct MissionStep {
  CycleResult cycle;
  MissionState state = MissionState::kWaiting;
  bool new_plan = false;  // `plan` was made this cycle (publish it)
  Plan plan;              // the plan in force after this cycle
  bool exploration_finished = false;
  GoalSwitchReason switch_reason = GoalSwitchReason::kNone;
  bool astar_failed = false;  // a goal was chosen but A* found no path (the plan stays)
  int blocked_lifted = 0;     // blocked spots lifted by this cycle (blocked_spot_lift)
  // Finished this cycle with this many frontiers given up (unreachable_finish_s).
  int unreachable_left = 0;
};

class FrontierMission {
 public:
  // Throws std::invalid_argument naming a bad parameter, or on a null scorer.
  FrontierMission(const FrontierPlannerParams& core, const MissionParams& mission,
                  std::shared_ptr<const FrontierScorer> scorer);

  MissionStep step(const CycleInput& input);
  // Controller feedback. Only statuses of the plan in force count (plan_stamp_ns
  // equal to its id), each terminal state once. Returns true when a new cycle
  // is due now (REACHED or ABORTED of the plan in force).
  bool onControllerStatus(ControllerState state, int64_t plan_stamp_ns);

  const Plan& plan() const { return plan_; }
  // Makes the empty (stop) plan at now_s when no plan was made yet (a lockstep
  // consumer publishes a plan every cycle, before the first goal too).
  const Plan& ensurePlan(double now_s);
  MissionState state() const { return state_; }
  bool finished() const { return state_ == MissionState::kFinished; }
  bool hasStart() const { return have_start_; }
  const Eigen::Vector2d& start_m() const { return start_m_; }
  FrontierPlannerCore& core() { return core_; }
  const FrontierPlannerCore& core() const { return core_; }
  const MissionParams& params() const { return params_; }
  // In force (not expired at the last cycle), oldest first.
  const std::vector<BlockedSpot>& blockedSpots() const { return blocked_; }

 private:
  void makePlan(const std::vector<Eigen::Vector2d>& poses_m, const Eigen::Vector2d& goal_m,
                const Eigen::Vector2d& look_at_m, double length_m, bool to_start, double now_s);

  MissionParams params_;
  FrontierPlannerCore core_;
  Plan plan_;
  int64_t last_stamp_ns_ = 0;
  MissionState state_ = MissionState::kWaiting;
  int64_t handled_stamp_ns_ = -1;  // plan id of the last terminal status handled
  bool force_plan_ = true;
  bool has_goal_plan_ = false;          // plan_ leads to a frontier goal
  bool controller_recovering_ = false;  // the last status of the plan in force: RECOVERING
  int no_frontier_cycles_ = 0;
  double no_reachable_since_s_ = 0.0;  // sim time kNoReachableFrontier began
  bool returned_to_start_ = false;
  bool have_start_ = false;
  Eigen::Vector2d start_m_ = Eigen::Vector2d::Zero();
  bool blockAhead();  // stuck on the plan in force: a blocked spot ahead of the robot (true: made)
  std::vector<BlockedSpot> blocked_;
  std::vector<std::pair<double, Eigen::Vector2d>> history_;  // (now_s, robot_m), stuck_window_s
  double now_s_ = 0.0;
};

}  // namespace go2_frontier
