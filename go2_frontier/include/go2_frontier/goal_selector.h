// Goal choice across cycles, built against goal flip-flop:
// - argmax of the score over candidates that are reachable and not blacklisted;
// - the current goal is kept unless another candidate beats it by
//   max(hysteresis_abs, hysteresis_rel * |score|) in switch_confirm_cycles
//   consecutive cycles (the same challenger each time);
// - a candidate the core still holds although it became unreachable
//   (GoalCandidate::reachable false) may stay the current goal, never becomes a new one;
// - the last abandoned_memory abandoned goals are not chosen again while another
//   candidate exists (no A-B-A-B); with abandon_goal_trail, each of them together with
//   the cells its goal had while it was followed (a goal cell that jumped farther than
//   same_goal_radius_m leaves its old cell on the trail), so a return to where the
//   followed goal was before the jump is an A-B-A too;
// - the goal in force is matched by its goal cell (within same_goal_radius_m) or, when
//   no goal cell is that near, by its frontier's centroid (GoalCandidate::frontier_m,
//   within same_frontier_radius_m): a frontier whose goal cell jumps farther (two cells
//   equally near its centroid, one flickering in reachability) is still the same goal,
//   not a goal_gone switch; another frontier nearby is not (a 1 m centroid radius let
//   a neighbour frontier 0.76 m away take over silently, A-B-A-B unseen: hard:21 nf);
// - a blacklist: aborted goals, goals reached twice, goals without progress for
//   progress_timeout_s, where the timer counts time without progress toward *any*
//   goal (switching goals does not reset it; reaching one, an abort or a timeout does);
// - every switch carries its reason. Time is an input (sim time).
#pragma once

#include <Eigen/Core>
#include <deque>
#include <limits>
#include <vector>

namespace go2_frontier {

struct GoalSelectorParams {
  double hysteresis_abs = 0.05;     // score units
  double hysteresis_rel = 0.1;      // fraction of |current score|
  double same_goal_radius_m = 1.0;  // a candidate this close to the current goal is "the same"
  // ... or, no goal that close, with its frontier centroid this close to the goal's.
  double same_frontier_radius_m = 0.3;
  double blacklist_radius_m = 0.5;   // candidates whose goal is this close to an aborted goal
  double progress_timeout_s = 30.0;  // no progress for this long: blacklist the goal (0 = off)
  double progress_min_m = 0.2;       // distance to goal must drop by this to count as progress
  int switch_confirm_cycles = 2;     // cycles a challenger must beat the goal by the margin (>= 1)
  int abandoned_memory = 5;          // last abandoned goals avoided while others exist (0 = off)
  bool abandon_goal_trail = false;   // ... with the earlier cells of each (see above)
  // A reached goal counts as abandoned too, and a followed goal whose cell moves onto a
  // recently abandoned one is dropped (goal_gone) while a fresh candidate exists.
  bool avoid_recent_goals = false;
  // Only blacklisted candidates left (the mission would end with them unexplored): the
  // blacklist is cleared and they are tried again, at most this many times per mission.
  int blacklist_retries = 0;
  // An aborted goal whose cell the next map shows in or beside an obstacle (the controller
  // saw the goal inside one: the frontier moved, it did not fail) is only dropped, not
  // blacklisted; true blacklists every abort (FrontierPlannerCore checks, withdrawAbort()).
  bool blacklist_occupied_aborts = false;
};

// Why the goal changed (FrontierArray.goal_switch_reason = toString()).
enum class GoalSwitchReason {
  kNone,         // no switch this cycle
  kFirstGoal,    // there was no goal before (start, or new frontiers after none)
  kBetterScore,  // another candidate beat the goal by the margin for switch_confirm_cycles
  kGoalGone,     // the goal's frontier disappeared (explored)
  kUnreachable,  // the goal's frontier is still there but has been unreachable too long
  kBlacklisted,  // the goal was blacklisted (aborted, reached twice, no progress)
  kReached,      // the controller reached the goal
};
const char* toString(GoalSwitchReason reason);

struct GoalCandidate {
  Eigen::Vector2d goal_m = Eigen::Vector2d::Zero();
  // The frontier's centroid; NaN (default) = unknown, the goal is matched by goal_m alone.
  Eigen::Vector2d frontier_m = Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  double score = 0.0;
  bool reachable = true;     // input: false = held by the core after becoming unreachable
  bool blacklisted = false;  // output of select()
  bool suppressed = false;   // output: recently abandoned (chosen only when nothing else is left)
};

struct GoalSelection {
  int index = -1;          // chosen candidate, -1 when none is left
  bool changed = false;    // a different goal than in the previous cycle (or the goal dropped)
  bool timed_out = false;  // the previous goal was blacklisted for lack of progress
  bool blacklist_cleared = false;  // only blacklisted candidates were left: a retry
  GoalSwitchReason reason = GoalSwitchReason::kNone;  // set whenever `changed`
};

class GoalSelector {
 public:
  // Throws std::invalid_argument naming a bad parameter.
  explicit GoalSelector(const GoalSelectorParams& params = GoalSelectorParams());

  // Marks blacklisted / suppressed candidates and picks the goal (ties: lowest
  // index). `unreachable_frontiers_m`: centroids of frontiers that exist but are
  // unreachable now (tells kUnreachable from kGoalGone when the goal is lost).
  GoalSelection select(std::vector<GoalCandidate>& candidates, const Eigen::Vector2d& robot_m,
                       double now_s,
                       const std::vector<Eigen::Vector2d>& unreachable_frontiers_m = {});
  // Controller feedback about the current goal.
  void reportReached();  // goal done: forget it (blacklisted if reached there before)
  void reportAborted();  // blacklist it and forget it
  // The last reportAborted() goal, until the next select() (false when there is none).
  bool abortToCheck(Eigen::Vector2d& goal_m) const;
  // Takes that abort's blacklist entry back (the goal was seen occupied) and counts the
  // goal as abandoned (abandoned_memory: not chosen right back while others exist); the
  // switch is reported as kGoalGone. No-op without an abort to check.
  void withdrawAbort();
  void reportPreempted();  // not a failure: nothing changes

  void addToBlacklist(const Eigen::Vector2d& goal_m) {
    blacklist_.push_back(goal_m);
    abort_to_check_ = false;  // back() is no longer the abort's goal
  }
  bool isBlacklisted(const Eigen::Vector2d& goal_m) const;
  bool isRecentlyAbandoned(const Eigen::Vector2d& goal_m) const;
  const std::vector<Eigen::Vector2d>& blacklist() const { return blacklist_; }
  // One entry per abandoned goal: its cell last, before it the trail (abandon_goal_trail).
  const std::deque<std::vector<Eigen::Vector2d>>& abandoned() const { return abandoned_; }
  bool hasGoal() const { return has_goal_; }
  const Eigen::Vector2d& goal_m() const { return goal_m_; }
  void clearGoal() { has_goal_ = false; }
  const GoalSelectorParams& params() const { return params_; }

 private:
  void setGoal(const GoalCandidate& goal, const Eigen::Vector2d& robot_m, double now_s,
               bool reset_timer);
  void abandon(const Eigen::Vector2d& goal_m, const std::vector<Eigen::Vector2d>& trail = {});

  GoalSelectorParams params_;
  std::vector<Eigen::Vector2d> blacklist_;
  int blacklist_retries_used_ = 0;
  bool abort_to_check_ = false;  // blacklist_.back() is the goal of the last abort
  std::vector<Eigen::Vector2d> reached_;
  std::deque<std::vector<Eigen::Vector2d>> abandoned_;  // newest last, at most abandoned_memory
  std::vector<Eigen::Vector2d> trail_;  // earlier cells of the goal in force, oldest first
  bool has_goal_ = false;
  Eigen::Vector2d goal_m_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d frontier_m_ = Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  double best_distance_m_ = 0.0;
  bool timer_running_ = false;
  double last_progress_s_ = 0.0;
  GoalSwitchReason pending_reason_ = GoalSwitchReason::kNone;  // from report*()
  int challenger_cycles_ = 0;
  Eigen::Vector2d challenger_m_ = Eigen::Vector2d::Zero();
};

}  // namespace go2_frontier
