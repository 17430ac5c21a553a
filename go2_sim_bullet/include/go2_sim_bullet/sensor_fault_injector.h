// Fault injection for one sensor stream, for the reliability tests: each
// message is dropped with a probability, and all messages in a stall window
// [stall_start_s, stall_start_s + stall_duration_s) of sim time are withheld.
// Off by default. ROS-free, seeded, no wall clock.
#pragma once

#include <cstdint>
#include <random>
#include <string>

namespace go2_sim_bullet {

struct SensorFaultConfig {
  double dropout_probability = 0.0;  // in [0, 1]
  double stall_start_s = 0.0;        // sim time
  double stall_duration_s = 0.0;     // 0 = no stall
  std::uint32_t seed = 4;

  // Throws std::invalid_argument naming the first bad parameter, prefixed by
  // `ns` (e.g. "faults/lidar/dropout_probability").
  void validate(const std::string& ns) const;
};

class SensorFaultInjector {
 public:
  explicit SensorFaultInjector(const SensorFaultConfig& config, const std::string& ns = "faults/");

  // True if the message stamped `sim_time_s` is delivered. Call once per message,
  // in order; the dropout draw happens for every message (also in a stall), so
  // the stream of decisions depends only on the seed and the message count.
  bool deliver(double sim_time_s);

  bool inStall(double sim_time_s) const {
    return config_.stall_duration_s > 0.0 && sim_time_s >= config_.stall_start_s &&
           sim_time_s < config_.stall_start_s + config_.stall_duration_s;
  }
  std::uint64_t delivered() const { return delivered_; }
  std::uint64_t dropped() const { return dropped_; }
  std::uint64_t stalled() const { return stalled_; }

 private:
  SensorFaultConfig config_;
  std::mt19937 rng_;
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  std::uint64_t delivered_ = 0, dropped_ = 0, stalled_ = 0;
};

}  // namespace go2_sim_bullet
