#include "go2_frontier/frontier_mission.h"
#include "go2_frontier/param_checks.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace go2_frontier {

const char* toString(MissionState state) {
  switch (state) {
    case MissionState::kWaiting:
      return "waiting";
    case MissionState::kExploring:
      return "exploring";
    case MissionState::kRobotBlocked:
      return "robot_blocked";
    case MissionState::kNoReachableFrontier:
      return "no_reachable_frontier";
    case MissionState::kFinished:
      return "finished";
  }
  return "";
}

FrontierMission::FrontierMission(const FrontierPlannerParams& core, const MissionParams& mission,
                                 std::shared_ptr<const FrontierScorer> scorer)
    : params_(mission), core_(core, std::move(scorer)) {
  requireIntInRange("finished_after_cycles", mission.finished_after_cycles, 1, 1000000);
  requireNonNegative("goal_replan_shift_m", mission.goal_replan_shift_m);
  requireNonNegative("blocked_spot_s", mission.blocked_spot_s);
  requireNonNegative("blocked_spot_radius_m", mission.blocked_spot_radius_m);
  requireNonNegative("blocked_spot_ahead_m", mission.blocked_spot_ahead_m);
  requireNonNegative("stuck_window_s", mission.stuck_window_s);
  requireNonNegative("stuck_max_move_m", mission.stuck_max_move_m);
  requireNonNegative("unreachable_finish_s", mission.unreachable_finish_s);
  requireNonNegative("recovery_replan_max_shift_m", mission.recovery_replan_max_shift_m);
}

void FrontierMission::makePlan(const std::vector<Eigen::Vector2d>& poses_m,
                               const Eigen::Vector2d& goal_m, const Eigen::Vector2d& look_at_m,
                               double length_m, bool to_start, double now_s) {
  const int64_t now_ns = static_cast<int64_t>(std::llround(now_s * 1e9));
  last_stamp_ns_ = std::max(now_ns, last_stamp_ns_ + 1);
  plan_.stamp_ns = last_stamp_ns_;
  plan_.poses_m = poses_m;
  plan_.goal_m = goal_m;
  plan_.look_at_m = look_at_m;
  plan_.length_m = length_m;
  plan_.to_start = to_start;
  controller_recovering_ = false;  // until the controller reports on this plan
}

MissionStep FrontierMission::step(const CycleInput& in) {
  MissionStep out;
  if (!have_start_) {
    start_m_ = in.robot_m;
    have_start_ = true;
  }
  now_s_ = in.now_s;
  history_.emplace_back(in.now_s, in.robot_m);
  // Keep one sample at or before the window's start (it shows the window is covered).
  while (history_.size() > 1 && history_[1].first <= in.now_s - params_.stuck_window_s) {
    history_.erase(history_.begin());
  }
  blocked_.erase(std::remove_if(blocked_.begin(), blocked_.end(),
                                [&](const BlockedSpot& b) { return b.until_s <= in.now_s; }),
                 blocked_.end());
  CycleInput with_blocked = in;
  for (const BlockedSpot& b : blocked_) {
    with_blocked.blocked_m.push_back(b.centre_m);
  }
  with_blocked.blocked_radius_m = params_.blocked_spot_radius_m;
  out.cycle = core_.runCycle(with_blocked);
  const CycleResult& r = out.cycle;
  out.switch_reason = r.goal_changed ? r.switch_reason : GoalSwitchReason::kNone;
  // blocked_spot_on_timeout: the selector blacklisted the goal for lack of progress (goal
  // switches keep resetting the controller's own recovery ladder, so it may never
  // abort); if the robot stood still on the way, the spot ahead is blocked as after an
  // abort, and the next cycle plans anew even for the same goal.
  if (params_.blocked_spot_on_timeout && r.goal_timed_out && blockAhead()) {
    force_plan_ = true;
  }
  switch (r.status) {
    case CycleResult::Status::kRobotBlocked:
      if (state_ != MissionState::kFinished && state_ != MissionState::kNoReachableFrontier) {
        state_ = MissionState::kRobotBlocked;  // the plan in force stays
      }
      break;
    case CycleResult::Status::kNoFrontier: {
      if (params_.blocked_spot_lift && r.open_unreachable > 0 && !blocked_.empty()) {
        // The frontiers left may be behind a blocked spot: the next cycle plans without
        // them (this one stays transient, the plan in force stays).
        out.blocked_lifted = static_cast<int>(blocked_.size());
        blocked_.clear();
        break;
      }
      // Settled with only frontiers behind too narrow passages left, no blocked spot in
      // force (with blocked_spot_lift the lift above has cleared them): nothing will change
      // while the robot stands.
      const bool unreachable_only =
          state_ == MissionState::kNoReachableFrontier && r.open_unreachable > 0;
      const bool give_up = unreachable_only && blocked_.empty() &&
                           params_.unreachable_finish_s > 0.0 &&
                           in.now_s - no_reachable_since_s_ >= params_.unreachable_finish_s;
      if (!give_up && (++no_frontier_cycles_ < params_.finished_after_cycles ||
                       state_ == MissionState::kFinished || unreachable_only)) {
        break;  // transient (the plan in force stays), or already settled
      }
      const bool closed = r.open_unreachable == 0 || give_up;
      if (give_up) {
        out.unreachable_left = r.open_unreachable;
      } else if (!closed) {
        no_reachable_since_s_ = in.now_s;
      }
      state_ = closed ? MissionState::kFinished : MissionState::kNoReachableFrontier;
      has_goal_plan_ = false;
      if (closed && params_.return_to_start && !returned_to_start_) {
        std::vector<Eigen::Vector2d> home;
        double length_m = 0.0;
        if (core_.planTo(in.robot_m, start_m_, home, length_m)) {
          makePlan(home, start_m_, start_m_, length_m, true, in.now_s);
          returned_to_start_ = true;
          out.new_plan = true;
          break;
        }
      }
      makePlan({}, in.robot_m, in.robot_m, 0.0, false, in.now_s);  // stop
      out.new_plan = true;
      break;
    }
    case CycleResult::Status::kGoalSelected: {
      no_frontier_cycles_ = 0;
      state_ = MissionState::kExploring;
      returned_to_start_ = false;
      const FrontierCandidate& sel = r.candidates[static_cast<size_t>(r.selected)];
      if (!sel.reachable) {
        break;  // held goal: keep the plan in force
      }
      const double shift_m = (sel.cluster.goal_m - plan_.goal_m).norm();
      const bool moved = has_goal_plan_ && shift_m > params_.goal_replan_shift_m;
      const bool recovery_replan = params_.replan_while_recovering && controller_recovering_ &&
                                   has_goal_plan_ && !r.goal_changed &&
                                   shift_m <= params_.recovery_replan_max_shift_m;
      if (force_plan_ || r.goal_changed || !has_goal_plan_ || moved || recovery_replan) {
        if (r.plan_m.empty()) {
          out.astar_failed = true;
        } else {
          makePlan(r.plan_m, sel.cluster.goal_m, sel.cluster.centroid_m, r.plan_length_m, false,
                   in.now_s);
          has_goal_plan_ = true;
          force_plan_ = false;
          out.new_plan = true;
        }
      }
      break;
    }
  }
  out.state = state_;
  out.plan = plan_;
  out.exploration_finished = state_ == MissionState::kFinished;
  return out;
}

const Plan& FrontierMission::ensurePlan(double now_s) {
  if (!plan_.valid()) {
    makePlan({}, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), 0.0, false, now_s);
  }
  return plan_;
}

bool FrontierMission::onControllerStatus(ControllerState state, int64_t plan_stamp_ns) {
  if (plan_.valid() && plan_stamp_ns == plan_.stamp_ns) {
    controller_recovering_ = state == ControllerState::kRecovering;
  }
  if (!plan_.valid() || plan_stamp_ns != plan_.stamp_ns || handled_stamp_ns_ == plan_stamp_ns) {
    return false;  // not about the plan in force, or already handled
  }
  const bool settled =
      state_ == MissionState::kFinished || state_ == MissionState::kNoReachableFrontier;
  switch (state) {
    case ControllerState::kReached:
      handled_stamp_ns_ = plan_stamp_ns;
      if (!settled) {
        core_.selector().reportReached();
      }
      force_plan_ = true;
      return true;
    case ControllerState::kAborted:
      handled_stamp_ns_ = plan_stamp_ns;
      if (!settled) {
        core_.selector().reportAborted();
        blockAhead();
      }
      force_plan_ = true;
      return true;
    case ControllerState::kPreempted:
      core_.selector().reportPreempted();
      return false;
    default:
      return false;
  }
}

bool FrontierMission::blockAhead() {
  if (params_.blocked_spot_s <= 0.0 || plan_.poses_m.size() < 2 || history_.empty() ||
      history_.front().first > now_s_ - params_.stuck_window_s) {
    return false;  // off, no path, or not watched for a whole window yet
  }
  const Eigen::Vector2d robot = history_.back().second;
  for (const auto& h : history_) {
    if ((h.second - robot).norm() > params_.stuck_max_move_m) {
      return false;  // it moved: not stuck on the way (e.g. the goal was seen inside an obstacle)
    }
  }
  // The plan pose nearest the robot, then blocked_spot_ahead_m along the plan.
  const std::vector<Eigen::Vector2d>& p = plan_.poses_m;
  size_t k = 0;
  for (size_t i = 1; i < p.size(); ++i) {
    if ((p[i] - robot).squaredNorm() < (p[k] - robot).squaredNorm()) {
      k = i;
    }
  }
  double left = params_.blocked_spot_ahead_m;
  Eigen::Vector2d spot = p[k];
  for (size_t i = k; i + 1 < p.size(); ++i) {
    const double seg = (p[i + 1] - p[i]).norm();
    if (seg >= left) {
      spot = p[i] + (p[i + 1] - p[i]) * (left / seg);
      left = 0.0;
      break;
    }
    left -= seg;
    spot = p[i + 1];
  }
  if (left > 0.0) {
    return false;  // stuck within blocked_spot_ahead_m of the goal: the goal's blacklist covers it
  }
  blocked_.push_back({spot, now_s_ + params_.blocked_spot_s});
  return true;
}

}  // namespace go2_frontier
