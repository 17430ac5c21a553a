#include <go2_sim_bullet/lockstep_barrier.h>

#include <cmath>
#include <sstream>

namespace go2_sim_bullet {

std::uint64_t lockstepStepOf(double stamp_s, double step_s) {
  if (!(stamp_s >= 0.0) || !(step_s > 0.0))
    return 0;
  return static_cast<std::uint64_t>(std::llround(stamp_s / step_s));
}

LockstepBarrier::LockstepBarrier(double timeout_s) : timeout_(timeout_s) {
  if (!std::isfinite(timeout_s) || timeout_s <= 0.0) {
    std::ostringstream s;
    s << "parameter 'lockstep_timeout_s' = " << timeout_s << ": must be finite and > 0";
    throw std::invalid_argument(s.str());
  }
}

void LockstepBarrier::registerConsumer(const std::string& name, std::uint64_t period_steps,
                                       std::uint64_t first_step) {
  if (name.empty())
    throw std::invalid_argument("lockstep: consumer name is empty");
  if (period_steps == 0) {
    throw std::invalid_argument("lockstep: consumer '" + name + "' has period_steps 0");
  }
  std::lock_guard<std::mutex> lock(mutex_);
  Consumer c;
  c.period_steps = period_steps;
  c.first_step = first_step;
  if (!consumers_.emplace(name, c).second) {
    throw std::invalid_argument("lockstep: consumer '" + name + "' is already registered");
  }
}

void LockstepBarrier::registerTriggeredConsumer(const std::string& name) {
  if (name.empty())
    throw std::invalid_argument("lockstep: consumer name is empty");
  std::lock_guard<std::mutex> lock(mutex_);
  Consumer c;
  c.triggered = true;
  if (!consumers_.emplace(name, c).second) {
    throw std::invalid_argument("lockstep: consumer '" + name + "' is already registered");
  }
}

void LockstepBarrier::expect(const std::string& name, std::uint64_t step) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = consumers_.find(name);
  if (it == consumers_.end() || !it->second.triggered) {
    throw std::invalid_argument("lockstep: expect() for '" + name +
                                "', which is not a registered triggered consumer");
  }
  Consumer& c = it->second;
  if (!c.has_expect || step > c.expected) {
    c.expected = step;
    c.has_expect = true;
  }
}

void LockstepBarrier::unregisterConsumer(const std::string& name) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    consumers_.erase(name);
  }
  cv_.notify_all();
}

void LockstepBarrier::acknowledge(const std::string& name, std::uint64_t step) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = consumers_.find(name);
    if (it == consumers_.end()) {
      throw std::invalid_argument("lockstep: acknowledgement from unregistered consumer '" + name +
                                  "'");
    }
    Consumer& c = it->second;
    if (!c.acked_any || step > c.last_ack) {
      c.last_ack = step;
      c.acked_any = true;
    }
  }
  cv_.notify_all();
}

std::vector<std::string> LockstepBarrier::pendingLocked(std::uint64_t step) const {
  std::vector<std::string> out;
  for (const auto& [name, c] : consumers_) {
    if (!satisfied(c, step))
      out.push_back(name);
  }
  return out;
}

std::vector<std::string> LockstepBarrier::pending(std::uint64_t step) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return pendingLocked(step);
}

bool LockstepBarrier::requiredAt(const std::string& name, std::uint64_t step) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = consumers_.find(name);
  return it != consumers_.end() && required(it->second, step);
}

bool LockstepBarrier::waitFor(std::uint64_t step) {
  return waitFor(step, timeout_.count());
}

bool LockstepBarrier::waitFor(std::uint64_t step, double timeout_s) {
  if (!std::isfinite(timeout_s) || timeout_s <= 0.0)
    throw std::invalid_argument("lockstep: waitFor timeout must be finite and > 0");
  const std::chrono::duration<double> timeout(timeout_s);
  std::unique_lock<std::mutex> lock(mutex_);
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(timeout);
  const bool done =
      cv_.wait_until(lock, deadline, [&] { return shutdown_ || pendingLocked(step).empty(); });
  if (shutdown_)
    return false;
  if (done)
    return true;
  const std::vector<std::string> missing = pendingLocked(step);
  std::ostringstream s;
  s << "lockstep: no acknowledgement of step " << step << " within " << timeout_s
    << " s (wall clock) from ";
  for (std::size_t i = 0; i < missing.size(); ++i) {
    const Consumer& c = consumers_.at(missing[i]);
    s << (i ? ", " : "") << "consumer '" << missing[i] << "' (";
    if (c.triggered)
      s << "expected step " << c.expected << ", ";
    s << "last acknowledged step: ";
    if (c.acked_any) {
      s << c.last_ack;
    } else {
      s << "none";
    }
    s << ")";
  }
  throw LockstepTimeout(s.str(), missing);
}

void LockstepBarrier::shutdown() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    shutdown_ = true;
  }
  cv_.notify_all();
}

}  // namespace go2_sim_bullet
