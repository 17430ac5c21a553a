// Goal choice across cycles: argmax of the score over candidates that are not
// blacklisted, with hysteresis (keep the current goal unless a candidate beats it
// by max(hysteresis_abs, hysteresis_rel * |score|)), a blacklist of aborted goals
// (preempted goals are not blacklisted; a goal reached twice is), and a progress
// timeout. Time is an input.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace go2_frontier {

struct GoalSelectorParams {
  double hysteresis_abs = 0.05;      // score units
  double hysteresis_rel = 0.1;       // fraction of |current score|
  double same_goal_radius_m = 1.0;   // a candidate this close to the current goal is "the same"
  double blacklist_radius_m = 0.5;   // candidates whose goal is this close to an aborted goal
  double progress_timeout_s = 30.0;  // no progress for this long: blacklist the goal (0 = off)
  double progress_min_m = 0.2;       // distance to goal must drop by this to count as progress
};

struct GoalCandidate {
  Eigen::Vector2d goal_m = Eigen::Vector2d::Zero();
  double score = 0.0;
  bool blacklisted = false;  // output of select()
};

struct GoalSelection {
  int index = -1;          // chosen candidate, -1 when none is left
  bool changed = false;    // a different goal than in the previous cycle
  bool timed_out = false;  // the previous goal was blacklisted for lack of progress
};

class GoalSelector {
 public:
  // Throws std::invalid_argument naming a bad parameter.
  explicit GoalSelector(const GoalSelectorParams& params = GoalSelectorParams());

  // Marks blacklisted candidates and picks the goal (ties: lowest index).
  GoalSelection select(std::vector<GoalCandidate>& candidates, const Eigen::Vector2d& robot_m,
                       double now_s);
  // Controller feedback about the current goal.
  void reportReached();    // goal done: forget it (blacklisted if reached there before)
  void reportAborted();    // blacklist it and forget it
  void reportPreempted();  // not a failure: nothing changes

  void addToBlacklist(const Eigen::Vector2d& goal_m) { blacklist_.push_back(goal_m); }
  bool isBlacklisted(const Eigen::Vector2d& goal_m) const;
  const std::vector<Eigen::Vector2d>& blacklist() const { return blacklist_; }
  bool hasGoal() const { return has_goal_; }
  const Eigen::Vector2d& goal_m() const { return goal_m_; }
  void clearGoal() { has_goal_ = false; }

 private:
  void setGoal(const Eigen::Vector2d& goal_m, const Eigen::Vector2d& robot_m, double now_s);

  GoalSelectorParams params_;
  std::vector<Eigen::Vector2d> blacklist_;
  std::vector<Eigen::Vector2d> reached_;
  bool has_goal_ = false;
  Eigen::Vector2d goal_m_ = Eigen::Vector2d::Zero();
  double best_distance_m_ = 0.0;
  double last_progress_s_ = 0.0;
};

}  // namespace go2_frontier
