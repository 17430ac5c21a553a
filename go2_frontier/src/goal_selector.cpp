#include "go2_frontier/goal_selector.h"
#include "go2_frontier/param_checks.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace go2_frontier {

GoalSelector::GoalSelector(const GoalSelectorParams& params) : params_(params) {
  requireNonNegative("hysteresis_abs", params.hysteresis_abs);
  requireNonNegative("hysteresis_rel", params.hysteresis_rel);
  requireNonNegative("same_goal_radius_m", params.same_goal_radius_m);
  requireNonNegative("blacklist_radius_m", params.blacklist_radius_m);
  requireNonNegative("progress_timeout", params.progress_timeout_s);
  requireNonNegative("progress_min_m", params.progress_min_m);
}

bool GoalSelector::isBlacklisted(const Eigen::Vector2d& goal_m) const {
  const double r2 = params_.blacklist_radius_m * params_.blacklist_radius_m;
  for (const Eigen::Vector2d& b : blacklist_) {
    if ((b - goal_m).squaredNorm() <= r2) {
      return true;
    }
  }
  return false;
}

void GoalSelector::setGoal(const Eigen::Vector2d& goal_m, const Eigen::Vector2d& robot_m,
                           double now_s) {
  has_goal_ = true;
  goal_m_ = goal_m;
  best_distance_m_ = (robot_m - goal_m).norm();
  last_progress_s_ = now_s;
}

GoalSelection GoalSelector::select(std::vector<GoalCandidate>& candidates,
                                   const Eigen::Vector2d& robot_m, double now_s) {
  GoalSelection sel;
  // Progress watchdog on the current goal.
  if (has_goal_ && params_.progress_timeout_s > 0.0) {
    const double d = (robot_m - goal_m_).norm();
    if (d < best_distance_m_ - params_.progress_min_m) {
      best_distance_m_ = d;
      last_progress_s_ = now_s;
    } else if (now_s - last_progress_s_ > params_.progress_timeout_s) {
      blacklist_.push_back(goal_m_);
      has_goal_ = false;
      sel.timed_out = true;
    }
  }
  int best = -1;
  for (size_t i = 0; i < candidates.size(); ++i) {
    candidates[i].blacklisted = isBlacklisted(candidates[i].goal_m);
    if (!candidates[i].blacklisted &&
        (best < 0 || candidates[i].score > candidates[static_cast<size_t>(best)].score)) {
      best = static_cast<int>(i);
    }
  }
  if (best < 0) {
    sel.changed = has_goal_;
    has_goal_ = false;
    return sel;
  }
  int current = -1;
  if (has_goal_) {
    double best_d2 = params_.same_goal_radius_m * params_.same_goal_radius_m;
    for (size_t i = 0; i < candidates.size(); ++i) {
      const double d2 = (candidates[i].goal_m - goal_m_).squaredNorm();
      if (!candidates[i].blacklisted && d2 <= best_d2) {
        best_d2 = d2;
        current = static_cast<int>(i);
      }
    }
  }
  if (current >= 0) {
    const double cur = candidates[static_cast<size_t>(current)].score;
    const double margin = std::max(params_.hysteresis_abs, params_.hysteresis_rel * std::abs(cur));
    if (candidates[static_cast<size_t>(best)].score <= cur + margin) {
      // Keep following the same frontier (its goal may drift as the map grows).
      goal_m_ = candidates[static_cast<size_t>(current)].goal_m;
      sel.index = current;
      return sel;
    }
  }
  sel.index = best;
  sel.changed = true;
  setGoal(candidates[static_cast<size_t>(best)].goal_m, robot_m, now_s);
  return sel;
}

void GoalSelector::reportReached() {
  if (has_goal_) {
    // Reached before and its frontier is still there: it cannot be resolved
    // from here (e.g. unknown cells out of sensor view), so stop coming back.
    if (std::any_of(reached_.begin(), reached_.end(), [this](const Eigen::Vector2d& r) {
          return (r - goal_m_).norm() <= params_.blacklist_radius_m;
        })) {
      blacklist_.push_back(goal_m_);
    }
    reached_.push_back(goal_m_);
  }
  has_goal_ = false;
}

void GoalSelector::reportAborted() {
  if (has_goal_) {
    blacklist_.push_back(goal_m_);
  }
  has_goal_ = false;
}

void GoalSelector::reportPreempted() {}

}  // namespace go2_frontier
