#include <go2_sim_bullet/sensor_fault_injector.h>
#include <go2_sim_bullet/sensor_validation.h>

namespace go2_sim_bullet {

void SensorFaultConfig::validate(const std::string& ns) const {
  requireInRange(ns + "dropout_probability", dropout_probability, 0, 1);
  requireInRange(ns + "stall_start_s", stall_start_s, 0, 1e9);
  requireInRange(ns + "stall_duration_s", stall_duration_s, 0, 1e9);
}

SensorFaultInjector::SensorFaultInjector(const SensorFaultConfig& config, const std::string& ns)
    : config_(config), rng_(config.seed) {
  config_.validate(ns);
}

bool SensorFaultInjector::deliver(double sim_time_s) {
  const bool drop = uniform_(rng_) < config_.dropout_probability;
  if (inStall(sim_time_s)) {
    ++stalled_;
    return false;
  }
  if (drop) {
    ++dropped_;
    return false;
  }
  ++delivered_;
  return true;
}

}  // namespace go2_sim_bullet
