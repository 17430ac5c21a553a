// SimStepScheduler: periodic publications in sim time, pacing decisions, lockstep
// iterations and the step boundary with periodic and sensor-triggered consumers.
#include <go2_sim_bullet/sim_step_scheduler.h>
#include <gtest/gtest.h>

#include <chrono>
#include <stdexcept>
#include <thread>

namespace go2_sim_bullet {
namespace {

SimStepSchedulerConfig lockstepConfig() {
  SimStepSchedulerConfig c;
  c.lockstep = true;
  c.lockstep_period_s = 0.02;
  c.lockstep_timeout_s = 0.05;
  c.lockstep_startup_timeout_s = 5.0;
  return c;
}

TEST(SimStepScheduler, PeriodicPublicationsInSimTime) {
  SimStepScheduler s{SimStepSchedulerConfig()};
  s.start(0.0);
  EXPECT_EQ(s.stepsPerIteration(), 1);
  int clock = 0, state = 0, status = 0, gt = 0;
  std::uint64_t steps = 0;
  bool first = true;
  for (int k = 1; k <= 1000; ++k) {  // one simulated second at 1 kHz
    const double t = static_cast<double>(++steps) * 0.001;
    const StepPublications p = s.afterStep(t);
    if (first) {
      EXPECT_TRUE(p.clock && p.state && p.status);  // due with the first step
      EXPECT_FALSE(p.ground_truth);
      first = false;
    }
    clock += p.clock;
    state += p.state;
    status += p.status;
    gt += p.ground_truth;
  }
  // With the first step (schedule at 0), then at every period up to t = 1 s inclusive.
  EXPECT_EQ(clock, 201);
  EXPECT_EQ(state, 51);
  EXPECT_EQ(status, 3);
  EXPECT_EQ(gt, 1);
}

TEST(SimStepScheduler, ScheduleStartsAtTheGivenTime) {
  SimStepScheduler s{SimStepSchedulerConfig()};
  s.start(10.0);
  EXPECT_TRUE(s.afterStep(10.001).clock);
  EXPECT_FALSE(s.afterStep(10.002).clock);
  EXPECT_FALSE(s.afterStep(10.999).ground_truth);
  EXPECT_TRUE(s.afterStep(11.0).ground_truth);
}

TEST(SimStepScheduler, LockstepRunsWholePeriodsAndPublishesStateAtBoundariesOnly) {
  SimStepScheduler s(lockstepConfig());
  s.start(0.0);
  EXPECT_EQ(s.stepsPerIteration(), 20);
  for (int k = 1; k <= 200; ++k)
    EXPECT_FALSE(s.afterStep(k * 0.001).state);
}

TEST(SimStepScheduler, PacingKeepsTheRealTimeFactor) {
  SimStepSchedulerConfig c;
  c.real_time_factor = 2.0;
  SimStepScheduler s(c);
  s.start(1.0);
  double until = -1.0;
  ASSERT_TRUE(s.pace(1.2, 0.02, until));  // 0.2 sim s are due 0.1 wall s after start
  EXPECT_DOUBLE_EQ(until, 0.1);
  EXPECT_FALSE(s.pace(1.2, 0.0996, until));  // less than 0.5 ms ahead: no sleep
  EXPECT_FALSE(s.pace(1.2, 0.5, until));     // behind
  c.real_time_factor = 0.0;
  SimStepScheduler fast(c);
  fast.start(0.0);
  EXPECT_FALSE(fast.pace(100.0, 0.0, until));
}

TEST(SimStepScheduler, BadConfigThrows) {
  SimStepSchedulerConfig c = lockstepConfig();
  c.lockstep_period_s = 0.0015;  // not a multiple of 1 ms
  EXPECT_THROW(SimStepScheduler{c}, std::invalid_argument);
  c = SimStepSchedulerConfig();
  c.clock_rate_hz = 0.0;
  EXPECT_THROW(SimStepScheduler{c}, std::invalid_argument);
  c = SimStepSchedulerConfig();
  c.real_time_factor = -1.0;
  EXPECT_THROW(SimStepScheduler{c}, std::invalid_argument);
  SimStepScheduler s(lockstepConfig());
  EXPECT_THROW(s.addPeriodicConsumer("planner", 0.03), std::invalid_argument);
  EXPECT_THROW(s.addPeriodicConsumer("", 0.02), std::invalid_argument);
  s.addPeriodicConsumer("controller", 0.02);
  EXPECT_THROW(s.addPeriodicConsumer("controller", 0.02), std::invalid_argument);
  EXPECT_THROW(s.acknowledge("ghost", 0.0), std::invalid_argument);
}

TEST(SimStepScheduler, BoundaryWaitsForPeriodicConsumers) {
  SimStepScheduler s(lockstepConfig());
  s.addPeriodicConsumer("controller", 0.02);
  s.addPeriodicConsumer("planner", 0.1);  // steps 0, 5, 10, ...
  s.start(0.0);
  // Step 0 with the startup timeout: the late acks (0.1 s, longer than the 0.05 s step
  // timeout) still release it.
  std::thread late([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    s.acknowledge("controller", 0.0);
    s.acknowledge("planner", 0.0);
  });
  EXPECT_TRUE(s.awaitBoundary(0.0));
  late.join();
  // Step 1 needs the controller only.
  s.acknowledge("controller", 0.02);
  EXPECT_TRUE(s.awaitBoundary(0.02));
  // Step 5 needs both; the planner never answers: a timeout naming it alone.
  s.acknowledge("controller", 0.1);
  try {
    s.awaitBoundary(0.1);
    FAIL() << "no timeout";
  } catch (const LockstepTimeout& e) {
    ASSERT_EQ(e.consumers().size(), 1u);
    EXPECT_EQ(e.consumers()[0], "planner");
  }
}

TEST(SimStepScheduler, SensorMessagesMakeTriggeredConsumersRequired) {
  SimStepScheduler s(lockstepConfig());
  s.addTriggeredConsumer("mapper", LockstepTrigger::Points);
  s.addTriggeredConsumer("victims", LockstepTrigger::Camera);
  s.start(0.0);
  EXPECT_TRUE(s.awaitBoundary(0.0));  // nothing published yet: nobody required
  s.sensorPublished(LockstepTrigger::Points, 0.1);
  EXPECT_EQ(s.barrier().pending(5), std::vector<std::string>{"mapper"});
  EXPECT_TRUE(s.barrier().pending(4).empty());
  s.acknowledge("mapper", 0.1);
  EXPECT_TRUE(s.barrier().pending(5).empty());
  s.sensorPublished(LockstepTrigger::Camera, 0.2);
  EXPECT_EQ(s.barrier().pending(10), std::vector<std::string>{"victims"});
  EXPECT_THROW(s.awaitBoundary(0.2), LockstepTimeout);
}

TEST(SimStepScheduler, ShutdownReleasesTheBoundary) {
  SimStepSchedulerConfig c = lockstepConfig();
  c.lockstep_startup_timeout_s = 30.0;
  SimStepScheduler s(c);
  s.addPeriodicConsumer("controller", 0.02);
  s.start(0.0);
  std::thread stop([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    s.shutdown();
  });
  EXPECT_FALSE(s.awaitBoundary(0.0));
  stop.join();
}

TEST(SimStepScheduler, WithoutLockstepTheBoundaryNeverWaits) {
  SimStepScheduler s{SimStepSchedulerConfig()};
  s.start(0.0);
  EXPECT_TRUE(s.awaitBoundary(0.0));
  s.sensorPublished(LockstepTrigger::Points, 0.1);  // ignored
  EXPECT_THROW(s.addPeriodicConsumer("controller", 0.02), std::invalid_argument);
}

}  // namespace
}  // namespace go2_sim_bullet
