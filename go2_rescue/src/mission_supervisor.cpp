#include <go2_rescue/mission_supervisor.h>

#include <go2_params/param_source.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace go2_rescue {
namespace {

// Sample times are multiples of the sample period; a lockstep boundary counts as
// reaching one when it is within this of it (k * 0.02 is not exact in binary).
constexpr double kTimeEps = 1e-6;

double roundTo(double v, double scale) {
  return std::round(v * scale) / scale;
}

std::string formatSeconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g", s);
  return buf;
}

void require(bool ok, const std::string& field, const std::string& why) {
  if (!ok)
    throw std::invalid_argument("supervisor config '" + field + "': " + why);
}

// A goal in force: the controller follows the plan (ACTIVE) or works on it (RECOVERING).
bool goalInForce(ControllerState s) {
  return s == ControllerState::Active || s == ControllerState::Recovering;
}

}  // namespace

SupervisorConfig readSupervisorConfig(const go2_params::ParamSource& s, SupervisorConfig c) {
  using go2_params::readInRange;
  using go2_params::readPositive;
  readPositive(s, "supervisor/silence_timeout_s", c.silence_timeout_s);
  readPositive(s, "supervisor/explored_confirm_s", c.explored_confirm_s);
  readPositive(s, "supervisor/match_radius_m", c.match_radius_m);
  readPositive(s, "supervisor/fall_timeout_s", c.fall_timeout_s);
  readPositive(s, "supervisor/sample_period_s", c.sample_period_s);
  readInRange(s, "supervisor/flip_flop_window", c.flip_flop_window, 1, 1000);
  readPositive(s, "supervisor/same_goal_radius_m", c.same_goal_radius_m);
  readPositive(s, "supervisor/standstill_min_move_m", c.standstill_min_move_m);
  readPositive(s, "supervisor/stalled_max_move_m", c.stalled_max_move_m);
  readPositive(s, "supervisor/stalled_max_turn_rad", c.stalled_max_turn_rad);
  go2_params::readBool(s, "supervisor/end_when_all_confirmed", c.end_when_all_confirmed);
  return c;
}

const char* toString(Outcome o) {
  switch (o) {
    case Outcome::Running:
      return "RUNNING";
    case Outcome::Completed:
      return "COMPLETED";
    case Outcome::TimedOut:
      return "TIMED_OUT";
    case Outcome::Explored:
      return "EXPLORED";
    case Outcome::Failed:
      return "FAILED";
  }
  return "UNKNOWN";
}

MissionSupervisor::MissionSupervisor(const SupervisorConfig& config,
                                     std::vector<GroundTruthVictim> victims)
    : config_(config), victims_(std::move(victims)) {
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  require(positive(config_.budget_s), "budget_s", "must be finite and > 0");
  require(positive(config_.silence_timeout_s), "silence_timeout_s", "must be finite and > 0");
  require(positive(config_.explored_confirm_s), "explored_confirm_s", "must be finite and > 0");
  require(positive(config_.match_radius_m), "match_radius_m", "must be finite and > 0");
  require(positive(config_.fall_timeout_s), "fall_timeout_s", "must be finite and > 0");
  require(positive(config_.sample_period_s), "sample_period_s", "must be finite and > 0");
  require(config_.flip_flop_window >= 1, "flip_flop_window", "must be >= 1");
  require(positive(config_.same_goal_radius_m), "same_goal_radius_m", "must be finite and > 0");
  require(positive(config_.standstill_min_move_m), "standstill_min_move_m",
          "must be finite and > 0");
  require(positive(config_.stalled_max_move_m), "stalled_max_move_m", "must be finite and > 0");
  require(positive(config_.stalled_max_turn_rad), "stalled_max_turn_rad", "must be finite and > 0");
  for (const std::string& w : config_.watched) {
    require(w == "planner" || w == "controller" || w == "victims", "watched",
            "'" + w + "' is not one of planner, controller, victims");
  }
  for (const GroundTruthVictim& v : victims_) {
    require(std::isfinite(v.x_m) && std::isfinite(v.y_m), "victims",
            "ground-truth victim '" + v.name + "' has a non-finite position");
  }
  victim_matched_.assign(victims_.size(), 0);
  status_.victims_total = static_cast<int>(victims_.size());
  m_.victims_total = status_.victims_total;
}

void MissionSupervisor::onPlannerCycle(double t_s, const PlannerReport& r) {
  if (finished())
    return;
  last_heard_s_["planner"] = t_s;
  if (r.exploration_finished && !exploration_finished_)
    finished_since_s_ = t_s;
  exploration_finished_ = r.exploration_finished;
  if (!r.has_goal)
    return;
  ++decisions_;
  ++m_.frontier_decisions;
  // A switch is what the planner reports, or a goal that moved farther than
  // same_goal_radius_m without a report: the metric must not depend on the planner's
  // own account of what counts as the same goal (a neighbour frontier taking the goal
  // silently was an A-B-A-B the planner's flag did not show).
  if (has_goal_ && (r.goal_changed || std::hypot(r.goal_x_m - goal_x_m_, r.goal_y_m - goal_y_m_) >
                                          config_.same_goal_radius_m)) {
    ++m_.goal_switches;
    // A return to a goal given up within the last `flip_flop_window` decisions.
    while (!abandoned_.empty() &&
           decisions_ - abandoned_.front().decision > std::uint64_t(config_.flip_flop_window)) {
      abandoned_.pop_front();
    }
    for (const Abandoned& a : abandoned_) {
      if (std::hypot(a.x_m - r.goal_x_m, a.y_m - r.goal_y_m) <= config_.same_goal_radius_m) {
        ++m_.flip_flops;
        break;
      }
    }
    abandoned_.push_back({decisions_, goal_x_m_, goal_y_m_});
  }
  has_goal_ = true;
  goal_x_m_ = r.goal_x_m;
  goal_y_m_ = r.goal_y_m;
}

void MissionSupervisor::onControllerStatus(double t_s, const ControllerReport& r) {
  if (finished())
    return;
  last_heard_s_["controller"] = t_s;
  const bool changed = !has_controller_ || r.state != last_controller_.state ||
                       r.plan_id != last_controller_.plan_id;
  if (changed) {
    if (r.state == ControllerState::Aborted)
      ++m_.aborted_goals;
    if (r.state == ControllerState::Recovering &&
        !(has_controller_ && last_controller_.state == ControllerState::Recovering)) {
      ++m_.recoveries;
    }
  }
  if (r.state != ControllerState::Active)
    active_whole_sample_ = false;
  if (!goalInForce(r.state))
    goal_whole_sample_ = false;
  has_controller_ = true;
  last_controller_ = r;
}

void MissionSupervisor::onVictimTracks(double t_s, const std::vector<TrackReport>& tracks) {
  if (finished())
    return;
  last_heard_s_["victims"] = t_s;
  // Tracks in id order so that several confirmations in one report are recorded
  // in a defined order whatever order the producer used.
  std::vector<const TrackReport*> order;
  for (const TrackReport& t : tracks) {
    if (t.state == TrackState::Confirmed && !confirmed_tracks_.count(t.id) &&
        std::isfinite(t.x_m) && std::isfinite(t.y_m)) {
      order.push_back(&t);
    }
  }
  std::sort(order.begin(), order.end(),
            [](const TrackReport* a, const TrackReport* b) { return a->id < b->id; });
  for (const TrackReport* t : order) {
    confirmed_tracks_[t->id] = true;
    Confirmation c;
    c.t_s = roundTo(t_s, 1e6);
    c.track_id = t->id;
    c.x_m = roundTo(t->x_m, 1e4);
    c.y_m = roundTo(t->y_m, 1e4);
    // The nearest ground-truth victim within the match radius (ties: first listed).
    int best = -1;
    double best_d = config_.match_radius_m;
    for (std::size_t i = 0; i < victims_.size(); ++i) {
      const double d = std::hypot(victims_[i].x_m - t->x_m, victims_[i].y_m - t->y_m);
      if (d <= best_d && (best < 0 || d < best_d)) {
        best = static_cast<int>(i);
        best_d = d;
      }
    }
    if (best < 0) {
      ++m_.false_confirmations;
    } else {
      c.victim = victims_[std::size_t(best)].name;
      if (!victim_matched_[std::size_t(best)]) {
        victim_matched_[std::size_t(best)] = 1;
        ++m_.victims_confirmed;
        if (!m_.first_victim_time_s)
          m_.first_victim_time_s = roundTo(t_s, 1e6);
      }
    }
    m_.confirmations.push_back(c);
  }
  status_.victims_confirmed = m_.victims_confirmed;
  status_.first_victim_time_s = m_.first_victim_time_s ? *m_.first_victim_time_s : -1.0;
}

void MissionSupervisor::onSimStatus(double t_s, const SimReport& r) {
  if (finished())
    return;
  if (r.fallen && !fallen_)
    fallen_since_s_ = t_s;
  fallen_ = r.fallen;
  sim_ = r;
  // Cumulative counters of the simulator, which starts with the mission.
  m_.falls = int(r.fall_count);
  m_.collisions = int(r.collision_count);
}

void MissionSupervisor::onMapAreas(double, double explored_m2, double covered_m2) {
  if (finished())
    return;
  if (std::isfinite(explored_m2))
    explored_m2_ = explored_m2;
  if (std::isfinite(covered_m2))
    covered_m2_ = covered_m2;
}

void MissionSupervisor::sample(double t_s, double x_m, double y_m, double yaw_rad) {
  const auto r = roundTo;
  m_.trajectory.push_back({r(t_s, 1e6), r(x_m, 1e4), r(y_m, 1e4), r(yaw_rad, 1e4)});
  m_.curves.t_s.push_back(r(t_s, 1e6));
  m_.curves.explored_m2.push_back(r(explored_m2_, 1e4));
  m_.curves.covered_m2.push_back(r(covered_m2_, 1e4));
  m_.curves.path_m.push_back(r(m_.path_length_m, 1e4));
  m_.curves.victims.push_back(m_.victims_confirmed);
  // A goal in force throughout the sample: the controller ACTIVE or RECOVERING (its ladder
  // works on the plan in force). Until 2026-12-24 only ACTIVE counted (standstill_active_s):
  // a robot standing through recovery ladders was not standing still (study trial
  // s1.sa.r14: 100 s at a door jamb, standstill 17 s).
  if (next_sample_ > 0 && goal_whole_sample_ && has_controller_ &&
      goalInForce(last_controller_.state)) {
    const double moved = std::hypot(x_m - sample_x_m_, y_m - sample_y_m_);
    const double turned = std::abs(std::remainder(yaw_rad - sample_yaw_rad_, 2.0 * M_PI));
    if (moved < config_.standstill_min_move_m) {
      m_.standstill_s += config_.sample_period_s;
      if (active_whole_sample_ && last_controller_.state == ControllerState::Active)
        m_.standstill_active_s += config_.sample_period_s;
    }
    if (moved < config_.stalled_max_move_m && turned < config_.stalled_max_turn_rad)
      m_.stalled_s += config_.sample_period_s;
  }
  sample_x_m_ = x_m;
  sample_y_m_ = y_m;
  sample_yaw_rad_ = yaw_rad;
  active_whole_sample_ = has_controller_ && last_controller_.state == ControllerState::Active;
  goal_whole_sample_ = has_controller_ && goalInForce(last_controller_.state);
  ++next_sample_;
}

bool MissionSupervisor::step(double t_s, double x_m, double y_m, double yaw_rad) {
  if (finished())
    return true;
  if (!std::isfinite(x_m) || !std::isfinite(y_m))
    return false;  // a bad pose is skipped (the path length would be poisoned)
  if (!started_) {
    started_ = true;
    start_t_s_ = t_s;
    last_x_m_ = x_m;
    last_y_m_ = y_m;
    for (const std::string& w : config_.watched) {
      if (!last_heard_s_.count(w))
        last_heard_s_[w] = t_s;  // silence counts from the mission start
    }
  }
  m_.path_length_m += std::hypot(x_m - last_x_m_, y_m - last_y_m_);
  last_x_m_ = x_m;
  last_y_m_ = y_m;
  status_.path_length_m = m_.path_length_m;
  status_.elapsed_s = t_s - start_t_s_;
  m_.sim_time_s = roundTo(t_s, 1e6);
  const double elapsed = t_s - start_t_s_;
  m_.mission_time_s = roundTo(elapsed, 1e6);
  if (elapsed + kTimeEps >= double(next_sample_) * config_.sample_period_s)
    sample(t_s, x_m, y_m, yaw_rad);

  // 1. every ground-truth victim matched by a CONFIRMED track
  if (config_.end_when_all_confirmed && !victims_.empty() &&
      m_.victims_confirmed == int(victims_.size())) {
    finish(Outcome::Completed, "all " + std::to_string(victims_.size()) + " victims confirmed",
           t_s);
    return true;
  }
  // 2. a fall without recovery, a lockstep error, or a silent component
  if (sim_.fallen_without_recovery) {
    finish(Outcome::Failed, "fell without recovery", t_s);
    return true;
  }
  if (fallen_ && t_s - fallen_since_s_ + kTimeEps >= config_.fall_timeout_s) {
    finish(Outcome::Failed,
           "fallen for " + formatSeconds(config_.fall_timeout_s) + " s without recovery", t_s);
    return true;
  }
  if (!sim_.lockstep_error.empty()) {
    finish(Outcome::Failed, "lockstep error: " + sim_.lockstep_error, t_s);
    return true;
  }
  for (const std::string& w : config_.watched) {
    if (t_s - last_heard_s_[w] + kTimeEps >= config_.silence_timeout_s) {
      finish(Outcome::Failed, w + " silent for " + formatSeconds(config_.silence_timeout_s) + " s",
             t_s);
      return true;
    }
  }
  // 3. exploration finished (and stayed so for explored_confirm_s)
  if (exploration_finished_ && t_s - finished_since_s_ + kTimeEps >= config_.explored_confirm_s) {
    finish(Outcome::Explored,
           "exploration finished with " + std::to_string(m_.victims_confirmed) + " of " +
               std::to_string(victims_.size()) + " victims confirmed",
           t_s);
    return true;
  }
  // 4. budget
  if (elapsed + kTimeEps >= config_.budget_s) {
    finish(Outcome::TimedOut, "budget " + formatSeconds(config_.budget_s) + " s used up", t_s);
    return true;
  }
  return false;
}

void MissionSupervisor::finish(Outcome outcome, const std::string& reason, double t_s) {
  status_.outcome = outcome;
  status_.reason = reason;
  m_.outcome = outcome;
  m_.reason = reason;
  m_.mission_time_s = roundTo(t_s - start_t_s_, 1e6);
  m_.sim_time_s = roundTo(t_s, 1e6);
}

MissionMetrics MissionSupervisor::metrics() const {
  return m_;
}

}  // namespace go2_rescue
