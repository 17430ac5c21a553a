#include "go2_control/controller.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace go2_control {
namespace {

// A recovery turn is blocked when less than this fraction of its lookahead is free (it
// stalls: a creeping turn that small makes no headway).
constexpr double kTurnBlocked = 0.1;

double wrap(double a) {
  return std::remainder(a, 2.0 * M_PI);
}

std::string fmt(const char* f, double a, double b = 0.0, double c = 0.0, double d = 0.0) {
  char buf[256];
  std::snprintf(buf, sizeof(buf), f, a, b, c, d);
  return buf;
}

Eigen::Vector2d toLocal(const Pose2D& pose, const Eigen::Vector2d& p) {
  const double c = std::cos(pose.yaw_rad), s = std::sin(pose.yaw_rad);
  const Eigen::Vector2d d(p.x() - pose.x_m, p.y() - pose.y_m);
  return Eigen::Vector2d(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
}

Eigen::Vector2d toMap(const Pose2D& pose, const Eigen::Vector2d& l) {
  const double c = std::cos(pose.yaw_rad), s = std::sin(pose.yaw_rad);
  return Eigen::Vector2d(pose.x_m + c * l.x() - s * l.y(), pose.y_m + s * l.x() + c * l.y());
}

bool finite(const Pose2D& p) {
  return std::isfinite(p.x_m) && std::isfinite(p.y_m) && std::isfinite(p.yaw_rad);
}

bool finite(const Twist2D& t) {
  return std::isfinite(t.vx_mps) && std::isfinite(t.vy_mps) && std::isfinite(t.wz_radps);
}

}  // namespace

int Grid2D::valueAt(double x_m, double y_m) const {
  if (!(resolution_m > 0.0) || width <= 0 || height <= 0) {
    return -1;
  }
  const int ix = static_cast<int>(std::floor((x_m - origin_x_m) / resolution_m));
  const int iy = static_cast<int>(std::floor((y_m - origin_y_m) / resolution_m));
  if (ix < 0 || iy < 0 || ix >= width || iy >= height) {
    return -1;
  }
  const std::size_t i = static_cast<std::size_t>(iy) * width + ix;
  return i < data.size() ? data[i] : -1;
}

const char* toString(ControllerState s) {
  switch (s) {
    case ControllerState::Idle:
      return "IDLE";
    case ControllerState::Active:
      return "ACTIVE";
    case ControllerState::Reached:
      return "REACHED";
    case ControllerState::Aborted:
      return "ABORTED";
    case ControllerState::Preempted:
      return "PREEMPTED";
    case ControllerState::Recovering:
      return "RECOVERING";
  }
  return "?";
}

Controller::Controller(const ControllerConfig& config) : config_(config), obstacles_(config_) {
  config_.validate();
}

void Controller::reset() {
  *this = Controller(config_);
}

const char* Controller::stepName() const {
  switch (step_) {
    case Step::None:
      return "";
    case Step::BackOff:
      return "back_off";
    case Step::Turn:
      return "turn";
    case Step::Shift:
      return "shift";
    case Step::Reapproach:
      return "reapproach";
  }
  return "";
}

ControllerStatus Controller::makeStatus() const {
  ControllerStatus s;
  s.state = state_;
  s.plan_stamp_ns = plan_stamp_ns_;
  s.plan_seq = plan_seq_;
  s.goal = goal_;
  s.distance_to_goal_m = path_.empty() ? 0.0 : remaining_m_;
  s.path_length_m = odometer_m_;
  s.message = message_;
  s.failed_recoveries = failed_ladders_;
  return s;
}

void Controller::abort(const std::string& reason) {
  state_ = ControllerState::Aborted;
  message_ = reason;
  step_ = Step::None;
}

std::string Controller::rejectReason(const Plan& plan,
                                     const std::shared_ptr<const Grid2D>& occupancy) const {
  if (plan.frame_id != config_.map_frame) {
    return "plan frame '" + plan.frame_id + "' is not the controller's map frame '" +
           config_.map_frame + "'";
  }
  for (std::size_t i = 0; i < plan.poses.size(); ++i) {
    if (!finite(plan.poses[i])) {
      return "plan pose " + std::to_string(i) + " of " + std::to_string(plan.poses.size()) +
             " is not finite";
    }
  }
  const Pose2D& g = plan.poses.back();
  if (occupancy && occupancy->frame_id == config_.map_frame) {
    const int v = occupancy->valueAt(g.x_m, g.y_m);
    if (v >= config_.occupied_threshold) {
      return fmt("goal (%.2f, %.2f) is inside an obstacle (projected_map cell = %.0f)", g.x_m,
                 g.y_m, v);
    }
  }
  const int n = obstacles_.countNear(g.x_m, g.y_m, config_.goal_obstacle_radius_m);
  if (n >= config_.goal_obstacle_min_points) {
    return fmt("goal (%.2f, %.2f) is inside an obstacle (%.0f lidar points within %.2f m)", g.x_m,
               g.y_m, n, config_.goal_obstacle_radius_m);
  }
  return "";
}

void Controller::handlePlan(const std::shared_ptr<const Plan>& plan, const Pose2D& pose, double now,
                            ControllerOutput& out) {
  ++stats_.plans_received;
  const bool running = state_ == ControllerState::Active || state_ == ControllerState::Recovering;
  auto preemptCurrent = [&](const std::string& why) {
    if (running) {
      out.has_preempted = true;
      out.preempted = makeStatus();
      out.preempted.state = ControllerState::Preempted;
      out.preempted.message = why;
    }
  };
  const std::string id = std::to_string(plan->stamp_ns * 1e-9);
  if (plan->poses.empty()) {
    preemptCurrent("cancelled by an empty plan");
    plan_stamp_ns_ = plan->stamp_ns;
    plan_seq_ = plan->seq;
    path_ = PathGeometry();
    remaining_m_ = 0.0;
    state_ = ControllerState::Idle;
    step_ = Step::None;
    message_ = "cancelled by an empty plan";
    return;
  }
  const std::string reason = rejectReason(*plan, nullptr);
  const Pose2D& g = plan->poses.back();
  const bool same_goal =
      running && reason.empty() &&
      std::hypot(g.x_m - goal_.x_m, g.y_m - goal_.y_m) <= config_.same_goal_radius_m;
  if (!same_goal) {
    preemptCurrent("preempted by the plan stamped " + id + " s");
  }
  plan_stamp_ns_ = plan->stamp_ns;
  plan_seq_ = plan->seq;
  if (!reason.empty()) {
    ++stats_.plans_rejected;
    path_ = PathGeometry();
    remaining_m_ = 0.0;
    goal_ = finite(g) ? g : Pose2D();
    abort(reason);
    return;
  }
  std::vector<Eigen::Vector2d> pts;
  if (plan->poses.size() == 1) {
    pts.emplace_back(pose.x_m, pose.y_m);  // a bare goal: the straight line to it
  }
  for (const Pose2D& p : plan->poses) {
    pts.emplace_back(p.x_m, p.y_m);
  }
  path_ = PathGeometry(pts);
  goal_ = g;
  project_whole_path_ = true;
  proj_ = path_.project(Eigen::Vector2d(pose.x_m, pose.y_m), 0, -1.0);
  remaining_m_ = path_.length() - proj_.arc_m;
  if (same_goal) {
    // Progress is the remaining path distance to the goal, comparable across plans to the
    // same goal: the stuck timer, the best distance and the recovery count are kept (a
    // planner re-sending a plan through a wall every second still gets ABORTED). A plan
    // much longer than the best so far is a detour: progress is measured from it.
    if (remaining_m_ > best_remaining_m_ + config_.detour_reset_m) {
      best_remaining_m_ = remaining_m_;
      ladder_best_remaining_m_ = remaining_m_;
      progress_time_s_ = now;
    }
    return;
  }
  state_ = ControllerState::Active;
  message_ = "tracking";
  failed_ladders_ = 0;
  step_ = Step::None;
  ladder_log_.clear();
  best_remaining_m_ = remaining_m_;
  progress_time_s_ = now;
  blocked_since_s_ = -1.0;
}

Twist2D Controller::collisionScaled(const Twist2D& t, ControllerDiagnostics& diag, double padding_m,
                                    double side_padding_m) const {
  const double s = obstacles_.speedMeasure(t);
  // The slow recovery moves (smaller padding) stop at half the distance.
  const double stop = padding_m < config_.footprint_padding_m ? 0.5 * config_.stop_distance_m
                                                              : config_.stop_distance_m;
  double k = 1.0;
  if (s > 1e-9) {
    const double reach = s * config_.collision_lookahead_s;
    const double d = obstacles_.firstContactDistance(t, reach + stop, config_.collision_step_m,
                                                     padding_m, side_padding_m);
    if (std::isfinite(d)) {
      k = std::clamp((d - stop) / reach, 0.0, 1.0);
    }
  }
  diag.collision_factor = k;
  return Twist2D{t.vx_mps * k, t.vy_mps * k, t.wz_radps * k};
}

double Controller::terrainFactor(const Grid2D* terrain, double from_arc_m) const {
  if (!terrain || terrain->frame_id != config_.map_frame || !(terrain->resolution_m > 0.0) ||
      config_.terrain_lookahead_m <= 0.0) {
    return 1.0;
  }
  const double step = std::max(terrain->resolution_m, 0.02);
  const double half_w = 0.5 * config_.footprint_width_m;
  int worst = -1;
  for (double s = from_arc_m; s <= from_arc_m + config_.terrain_lookahead_m; s += step) {
    const Eigen::Vector2d c = path_.pointAt(s);
    const Eigen::Vector2d a = path_.pointAt(s + step) - path_.pointAt(std::max(0.0, s - step));
    const Eigen::Vector2d n = a.norm() > 1e-9
                                  ? Eigen::Vector2d(Eigen::Vector2d(-a.y(), a.x()) / a.norm())
                                  : Eigen::Vector2d(Eigen::Vector2d::Zero());
    for (double off : {-half_w, 0.0, half_w}) {
      const Eigen::Vector2d q = c + off * n;
      worst = std::max(worst, terrain->valueAt(q.x(), q.y()));
    }
    if (s >= path_.length()) {
      break;
    }
  }
  if (worst <= config_.terrain_free_difficulty) {
    return 1.0;
  }
  const double x = static_cast<double>(std::min(worst, 100) - config_.terrain_free_difficulty) /
                   (100.0 - config_.terrain_free_difficulty);
  return 1.0 - config_.terrain_speed_reduction * x;
}

Twist2D Controller::track(const ControllerInput& in, ControllerDiagnostics& diag) {
  const Eigen::Vector2d p(in.pose.x_m, in.pose.y_m);
  proj_ = path_.project(p, project_whole_path_ ? 0 : proj_.segment,
                        project_whole_path_ ? -1.0 : config_.max_lookahead_m + 2.0);
  project_whole_path_ = false;
  remaining_m_ = path_.length() - proj_.arc_m;
  diag.progress_m = proj_.arc_m;
  diag.cross_track_m = proj_.cross_track_m;
  const Eigen::Vector2d goal(goal_.x_m, goal_.y_m);
  if ((goal - p).norm() <= config_.goal_tolerance_m &&
      remaining_m_ <= config_.goal_tolerance_m + config_.min_lookahead_m) {
    state_ = ControllerState::Reached;
    step_ = Step::None;
    remaining_m_ = 0.0;
    message_ = fmt("reached (%.2f, %.2f) within %.2f m", goal_.x_m, goal_.y_m, (goal - p).norm());
    return Twist2D();
  }
  const double speed = std::hypot(in.velocity.vx_mps, in.velocity.vy_mps);
  const double L = std::clamp(speed * config_.lookahead_time_s, config_.min_lookahead_m,
                              config_.max_lookahead_m);
  const Eigen::Vector2d la = path_.lookahead(p, proj_, L);
  diag.lookahead_m = L;
  diag.lookahead_point_map = la;
  const Eigen::Vector2d l = toLocal(in.pose, la);
  const double angle = std::atan2(l.y(), l.x());
  Twist2D t;
  if (std::abs(angle) <= config_.rotate_to_heading_angle_rad) {
    reversing_ = false;
  }
  if (std::abs(angle) > config_.rotate_to_heading_angle_rad) {
    diag.rotating_to_heading = true;
    t.wz_radps = std::clamp(config_.heading_gain * angle, -config_.rotate_to_heading_wz_radps,
                            config_.rotate_to_heading_wz_radps);
    Twist2D turn = collisionScaled(t, diag, config_.footprint_padding_m);
    if (config_.turn_walk_speed_mps > 0.0 && diag.collision_factor >= 1.0 && l.norm() > 1e-6) {
      // Walk toward the lookahead while turning to it (in the base frame, so the direction
      // follows the turn); only when that is as free as the turn alone, else turn in place.
      const Eigen::Vector2d u = l.normalized();
      double k = config_.turn_walk_speed_mps;
      if (std::abs(u.y()) * k > config_.max_vy_mps) {
        k = config_.max_vy_mps / std::abs(u.y());
      }
      ControllerDiagnostics walk_diag = diag;
      const Twist2D walk = collisionScaled(Twist2D{k * u.x(), k * u.y(), t.wz_radps}, walk_diag,
                                           config_.footprint_padding_m);
      if (walk_diag.collision_factor >= 1.0) {
        walk_diag.turn_walking = true;
        diag = walk_diag;
        turn = walk;
      }
    }
    if (!config_.allow_reversing || l.x() >= 0.0) {
      return turn;
    }
    // Can it turn all the way to face the lookahead? (Not only the next second: in a
    // narrow dead end a turn that starts free can jam half way.)
    // Once backing up, it keeps backing up until the whole turn is free with an extra
    // margin (no flip-flopping between the two in a tight spot).
    const double r_eff = obstacles_.speedMeasure(Twist2D{0.0, 0.0, 1.0});
    const double margin = config_.footprint_padding_m + (reversing_ ? 0.05 : 0.0);
    const bool turn_free =
        diag.collision_factor >= 1.0 &&
        std::isinf(obstacles_.firstContactDistance(
            Twist2D{0.0, 0.0, std::copysign(1.0, angle)},
            r_eff * std::abs(angle) + config_.stop_distance_m, config_.collision_step_m, margin));
    if (turn_free) {
      reversing_ = false;
      return turn;
    }
    // Turning is obstructed and the path is behind: back up along it if that is freer.
    ControllerDiagnostics rev_diag = diag;
    const double v = -config_.backoff_speed_mps;
    Twist2D r{v, 0.0, v * 2.0 * l.y() / std::max(l.squaredNorm(), 1e-6)};
    if (std::abs(r.wz_radps) > config_.max_wz_radps) {
      r.vx_mps *= config_.max_wz_radps / std::abs(r.wz_radps);
      r.wz_radps = std::copysign(config_.max_wz_radps, r.wz_radps);
    }
    const Twist2D back = collisionScaled(r, rev_diag, config_.recovery_padding_m);
    if (rev_diag.collision_factor > 0.0) {
      reversing_ = true;
      rev_diag.rotating_to_heading = false;
      rev_diag.reversing = true;
      diag = rev_diag;
      return back;
    }
    return turn;
  }
  const double d2 = std::max(l.squaredNorm(), 1e-6);
  const double kappa = 2.0 * l.y() / d2;
  diag.curvature_1pm = kappa;
  double f_c = 1.0;
  if (std::abs(kappa) > 1e-9 && 1.0 / std::abs(kappa) < config_.regulated_min_radius_m) {
    f_c = (1.0 / std::abs(kappa)) / config_.regulated_min_radius_m;
  }
  const double clearance = obstacles_.clearanceAhead(config_.proximity_lateral_margin_m);
  diag.clearance_ahead_m = clearance;
  const double f_p = config_.proximity_slowdown_m > 0.0
                         ? std::clamp(clearance / config_.proximity_slowdown_m, 0.0, 1.0)
                         : 1.0;
  const double f_t = terrainFactor(in.terrain.get(), proj_.arc_m);
  double f_a = 1.0;
  if (config_.approach_distance_m > 0.0 && remaining_m_ < config_.approach_distance_m) {
    f_a = std::max(remaining_m_ / config_.approach_distance_m,
                   config_.approach_min_speed_mps / config_.max_speed_mps);
  }
  diag.curvature_factor = f_c;
  diag.proximity_factor = f_p;
  diag.terrain_factor = f_t;
  diag.approach_factor = f_a;
  // As Nav2's RPP: the regulated speed is floored at min_speed_mps (a floor, not a stop:
  // the collision check below stops the robot before an obstacle; a floor of a few cm/s
  // had it creep for minutes beside a door jamb). The terrain and the goal approach then
  // cap it (the approach with its own floor, approach_min_speed_mps), so neither is undone
  // by the floor.
  double f = f_c * f_p * f_t;
  if (config_.regulate_by_lowest_factor) {
    f = config_.lowest_factor_keeps_proximity ? std::min(f_c, f_t) * f_p
                                              : std::min({f_c, f_p, f_t});
  }
  double v = std::min({std::max(config_.max_speed_mps * f, config_.min_speed_mps),
                       config_.max_speed_mps * f_t, config_.max_speed_mps * f_a});
  double w = v * kappa;
  if (std::abs(w) > config_.max_wz_radps) {
    v *= config_.max_wz_radps / std::abs(w);
    w = std::copysign(config_.max_wz_radps, w);
  }
  t.vx_mps = v;
  t.wz_radps = w;
  if (config_.lateral_gain > 0.0 && std::abs(proj_.cross_track_m) <= config_.lateral_max_error_m) {
    // Towards the path, expressed in the base frame.
    const Eigen::Vector2d left(-proj_.tangent.y(), proj_.tangent.x());
    const Eigen::Vector2d corr = -config_.lateral_gain * proj_.cross_track_m * left;
    const double base_y =
        -std::sin(in.pose.yaw_rad) * corr.x() + std::cos(in.pose.yaw_rad) * corr.y();
    t.vy_mps = std::clamp(base_y, -config_.lateral_max_speed_mps, config_.lateral_max_speed_mps);
  }
  return narrowPassage(t, collisionScaled(t, diag, config_.footprint_padding_m), diag);
}

// A gap barely wider than the padded footprint (S2's drum in the 2 m corridor leaves
// 0.62 m for a 0.46 m padded footprint) stops the full-padding check at every lidar
// jitter. Slowly, the sides need less margin: the same command at up to narrow_speed_mps
// with recovery_padding_m at the sides; front and back (what the robot drives into) keep
// the full padding and stop distance, so nothing is approached closer head-on.
Twist2D Controller::narrowPassage(const Twist2D& desired, const Twist2D& scaled,
                                  ControllerDiagnostics& diag) const {
  const double v_desired = std::hypot(desired.vx_mps, desired.vy_mps);
  const double v_scaled = std::hypot(scaled.vx_mps, scaled.vy_mps);
  if (config_.narrow_speed_mps <= 0.0 || v_desired < 1e-9 || diag.collision_factor >= 1.0 ||
      v_scaled >= config_.narrow_speed_mps ||
      config_.recovery_padding_m >= config_.footprint_padding_m) {
    return scaled;
  }
  // At the creep speed (also up from a command the proximity slowdown made slower: beside
  // the drum it is ~0.05 m/s, and a metre of gap took 20 s), the same curvature.
  const double cap = config_.narrow_speed_mps / v_desired;
  const Twist2D slow{desired.vx_mps * cap, desired.vy_mps * cap, desired.wz_radps * cap};
  ControllerDiagnostics narrow = diag;
  const Twist2D out =
      collisionScaled(slow, narrow, config_.footprint_padding_m, config_.recovery_padding_m);
  if (std::hypot(out.vx_mps, out.vy_mps) <= v_scaled + 1e-9) {
    return scaled;
  }
  narrow.narrow_passage = true;
  diag = narrow;
  return out;
}

bool Controller::blockedTooLong(double now, const Twist2D& t, const ControllerDiagnostics& d) {
  const bool blocked = config_.blocked_timeout_s > 0.0 && d.collision_factor < 1.0 &&
                       !d.rotating_to_heading && !d.reversing &&
                       std::hypot(t.vx_mps, t.vy_mps) < config_.blocked_speed_mps;
  if (!blocked) {
    blocked_since_s_ = -1.0;
    return false;
  }
  if (blocked_since_s_ < 0.0) {
    blocked_since_s_ = now;
  }
  return now - blocked_since_s_ >= config_.blocked_timeout_s;
}

void Controller::startLadder(double now, const Pose2D& pose) {
  state_ = ControllerState::Recovering;
  blocked_since_s_ = -1.0;
  step_ = Step::BackOff;
  step_start_s_ = now;
  ladder_best_remaining_m_ = best_remaining_m_;
  backoff_start_ = Eigen::Vector2d(pose.x_m, pose.y_m);
  backoff_blocked_since_s_ = -1.0;
  shifts_in_ladder_ = 0;
  // Along the way it came: the newest trail point at least backoff_distance_m away.
  bool found = false;
  for (auto it = trail_.rbegin(); it != trail_.rend(); ++it) {
    if ((*it - backoff_start_).norm() >= config_.backoff_distance_m) {
      backoff_target_ = *it;
      found = true;
      break;
    }
  }
  // No trail (just spawned), or the way it came lies ahead (it turned round since, e.g. to
  // leave a room by the door it came in through): straight back. Before, a trail point
  // ahead skipped the back-off, and the ladder turned and re-approached with the nose at
  // the door's jamb for 100 s (study trial s1.sa.r14).
  if (!found || toLocal(pose, backoff_target_).x() >= 0.0) {
    backoff_target_ =
        backoff_start_ - config_.backoff_distance_m *
                             Eigen::Vector2d(std::cos(pose.yaw_rad), std::sin(pose.yaw_rad));
  }
  const Eigen::Vector2d l = toLocal(pose, backoff_target_);
  // Free behind? The reverse twist must get at least half the distance before contact.
  const double v = config_.backoff_speed_mps;
  const Twist2D t{-v, 0.0, l.x() < 0.0 ? -v * 2.0 * l.y() / std::max(l.squaredNorm(), 1e-6) : 0.0};
  const double free_behind = obstacles_.firstContactDistance(
      t, config_.backoff_distance_m, config_.collision_step_m, config_.recovery_padding_m);
  message_ = ladderMessage("");
  if (config_.backoff_distance_m <= 0.0 || l.x() >= 0.0 ||
      free_behind < 0.5 * config_.backoff_distance_m + 0.5 * config_.stop_distance_m) {
    ladder_log_ = "back-off skipped (not free behind)";
    startTurn(now, pose);
    return;
  }
  ladder_log_.clear();
  message_ += ": back_off";
}

void Controller::startTurn(double now, const Pose2D& pose) {
  step_ = Step::Turn;
  step_start_s_ = now;
  // Most open direction, preferring the path's direction among equally open ones.
  const int n = config_.open_direction_sectors;
  const std::vector<double> free =
      obstacles_.freeRanges(n, config_.open_direction_range_m, config_.recovery_padding_m);
  double path_dir = 0.0;
  if (!path_.empty()) {
    const Eigen::Vector2d l = toLocal(
        pose, path_.lookahead(Eigen::Vector2d(pose.x_m, pose.y_m), proj_, config_.max_lookahead_m));
    path_dir = std::atan2(l.y(), l.x());
  }
  double best_score = -std::numeric_limits<double>::infinity(), best_a = 0.0;
  for (int i = 0; i < n; ++i) {
    const double a = -M_PI + 2.0 * M_PI * i / n;
    const double score = free[i] + 0.25 * config_.open_direction_range_m * std::cos(a - path_dir);
    if (score > best_score + 1e-9) {
      best_score = score;
      best_a = a;
    }
  }
  turn_target_yaw_ = wrap(pose.yaw_rad + best_a);
  message_ = ladderMessage("turn");
  ladder_log_ += std::string(ladder_log_.empty() ? "" : ", ") + fmt("turn %+.2f rad", best_a);
}

std::string Controller::ladderMessage(const char* step) const {
  return "recovery " + std::to_string(failed_ladders_ + 1) + "/" +
         std::to_string(config_.max_recoveries) + (*step ? std::string(": ") + step : "");
}

void Controller::noteBlocked(double now, double collision_factor) {
  if (collision_factor > 0.0)
    backoff_blocked_since_s_ = -1.0;
  else if (backoff_blocked_since_s_ < 0.0)
    backoff_blocked_since_s_ = now;
}

bool Controller::blockedLongerThan(double now, double duration_s) const {
  return backoff_blocked_since_s_ >= 0.0 && now - backoff_blocked_since_s_ > duration_s;
}

bool Controller::startShift(double now, const Pose2D& pose) {
  if (config_.shift_distance_m <= 0.0)
    return false;
  // Free of new contact with the slow moves' padding, up to half the stop distance short;
  // scored by the nearest point's distance from there (a turn in place needs the
  // footprint's half-diagonal plus padding).
  const double stop = 0.5 * config_.stop_distance_m, radius = 1.5;
  const double here = obstacles_.nearestPointDistance(Eigen::Vector2d::Zero(), radius);
  double best = here + 0.01, best_s = 0.0;
  Eigen::Vector2d best_u = Eigen::Vector2d::Zero();
  const int n = 16;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * M_PI * i / n;
    const Eigen::Vector2d u(std::cos(a), std::sin(a));
    const double free = obstacles_.firstContactDistance(
        Twist2D{u.x() * config_.backoff_speed_mps, u.y() * config_.backoff_speed_mps, 0.0},
        config_.shift_distance_m + stop, config_.collision_step_m, config_.recovery_padding_m);
    const double s = std::min(config_.shift_distance_m, free - stop);
    if (s < 0.03)
      continue;
    const double score = obstacles_.nearestPointDistance(s * u, radius);
    if (score > best + 1e-9) {
      best = score;
      best_s = s;
      best_u = u;
    }
  }
  if (best_s <= 0.0)
    return false;
  ++shifts_in_ladder_;
  step_ = Step::Shift;
  step_start_s_ = now;
  backoff_blocked_since_s_ = -1.0;
  shift_start_ = Eigen::Vector2d(pose.x_m, pose.y_m);
  shift_target_ = toMap(pose, best_s * best_u);
  message_ = ladderMessage("shift");
  ladder_log_ += fmt(", wedged: shift %.2f m at %+.2f rad (nearest point %.2f -> %.2f m)", best_s,
                     std::atan2(best_u.y(), best_u.x()), here, best);
  return true;
}

Twist2D Controller::recover(const ControllerInput& in, ControllerDiagnostics& diag) {
  const double now = in.time_s;
  const Eigen::Vector2d p(in.pose.x_m, in.pose.y_m);
  if (step_ == Step::BackOff) {
    const double backed = (p - backoff_start_).norm();
    const bool done = backed >= config_.backoff_distance_m - 0.02 ||
                      now - step_start_s_ >= config_.backoff_timeout_s ||
                      blockedLongerThan(now, 1.0);
    if (!done) {
      const Eigen::Vector2d l = toLocal(in.pose, backoff_target_);
      const double v = -config_.backoff_speed_mps;
      Twist2D t{v, 0.0, l.x() < 0.0 ? v * 2.0 * l.y() / std::max(l.squaredNorm(), 1e-6) : 0.0};
      t.wz_radps = std::clamp(t.wz_radps, -config_.max_wz_radps, config_.max_wz_radps);
      t = collisionScaled(t, diag, config_.recovery_padding_m);
      noteBlocked(now, diag.collision_factor);
      return t;
    }
    ladder_log_ = fmt("backed off %.2f m", backed);
    startTurn(now, in.pose);
  }
  if (step_ == Step::Shift) {
    const double moved = (p - shift_start_).norm();
    const Eigen::Vector2d l = toLocal(in.pose, shift_target_);
    const bool done = l.norm() < 0.02 || now - step_start_s_ >= config_.backoff_timeout_s ||
                      blockedLongerThan(now, 1.0);
    if (!done) {
      // Straight at the target, at most backoff_speed_mps and max_vy_mps sideways.
      Eigen::Vector2d v = l.normalized() * std::min(config_.backoff_speed_mps, 2.0 * l.norm());
      if (std::abs(v.y()) > config_.max_vy_mps)
        v *= config_.max_vy_mps / std::abs(v.y());
      const Twist2D t =
          collisionScaled(Twist2D{v.x(), v.y(), 0.0}, diag, config_.recovery_padding_m);
      noteBlocked(now, diag.collision_factor);
      return t;
    }
    ladder_log_ += fmt(", shifted %.2f m", moved);
    startTurn(now, in.pose);
  }
  if (step_ == Step::Turn) {
    const double err = wrap(turn_target_yaw_ - in.pose.yaw_rad);
    if (std::abs(err) > config_.turn_tolerance_rad &&
        now - step_start_s_ < config_.turn_timeout_s) {
      Twist2D t;
      t.wz_radps = std::clamp(config_.heading_gain * err, -config_.rotate_to_heading_wz_radps,
                              config_.rotate_to_heading_wz_radps);
      const Twist2D turn = collisionScaled(t, diag, config_.recovery_padding_m);
      // Blocked this way round: the other way (the long way) if that is free; wedged
      // (neither is: each sweeps a corner into a point), a shift first.
      if (diag.collision_factor < kTurnBlocked) {
        ControllerDiagnostics other = diag;
        const Twist2D back =
            collisionScaled(Twist2D{0.0, 0.0, -t.wz_radps}, other, config_.recovery_padding_m);
        if (other.collision_factor >= kTurnBlocked) {
          diag = other;
          return back;
        }
        if (shifts_in_ladder_ < 2 && startShift(now, in.pose))
          return Twist2D();
      }
      return turn;
    }
    step_ = Step::Reapproach;
    step_start_s_ = now;
    message_ = ladderMessage("reapproach");
  }
  // Re-approach: track the path; progress beyond the best before the ladder ends it.
  const Twist2D t = track(in, diag);
  if (state_ == ControllerState::Reached) {
    return t;
  }
  if (remaining_m_ < ladder_best_remaining_m_ - config_.progress_distance_m) {
    state_ = ControllerState::Active;
    step_ = Step::None;
    message_ = "tracking (recovered)";
    failed_ladders_ = 0;
    best_remaining_m_ = remaining_m_;
    progress_time_s_ = now;
    return t;
  }
  // The re-approach keeps its full time even when blocked: a gap the ladder turned the
  // robot toward may open on the way (S2's drum gap: a 2 s cut ended three ladders in 6 s
  // and aborted the goals beyond it, the mission took 488 s instead of 167 s).
  if (now - step_start_s_ >= config_.reapproach_timeout_s) {
    ++failed_ladders_;
    if (failed_ladders_ >= config_.max_recoveries) {
      abort(fmt("stuck: no progress of %.2f m along the path after %.0f recovery ladders "
                "(last: ",
                config_.progress_distance_m, failed_ladders_) +
            ladder_log_ +
            fmt(", re-approached %.1f s); at (%.2f, %.2f), %.2f m from the goal",
                config_.reapproach_timeout_s, in.pose.x_m, in.pose.y_m, remaining_m_));
      return Twist2D();
    }
    startLadder(now, in.pose);
    return Twist2D();
  }
  return t;
}

Twist2D Controller::rateLimited(const Twist2D& d, double dt) const {
  // One factor for all three components: the step toward the desired twist is scaled as a
  // whole until each component's change is within its limit, so a blend between two
  // commands keeps their direction (from rest, a fraction of the desired twist: the same
  // arc, which the collision check passed). Limiting each component on its own would bend
  // the arc (e.g. a reverse turn starting -0.03 m/s with +0.08 rad/s, a tighter arc than
  // the -0.2 / +0.2 asked for); the final check then stopped a robot beside a wall for good.
  const double dvx = d.vx_mps - last_cmd_.vx_mps, dvy = d.vy_mps - last_cmd_.vy_mps,
               dwz = d.wz_radps - last_cmd_.wz_radps;
  double k = 1.0;
  auto limit = [&k, dt](double delta, double a) {
    if (std::abs(delta) > a * dt)
      k = std::min(k, a * dt / std::abs(delta));
  };
  limit(dvx, config_.accel_x_mps2);
  limit(dvy, config_.accel_y_mps2);
  limit(dwz, config_.accel_wz_radps2);
  Twist2D t;
  t.vx_mps = std::clamp(last_cmd_.vx_mps + k * dvx, -config_.max_vx_mps, config_.max_vx_mps);
  t.vy_mps = std::clamp(last_cmd_.vy_mps + k * dvy, -config_.max_vy_mps, config_.max_vy_mps);
  t.wz_radps =
      std::clamp(last_cmd_.wz_radps + k * dwz, -config_.max_wz_radps, config_.max_wz_radps);
  return t;
}

ControllerOutput Controller::update(const ControllerInput& in) {
  ControllerOutput out;
  ++stats_.updates;
  if (!finite(in.pose) || !std::isfinite(in.time_s)) {
    ++stats_.non_finite_pose;
    last_cmd_ = Twist2D();
    out.cmd = last_cmd_;
    out.status = makeStatus();
    return out;
  }
  const double dt = have_last_
                        ? std::clamp(in.time_s - last_time_s_, 0.0, 5.0 * config_.nominal_dt_s)
                        : config_.nominal_dt_s;
  now_s_ = in.time_s;
  const Eigen::Vector2d p(in.pose.x_m, in.pose.y_m);
  // Odometer: distance between points 1 cm apart, so the trot's sway and a standing
  // robot's jitter do not add up over a mission.
  if (!have_last_) {
    odometer_anchor_ = p;
  } else if ((p - odometer_anchor_).norm() >= 0.01) {
    odometer_m_ += (p - odometer_anchor_).norm();
    odometer_anchor_ = p;
  }
  if (trail_.empty() || (p - trail_.back()).norm() >= config_.trail_spacing_m) {
    trail_.push_back(p);
    const std::size_t max_n =
        static_cast<std::size_t>(config_.trail_length_m / config_.trail_spacing_m) + 1;
    while (trail_.size() > max_n) {
      trail_.pop_front();
    }
  }
  have_last_ = true;
  last_time_s_ = in.time_s;
  last_pose_ = in.pose;

  bool new_scan = false;
  if (in.scan && (!have_scan_ || in.scan->stamp_ns > last_scan_stamp_ns_)) {
    if (finite(in.scan->base_pose)) {
      obstacles_.addScan(*in.scan, &stats_);
      new_scan = true;
    } else {
      ++stats_.non_finite_pose;
    }
    have_scan_ = true;
    last_scan_stamp_ns_ = in.scan->stamp_ns;
  }
  obstacles_.setRobotPose(in.pose);

  if (in.plan &&
      (!have_plan_id_ || in.plan->stamp_ns != plan_stamp_ns_ || in.plan->seq != plan_seq_)) {
    have_plan_id_ = true;
    handlePlan(in.plan, in.pose, in.time_s, out);
    if (state_ == ControllerState::Active && in.occupancy) {
      const int v = in.occupancy->frame_id == config_.map_frame
                        ? in.occupancy->valueAt(goal_.x_m, goal_.y_m)
                        : -1;
      if (v >= config_.occupied_threshold) {
        ++stats_.plans_rejected;
        abort(fmt("goal (%.2f, %.2f) is inside an obstacle (projected_map cell = %.0f)", goal_.x_m,
                  goal_.y_m, v));
      }
    }
  }
  const bool running = state_ == ControllerState::Active || state_ == ControllerState::Recovering;
  if (running && new_scan) {
    const int n = obstacles_.countNear(goal_.x_m, goal_.y_m, config_.goal_obstacle_radius_m);
    if (n >= config_.goal_obstacle_min_points) {
      abort(fmt("goal (%.2f, %.2f) is inside an obstacle (%.0f lidar points within %.2f m)",
                goal_.x_m, goal_.y_m, n, config_.goal_obstacle_radius_m));
    }
  }
  // A new projected_map: is the goal an obstacle cell now?
  const bool new_grid = in.occupancy && in.occupancy.get() != last_occupancy_;
  last_occupancy_ = in.occupancy.get();
  if (new_grid && (state_ == ControllerState::Active || state_ == ControllerState::Recovering) &&
      in.occupancy->frame_id == config_.map_frame) {
    const int v = in.occupancy->valueAt(goal_.x_m, goal_.y_m);
    if (v >= config_.occupied_threshold) {
      abort(fmt("goal (%.2f, %.2f) is inside an obstacle (projected_map cell = %.0f)", goal_.x_m,
                goal_.y_m, v));
    }
  }

  Twist2D desired;
  if (state_ == ControllerState::Active && !have_scan_) {
    // Blind: no obstacle information yet. Hold still (the stuck timer does not run).
    message_ = "waiting for the first lidar scan";
    progress_time_s_ = in.time_s;
  } else if (state_ == ControllerState::Active) {
    if (message_ == "waiting for the first lidar scan") {
      message_ = "tracking";
    }
    desired = track(in, out.diag);
    if (state_ == ControllerState::Active) {
      const bool blocked = blockedTooLong(in.time_s, desired, out.diag);
      if (remaining_m_ < best_remaining_m_ - config_.progress_distance_m) {
        best_remaining_m_ = remaining_m_;
        progress_time_s_ = in.time_s;
      } else if (blocked || in.time_s - progress_time_s_ > config_.progress_timeout_s) {
        if (config_.max_recoveries == 0) {
          abort(blocked ? fmt("stuck: blocked by the collision check for %.1f s; at (%.2f, %.2f)",
                              config_.blocked_timeout_s, in.pose.x_m, in.pose.y_m)
                        : fmt("stuck: no progress of %.2f m along the path within %.1f s; at "
                              "(%.2f, %.2f)",
                              config_.progress_distance_m, config_.progress_timeout_s, in.pose.x_m,
                              in.pose.y_m));
        } else {
          startLadder(in.time_s, in.pose);
        }
        desired = Twist2D();
      }
    }
  } else if (state_ == ControllerState::Recovering) {
    desired = recover(in, out.diag);
  }
  if (!(state_ == ControllerState::Active || state_ == ControllerState::Recovering)) {
    desired = Twist2D();
  }
  out.diag.recovery_step = stepName();
  // Never a non-finite command: it would stay in the rate limiter's blend for good.
  if (!finite(desired)) {
    ++stats_.non_finite_command;
    desired = Twist2D();
  }
  out.diag.desired = desired;
  out.cmd = rateLimited(desired, dt);
  // The acceleration limits blend the previous command into the new one; the blend is
  // checked too (with the small recovery padding), so no command ever drives into a point.
  if (state_ == ControllerState::Active || state_ == ControllerState::Recovering) {
    ControllerDiagnostics d;
    out.cmd = collisionScaled(out.cmd, d, config_.recovery_padding_m);
  }
  last_cmd_ = out.cmd;
  out.status = makeStatus();
  return out;
}

}  // namespace go2_control
