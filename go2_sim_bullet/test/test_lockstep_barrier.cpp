// LockstepBarrier: waits for every required consumer, names a stalled one after
// the wall-clock timeout, and makes a threaded sim/controller loop deterministic.
#include <go2_sim_bullet/lockstep_barrier.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <random>
#include <thread>
#include <vector>

namespace go2_sim_bullet {
namespace {

TEST(LockstepBarrier, NoConsumersNeverBlocks) {
  LockstepBarrier b(0.01);
  for (std::uint64_t k = 0; k < 100; ++k)
    EXPECT_TRUE(b.waitFor(k));
}

TEST(LockstepBarrier, WaitsForEveryRequiredConsumer) {
  LockstepBarrier b(30.0);
  b.registerConsumer("controller");
  b.registerConsumer("mapper");
  EXPECT_EQ(b.pending(0), (std::vector<std::string>{"controller", "mapper"}));
  std::atomic<bool> returned{false};
  std::thread sim([&] {
    EXPECT_TRUE(b.waitFor(0));
    returned = true;
  });
  b.acknowledge("controller", 0);
  EXPECT_EQ(b.pending(0), (std::vector<std::string>{"mapper"}));
  EXPECT_FALSE(returned.load());  // the mapper has not answered yet
  b.acknowledge("mapper", 0);
  sim.join();
  EXPECT_TRUE(returned.load());
  EXPECT_TRUE(b.pending(0).empty());
  EXPECT_EQ(b.pending(1).size(), 2u);
}

TEST(LockstepBarrier, StalledConsumerTimesOutNamingIt) {
  LockstepBarrier b(0.05);
  b.registerConsumer("mapper");
  b.registerConsumer("planner");
  b.acknowledge("mapper", 3);
  b.acknowledge("planner", 1);
  try {
    b.waitFor(3);
    FAIL() << "expected LockstepTimeout";
  } catch (const LockstepTimeout& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("consumer 'planner'"), std::string::npos) << what;
    EXPECT_NE(what.find("last acknowledged step: 1"), std::string::npos) << what;
    EXPECT_NE(what.find("step 3"), std::string::npos) << what;
    EXPECT_EQ(what.find("'mapper'"), std::string::npos) << what;
    EXPECT_EQ(e.consumers(), (std::vector<std::string>{"planner"}));
  }
  // A consumer that never answered at all.
  b.registerConsumer("victims");
  b.acknowledge("planner", 3);
  try {
    b.waitFor(3);
    FAIL() << "expected LockstepTimeout";
  } catch (const LockstepTimeout& e) {
    EXPECT_NE(std::string(e.what()).find("'victims' (last acknowledged step: none)"),
              std::string::npos)
        << e.what();
  }
}

TEST(LockstepBarrier, PeriodicConsumerIsOnlyRequiredWhenDue) {
  LockstepBarrier b(0.05);
  b.registerConsumer("planner", 10, 5);  // steps 5, 15, 25, ...
  EXPECT_FALSE(b.requiredAt("planner", 0));
  EXPECT_TRUE(b.requiredAt("planner", 5));
  EXPECT_FALSE(b.requiredAt("planner", 14));
  EXPECT_TRUE(b.requiredAt("planner", 15));
  for (std::uint64_t k = 0; k < 5; ++k)
    EXPECT_TRUE(b.waitFor(k));
  EXPECT_THROW(b.waitFor(5), LockstepTimeout);
  b.acknowledge("planner", 5);
  for (std::uint64_t k = 5; k < 15; ++k)
    EXPECT_TRUE(b.waitFor(k));
  EXPECT_THROW(b.waitFor(15), LockstepTimeout);
}

TEST(LockstepBarrier, AcknowledgementsAreMonotonic) {
  LockstepBarrier b(0.05);
  b.registerConsumer("mapper");
  b.acknowledge("mapper", 7);
  b.acknowledge("mapper", 2);  // late, older: ignored
  EXPECT_TRUE(b.waitFor(7));
  EXPECT_TRUE(b.waitFor(3));
  EXPECT_THROW(b.waitFor(8), LockstepTimeout);
  b.unregisterConsumer("mapper");
  EXPECT_TRUE(b.waitFor(8));
}

TEST(LockstepBarrier, BadUseIsRejectedWithTheName) {
  EXPECT_THROW(LockstepBarrier(0.0), std::invalid_argument);
  try {
    LockstepBarrier bad(std::nan(""));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("lockstep_timeout_s"), std::string::npos);
  }
  LockstepBarrier b(1.0);
  b.registerConsumer("mapper");
  EXPECT_THROW(b.registerConsumer("mapper"), std::invalid_argument);
  EXPECT_THROW(b.registerConsumer("planner", 0), std::invalid_argument);
  EXPECT_THROW(b.registerConsumer(""), std::invalid_argument);
  try {
    b.acknowledge("mappr", 1);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'mappr'"), std::string::npos);
  }
}

TEST(LockstepBarrier, ShutdownWakesTheWaiter) {
  LockstepBarrier b(60.0);
  b.registerConsumer("mapper");
  std::thread sim([&] { EXPECT_FALSE(b.waitFor(0)); });
  b.shutdown();
  sim.join();
  EXPECT_FALSE(b.waitFor(1));
}

// A sim loop and a controller thread with random processing delays: in lockstep
// the state sequence depends only on the dynamics, never on thread timing.
std::vector<double> runLockstepLoop(std::uint32_t delay_seed) {
  LockstepBarrier barrier(30.0);
  barrier.registerConsumer("controller");
  std::mutex m;
  std::condition_variable cv;
  bool has_state = false, stop = false;
  double state = 0.0, command = 0.0;
  std::uint64_t state_step = 0;
  std::thread controller([&] {
    std::mt19937 rng(delay_seed);
    std::uniform_int_distribution<int> delay_us(0, 300);
    while (true) {
      double x;
      std::uint64_t k;
      {
        std::unique_lock<std::mutex> lock(m);
        cv.wait(lock, [&] { return has_state || stop; });
        if (stop)
          return;
        has_state = false;
        x = state;
        k = state_step;
      }
      std::this_thread::sleep_for(std::chrono::microseconds(delay_us(rng)));  // "work"
      {
        std::lock_guard<std::mutex> lock(m);
        command = 1.0 - 0.5 * x;  // drive x to 2
      }
      barrier.acknowledge("controller", k);
    }
  });
  std::vector<double> trajectory;
  double x = 0.0;
  for (std::uint64_t k = 0; k < 200; ++k) {
    {
      std::lock_guard<std::mutex> lock(m);
      state = x;
      state_step = k;
      has_state = true;
    }
    cv.notify_all();
    EXPECT_TRUE(barrier.waitFor(k));
    double u;
    {
      std::lock_guard<std::mutex> lock(m);
      u = command;
    }
    x += 0.05 * u;
    trajectory.push_back(x);
  }
  {
    std::lock_guard<std::mutex> lock(m);
    stop = true;
  }
  cv.notify_all();
  controller.join();
  return trajectory;
}

TEST(LockstepBarrier, LockstepLoopIsIdenticalRunToRun) {
  const std::vector<double> a = runLockstepLoop(1), b = runLockstepLoop(2);
  ASSERT_EQ(a.size(), 200u);
  EXPECT_EQ(a, b);
  // Each command was computed from the state of its own step: x_k = 2 (1 - 0.975^k).
  EXPECT_NEAR(a.back(), 2.0 * (1.0 - std::pow(0.975, 200)), 1e-9);
}

TEST(LockstepBarrier, TriggeredConsumerIsRequiredOnlyAfterExpect) {
  LockstepBarrier barrier(0.05);
  barrier.registerTriggeredConsumer("mapper");
  EXPECT_TRUE(barrier.waitFor(0));  // nothing expected yet
  EXPECT_TRUE(barrier.waitFor(7));
  barrier.expect("mapper", 5);
  EXPECT_FALSE(barrier.requiredAt("mapper", 4));
  EXPECT_TRUE(barrier.requiredAt("mapper", 8));
  try {
    barrier.waitFor(8);
    FAIL() << "expected a timeout";
  } catch (const LockstepTimeout& e) {
    EXPECT_NE(std::string(e.what()).find("'mapper' (expected step 5"), std::string::npos)
        << e.what();
  }
  barrier.acknowledge("mapper", 5);  // the scan stamped at step 5 is inserted
  EXPECT_TRUE(barrier.waitFor(8));
  EXPECT_TRUE(barrier.waitFor(100));
  EXPECT_THROW(barrier.expect("nobody", 1), std::invalid_argument);
  EXPECT_THROW(barrier.waitFor(1, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace go2_sim_bullet
