// Lockstep between the simulator and the consumers it must wait for (the
// controller's command, the mapper, the planner when its cycle is due): step k
// is simulated only after every consumer required at step k has acknowledged k.
// A consumer that does not answer within a wall-clock timeout produces a
// LockstepTimeout naming it, never a hang. ROS-free and thread-safe: consumers
// acknowledge from any thread (e.g. ROS callbacks); the simulation thread waits.
//
// Used by SimStepScheduler (sim_step_scheduler.h): acks arrive as messages stamped
// with the sim time of the data they consumed, mapped to steps by lockstepStepOf().
// Library go2_sim_core.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

namespace go2_sim_bullet {

// Step whose end is at `stamp_s` with steps of `step_s`: round(stamp / step); 0 for a
// negative stamp or a non-positive step.
std::uint64_t lockstepStepOf(double stamp_s, double step_s);

class LockstepTimeout : public std::runtime_error {
 public:
  LockstepTimeout(const std::string& what, std::vector<std::string> consumers)
      : std::runtime_error(what), consumers_(std::move(consumers)) {}
  // Names of the consumers that had not acknowledged.
  const std::vector<std::string>& consumers() const { return consumers_; }

 private:
  std::vector<std::string> consumers_;
};

class LockstepBarrier {
 public:
  // `timeout_s`: wall-clock seconds waitFor() waits before throwing (> 0).
  explicit LockstepBarrier(double timeout_s);

  // A consumer required at steps first_step, first_step + period_steps, ...
  // Throws std::invalid_argument on an empty or duplicate name or period 0.
  void registerConsumer(const std::string& name, std::uint64_t period_steps = 1,
                        std::uint64_t first_step = 0);
  void unregisterConsumer(const std::string& name);

  // A consumer required only when data was produced for it: after expect(name, s)
  // every waitFor(step >= s) needs an acknowledgement of s or later (e.g. the mapper
  // must have inserted the scan stamped at step s). Same errors as registerConsumer.
  void registerTriggeredConsumer(const std::string& name);
  // Data for the triggered consumer `name`, stamped at `step`, has been published.
  // Throws std::invalid_argument on an unknown or periodic consumer.
  void expect(const std::string& name, std::uint64_t step);

  // `name` has finished everything up to and including `step` (monotonic: an
  // older step than already acknowledged is ignored). Throws on unknown names.
  void acknowledge(const std::string& name, std::uint64_t step);

  // Blocks until every consumer required at `step` has acknowledged it. Returns
  // false if shutdown() was called; throws LockstepTimeout after the timeout,
  // naming every missing consumer, the step and its last acknowledged step.
  bool waitFor(std::uint64_t step);
  // The same with another timeout for this call (e.g. a longer one while the
  // consumers start up); `timeout_s` > 0.
  bool waitFor(std::uint64_t step, double timeout_s);

  // Consumers required at `step` that have not acknowledged it yet (sorted).
  std::vector<std::string> pending(std::uint64_t step) const;
  bool requiredAt(const std::string& name, std::uint64_t step) const;

  // Wakes every waiter; waitFor() returns false from then on.
  void shutdown();

 private:
  struct Consumer {
    std::uint64_t period_steps = 1;
    std::uint64_t first_step = 0;
    bool acked_any = false;
    std::uint64_t last_ack = 0;
    bool triggered = false;  // required only after expect()
    bool has_expect = false;
    std::uint64_t expected = 0;  // latest expected step (triggered consumers)
  };
  static bool required(const Consumer& c, std::uint64_t step) {
    if (c.triggered)
      return c.has_expect && c.expected <= step;
    return step >= c.first_step && (step - c.first_step) % c.period_steps == 0;
  }
  static bool satisfied(const Consumer& c, std::uint64_t step) {
    return !required(c, step) || (c.acked_any && c.last_ack >= (c.triggered ? c.expected : step));
  }
  std::vector<std::string> pendingLocked(std::uint64_t step) const;

  std::chrono::duration<double> timeout_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::map<std::string, Consumer> consumers_;
  bool shutdown_ = false;
};

}  // namespace go2_sim_bullet
