#include "go2_frontier/goal_selector.h"
#include "go2_frontier/param_checks.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace go2_frontier {
namespace {
constexpr std::size_t kMaxTrail = 8;  // earlier goal cells kept per followed goal
}  // namespace

const char* toString(GoalSwitchReason reason) {
  switch (reason) {
    case GoalSwitchReason::kNone:
      return "";
    case GoalSwitchReason::kFirstGoal:
      return "first_goal";
    case GoalSwitchReason::kBetterScore:
      return "better_score";
    case GoalSwitchReason::kGoalGone:
      return "goal_gone";
    case GoalSwitchReason::kUnreachable:
      return "unreachable";
    case GoalSwitchReason::kBlacklisted:
      return "blacklisted";
    case GoalSwitchReason::kReached:
      return "reached";
  }
  return "";
}

GoalSelector::GoalSelector(const GoalSelectorParams& params) : params_(params) {
  requireNonNegative("hysteresis_abs", params.hysteresis_abs);
  requireNonNegative("hysteresis_rel", params.hysteresis_rel);
  requireNonNegative("same_goal_radius_m", params.same_goal_radius_m);
  requireNonNegative("same_frontier_radius_m", params.same_frontier_radius_m);
  requireNonNegative("blacklist_radius_m", params.blacklist_radius_m);
  requireNonNegative("progress_timeout", params.progress_timeout_s);
  requireNonNegative("progress_min_m", params.progress_min_m);
  requireIntInRange("switch_confirm_cycles", params.switch_confirm_cycles, 1, 1000);
  requireIntInRange("abandoned_memory", params.abandoned_memory, 0, 1000);
  requireIntInRange("blacklist_retries", params.blacklist_retries, 0, 1000);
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

bool GoalSelector::isRecentlyAbandoned(const Eigen::Vector2d& goal_m) const {
  const double r2 = params_.same_goal_radius_m * params_.same_goal_radius_m;
  return std::any_of(abandoned_.begin(), abandoned_.end(),
                     [&](const std::vector<Eigen::Vector2d>& g) {
                       return std::any_of(g.begin(), g.end(), [&](const Eigen::Vector2d& a) {
                         return (a - goal_m).squaredNorm() <= r2;
                       });
                     });
}

void GoalSelector::abandon(const Eigen::Vector2d& goal_m,
                           const std::vector<Eigen::Vector2d>& trail) {
  if (params_.abandoned_memory <= 0) {
    return;
  }
  std::vector<Eigen::Vector2d> entry = trail;
  entry.push_back(goal_m);
  abandoned_.push_back(std::move(entry));
  while (static_cast<int>(abandoned_.size()) > params_.abandoned_memory) {
    abandoned_.pop_front();
  }
}

void GoalSelector::setGoal(const GoalCandidate& goal, const Eigen::Vector2d& robot_m, double now_s,
                           bool reset_timer) {
  has_goal_ = true;
  goal_m_ = goal.goal_m;
  frontier_m_ = goal.frontier_m;
  trail_.clear();
  best_distance_m_ = (robot_m - goal_m_).norm();
  if (reset_timer || !timer_running_) {
    last_progress_s_ = now_s;
    timer_running_ = true;
  }
  challenger_cycles_ = 0;
}

GoalSelection GoalSelector::select(std::vector<GoalCandidate>& candidates,
                                   const Eigen::Vector2d& robot_m, double now_s,
                                   const std::vector<Eigen::Vector2d>& unreachable_frontiers_m) {
  GoalSelection sel;
  abort_to_check_ = false;  // the core checked it against this cycle's map, or not at all
  // Progress watchdog: time without progress toward the goal in force, whichever it is.
  if (has_goal_ && params_.progress_timeout_s > 0.0) {
    const double d = (robot_m - goal_m_).norm();
    if (d < best_distance_m_ - params_.progress_min_m) {
      best_distance_m_ = d;
      last_progress_s_ = now_s;
    } else if (now_s - last_progress_s_ > params_.progress_timeout_s) {
      blacklist_.push_back(goal_m_);
      has_goal_ = false;
      timer_running_ = false;
      sel.timed_out = true;
      pending_reason_ = GoalSwitchReason::kBlacklisted;
    }
  }
  bool any_fresh = false;  // a choosable candidate that was not abandoned recently (argmax)
  auto argmax = [&]() {
    any_fresh = false;
    for (GoalCandidate& c : candidates) {
      c.blacklisted = isBlacklisted(c.goal_m);
      c.suppressed = !c.blacklisted && c.reachable && isRecentlyAbandoned(c.goal_m);
      any_fresh = any_fresh || (!c.blacklisted && c.reachable && !c.suppressed);
    }
    int found = -1;
    for (size_t i = 0; i < candidates.size(); ++i) {
      const GoalCandidate& c = candidates[i];
      const bool eligible = !c.blacklisted && c.reachable && (!c.suppressed || !any_fresh);
      if (eligible && (found < 0 || c.score > candidates[static_cast<size_t>(found)].score)) {
        found = static_cast<int>(i);
      }
    }
    return found;
  };
  int best = argmax();
  // Nothing left but blacklisted frontiers: the mission would end with them unexplored
  // (hard:21 with nf ended "explored" with the three east rooms unseen, every frontier
  // toward them blacklisted, 9 of its 11 aborts "goal inside an obstacle"). The robot
  // stands elsewhere now and the map has grown, so they may be tried again
  // (blacklist_retries; off by default).
  if (best < 0 && blacklist_retries_used_ < params_.blacklist_retries &&
      std::any_of(candidates.begin(), candidates.end(),
                  [](const GoalCandidate& c) { return c.reachable && c.blacklisted; })) {
    blacklist_.clear();
    ++blacklist_retries_used_;
    sel.blacklist_cleared = true;
    best = argmax();
  }
  int current = -1;
  if (has_goal_) {
    // The nearest non-blacklisted candidate whose `point` is within `radius` of `mine`.
    auto nearest = [&](Eigen::Vector2d GoalCandidate::*point, const Eigen::Vector2d& mine,
                       double radius) {
      int found = -1;
      double best_d2 = radius * radius;
      for (size_t i = 0; i < candidates.size(); ++i) {
        const double d2 = (candidates[i].*point - mine).squaredNorm();
        if (!candidates[i].blacklisted && d2 <= best_d2) {
          best_d2 = d2;
          found = static_cast<int>(i);
        }
      }
      return found;
    };
    // By goal cell; else by frontier centroid (NaN never matches).
    current = nearest(&GoalCandidate::goal_m, goal_m_, params_.same_goal_radius_m);
    if (current < 0) {
      current = nearest(&GoalCandidate::frontier_m, frontier_m_, params_.same_frontier_radius_m);
    }
  }
  GoalSwitchReason reason = GoalSwitchReason::kFirstGoal;
  if (current >= 0) {
    const GoalCandidate& cur = candidates[static_cast<size_t>(current)];
    const double margin =
        std::max(params_.hysteresis_abs, params_.hysteresis_rel * std::abs(cur.score));
    // A recently abandoned challenger never wins on score (only abandoned goals left, the
    // plain argmax would flip between two of them as the robot walks: medium:13 with ra,
    // 32 flip-flops); the current goal is kept until reached, blacklisted or gone.
    const bool beaten = best >= 0 && best != current &&
                        !candidates[static_cast<size_t>(best)].suppressed &&
                        candidates[static_cast<size_t>(best)].score > cur.score + margin;
    if (beaten) {
      const Eigen::Vector2d& ch = candidates[static_cast<size_t>(best)].goal_m;
      const double r2 = params_.same_goal_radius_m * params_.same_goal_radius_m;
      challenger_cycles_ = challenger_cycles_ > 0 && (ch - challenger_m_).squaredNorm() <= r2
                               ? challenger_cycles_ + 1
                               : 1;
      challenger_m_ = ch;
    } else {
      challenger_cycles_ = 0;
    }
    // The followed goal's cell moved onto a recently abandoned goal (or one just reached):
    // dropped while a fresh candidate exists (hard:21 nf: reached A, goal B, B's cell moved
    // back to A, reached A again).
    const bool drifted_back =
        params_.avoid_recent_goals && cur.suppressed && !isRecentlyAbandoned(goal_m_) && any_fresh;
    if (!drifted_back && (!beaten || challenger_cycles_ < params_.switch_confirm_cycles)) {
      // Keep following the same frontier (its goal may drift as the map grows).
      if (cur.reachable) {
        const double r = params_.same_goal_radius_m;
        if (params_.abandon_goal_trail && (cur.goal_m - goal_m_).squaredNorm() > r * r) {
          trail_.push_back(goal_m_);  // the goal cell jumped: where it was stays on the trail
          if (trail_.size() > kMaxTrail) {
            trail_.erase(trail_.begin());
          }
        }
        goal_m_ = cur.goal_m;
        frontier_m_ = cur.frontier_m;
      }
      sel.index = current;
      return sel;
    }
    reason = drifted_back ? GoalSwitchReason::kGoalGone : GoalSwitchReason::kBetterScore;
  } else if (has_goal_) {
    reason = isBlacklisted(goal_m_) ? GoalSwitchReason::kBlacklisted : GoalSwitchReason::kGoalGone;
    for (const Eigen::Vector2d& u : unreachable_frontiers_m) {
      if ((u - goal_m_).norm() <= params_.same_goal_radius_m + params_.blacklist_radius_m) {
        reason = GoalSwitchReason::kUnreachable;
      }
    }
  } else if (pending_reason_ != GoalSwitchReason::kNone) {
    reason = pending_reason_;
  }
  const bool had_goal = has_goal_;
  if (had_goal) {
    abandon(goal_m_, trail_);
  }
  pending_reason_ = GoalSwitchReason::kNone;
  if (best < 0) {
    sel.changed = had_goal;
    sel.reason = had_goal ? reason : GoalSwitchReason::kNone;
    has_goal_ = false;
    timer_running_ = false;
    return sel;
  }
  sel.index = best;
  sel.changed = true;
  sel.reason = reason;
  setGoal(candidates[static_cast<size_t>(best)], robot_m, now_s,
          reason == GoalSwitchReason::kFirstGoal || reason == GoalSwitchReason::kReached ||
              reason == GoalSwitchReason::kBlacklisted);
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
    if (params_.avoid_recent_goals) {
      abandon(goal_m_, trail_);  // its frontier may stay: not chosen right back
    }
    pending_reason_ = GoalSwitchReason::kReached;
  }
  has_goal_ = false;
  timer_running_ = false;
}

void GoalSelector::reportAborted() {
  if (has_goal_) {
    blacklist_.push_back(goal_m_);
    pending_reason_ = GoalSwitchReason::kBlacklisted;
    abort_to_check_ = true;
  }
  has_goal_ = false;
  timer_running_ = false;
}

bool GoalSelector::abortToCheck(Eigen::Vector2d& goal_m) const {
  if (!abort_to_check_ || blacklist_.empty()) {
    return false;
  }
  goal_m = blacklist_.back();
  return true;
}

void GoalSelector::withdrawAbort() {
  if (!abort_to_check_ || blacklist_.empty()) {
    return;
  }
  // Not blacklisted, but abandoned: while another candidate exists, no goal within
  // same_goal_radius_m of it is chosen right back (its frontier's next goal cell is often
  // beside the same obstacle: medium:12 nf aborted it again 4 s later, a flip-flop).
  abandon(blacklist_.back());
  blacklist_.pop_back();
  abort_to_check_ = false;
  if (pending_reason_ == GoalSwitchReason::kBlacklisted) {
    pending_reason_ = GoalSwitchReason::kGoalGone;
  }
}

void GoalSelector::reportPreempted() {}

}  // namespace go2_frontier
