#include "go2_sim_bullet/sim_step_scheduler.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace go2_sim_bullet {
namespace {

void requirePositive(const char* name, double v) {
  if (!std::isfinite(v) || v <= 0.0) {
    std::ostringstream s;
    s << "SimStepScheduler: " << name << " = " << v << ": must be finite and > 0";
    throw std::invalid_argument(s.str());
  }
}

// Schedules are compared with this tolerance (sim times are sums of float steps).
constexpr double kDueEps = 1e-9;

}  // namespace

SimStepScheduler::SimStepScheduler(const SimStepSchedulerConfig& c) : config_(c) {
  requirePositive("physics_dt_s", c.physics_dt_s);
  requirePositive("clock_rate_hz", c.clock_rate_hz);
  requirePositive("state_rate_hz", c.state_rate_hz);
  requirePositive("status_rate_hz", c.status_rate_hz);
  requirePositive("ground_truth_period_s", c.ground_truth_period_s);
  if (!std::isfinite(c.real_time_factor) || c.real_time_factor < 0.0)
    throw std::invalid_argument("SimStepScheduler: real_time_factor must be finite and >= 0");
  if (c.lockstep) {
    requirePositive("lockstep_period_s", c.lockstep_period_s);
    const double ratio = c.lockstep_period_s / c.physics_dt_s;
    if (ratio < 1.0 - 1e-9 || std::abs(ratio - std::round(ratio)) > 1e-6)
      throw std::invalid_argument(
          "SimStepScheduler: lockstep_period_s must be a multiple of physics_dt_s");
    steps_per_iteration_ = std::lround(ratio);
    barrier_ = std::make_unique<LockstepBarrier>(c.lockstep_timeout_s);
    requirePositive("lockstep_startup_timeout_s", c.lockstep_startup_timeout_s);
  }
}

void SimStepScheduler::start(double t_s) {
  start_sim_s_ = t_s;
  next_clock_ = next_state_ = next_status_ = t_s;
  next_gt_ = t_s + config_.ground_truth_period_s;
}

StepPublications SimStepScheduler::afterStep(double t) {
  StepPublications p;
  if (t >= next_clock_ - kDueEps) {
    p.clock = true;
    next_clock_ += 1.0 / config_.clock_rate_hz;
  }
  if (!config_.lockstep && t >= next_state_ - kDueEps) {  // lockstep: at every boundary
    p.state = true;
    next_state_ += 1.0 / config_.state_rate_hz;
  }
  if (t >= next_status_ - kDueEps) {
    p.status = true;
    next_status_ += 1.0 / config_.status_rate_hz;
  }
  if (t >= next_gt_ - kDueEps) {
    p.ground_truth = true;
    next_gt_ += config_.ground_truth_period_s;
  }
  return p;
}

bool SimStepScheduler::pace(double t_s, double wall_elapsed_s, double& sleep_until_s) const {
  if (config_.real_time_factor <= 0.0)
    return false;
  const double due_s = (t_s - start_sim_s_) / config_.real_time_factor;
  if (due_s <= wall_elapsed_s + 0.0005)
    return false;
  sleep_until_s = due_s;
  return true;
}

void SimStepScheduler::addPeriodicConsumer(const std::string& name, double period_s) {
  if (!barrier_)
    throw std::invalid_argument("SimStepScheduler: consumer '" + name + "' without lockstep");
  const double ratio = period_s / config_.lockstep_period_s;
  if (!std::isfinite(period_s) || !(period_s > 0.0) || ratio < 1.0 - 1e-9 ||
      std::abs(ratio - std::round(ratio)) > 1e-6) {
    throw std::invalid_argument("lockstep consumer '" + name +
                                "': period_s must be a positive multiple of the lockstep period");
  }
  barrier_->registerConsumer(name, static_cast<std::uint64_t>(std::llround(ratio)));
}

void SimStepScheduler::addTriggeredConsumer(const std::string& name, LockstepTrigger trigger) {
  if (!barrier_)
    throw std::invalid_argument("SimStepScheduler: consumer '" + name + "' without lockstep");
  barrier_->registerTriggeredConsumer(name);
  (trigger == LockstepTrigger::Points ? points_consumers_ : camera_consumers_).push_back(name);
}

void SimStepScheduler::sensorPublished(LockstepTrigger sensor, double stamp_s) {
  if (!barrier_)
    return;
  for (const std::string& n :
       sensor == LockstepTrigger::Points ? points_consumers_ : camera_consumers_) {
    barrier_->expect(n, stepOf(stamp_s));
  }
}

void SimStepScheduler::acknowledge(const std::string& name, double stamp_s) {
  if (!barrier_)
    throw std::invalid_argument("lockstep acknowledgement from '" + name + "' without lockstep");
  barrier_->acknowledge(name, stepOf(stamp_s));
}

std::uint64_t SimStepScheduler::stepOf(double stamp_s) const {
  return lockstepStepOf(stamp_s, config_.lockstep_period_s);
}

bool SimStepScheduler::awaitBoundary(double t_s) {
  if (!barrier_)
    return true;
  const double timeout_s =
      first_boundary_ ? config_.lockstep_startup_timeout_s : config_.lockstep_timeout_s;
  first_boundary_ = false;
  return barrier_->waitFor(stepOf(t_s), timeout_s);  // throws LockstepTimeout
}

void SimStepScheduler::shutdown() {
  if (barrier_)
    barrier_->shutdown();
}

}  // namespace go2_sim_bullet
