// What the simulation loop does when, in sim time: how many physics steps one loop
// iteration runs, which periodic publications (/clock, state, status, ground truth) are
// due after each step, how long to sleep to keep real_time_factor, and, in lockstep, the
// step boundary: the LockstepBarrier with its periodic and sensor-triggered consumers.
// The sensors' own sample times are the SensorSuite's (sample n at n / rate_hz); the
// scheduler turns their published stamps into lockstep requirements. ROS-free; the
// SimNodelet publishes what it says. Library go2_sim_core.
#pragma once

#include "go2_sim_bullet/lockstep_barrier.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace go2_sim_bullet {

struct SimStepSchedulerConfig {
  double physics_dt_s = 0.001;
  double clock_rate_hz = 200.0;  // /clock per simulated second
  double state_rate_hz = 50.0;   // joint_states, odom (lockstep: at every boundary instead)
  double status_rate_hz = 2.0;
  double ground_truth_period_s = 1.0;
  double real_time_factor = 1.0;  // 0: as fast as possible
  bool lockstep = false;
  double lockstep_period_s = 0.02;  // multiple of physics_dt_s
  double lockstep_timeout_s = 10.0;
  double lockstep_startup_timeout_s = 60.0;  // the first boundary
};

// The periodic publications due after one physics step.
struct StepPublications {
  bool clock = false, state = false, status = false, ground_truth = false;
};

// The sensor whose published messages a triggered lockstep consumer must acknowledge.
enum class LockstepTrigger { Points, Camera };

class SimStepScheduler {
 public:
  // Throws std::invalid_argument on non-positive rates or a lockstep period that is not
  // a multiple of the physics step.
  explicit SimStepScheduler(const SimStepSchedulerConfig& config);

  const SimStepSchedulerConfig& config() const { return config_; }
  bool lockstep() const { return config_.lockstep; }

  // Starts the schedules at sim time `t_s`: /clock, state and status are due with the
  // first step, the ground truth one period later; pacing counts from here.
  void start(double t_s);
  // Physics steps per loop iteration: one lockstep period, else 1.
  long stepsPerIteration() const { return steps_per_iteration_; }
  // After a physics step that ended at sim time `t_s`: what is due (advances the schedules).
  StepPublications afterStep(double t_s);
  // Pacing after an iteration that ended at sim time `t_s`, `wall_elapsed_s` wall seconds
  // after start(): true when the loop is more than 0.5 ms ahead of real_time_factor, with
  // `sleep_until_s` (wall seconds after start()) to sleep until. Never with rtf 0.
  bool pace(double t_s, double wall_elapsed_s, double& sleep_until_s) const;

  // --- lockstep (config.lockstep) ---
  // A consumer required every `period_s` of sim time from 0 (a multiple of the lockstep
  // period), or one required after each message of `trigger`'s sensor. Throws
  // std::invalid_argument (empty or duplicate name, bad period).
  void addPeriodicConsumer(const std::string& name, double period_s);
  void addTriggeredConsumer(const std::string& name, LockstepTrigger trigger);
  // A message of `sensor` stamped `stamp_s` was published: its triggered consumers must
  // acknowledge it before the boundary after it.
  void sensorPublished(LockstepTrigger sensor, double stamp_s);
  // `name` has finished the data stamped `stamp_s` (any thread). Throws
  // std::invalid_argument for an unknown consumer.
  void acknowledge(const std::string& name, double stamp_s);
  // The lockstep step boundary, the only place the simulation waits: blocks until every
  // consumer required at the step of sim time `t_s` has acknowledged it (the first call
  // with the startup timeout). False after shutdown(); throws LockstepTimeout naming the
  // missing consumers.
  bool awaitBoundary(double t_s);
  std::uint64_t stepOf(double stamp_s) const;
  LockstepBarrier& barrier() { return *barrier_; }
  // Wakes awaitBoundary(); it returns false from then on.
  void shutdown();

 private:
  SimStepSchedulerConfig config_;
  long steps_per_iteration_ = 1;
  double next_clock_ = 0.0, next_state_ = 0.0, next_status_ = 0.0, next_gt_ = 1.0;
  double start_sim_s_ = 0.0;
  std::unique_ptr<LockstepBarrier> barrier_;
  std::vector<std::string> points_consumers_, camera_consumers_;
  bool first_boundary_ = true;
};

}  // namespace go2_sim_bullet
