#include "go2_sim_bullet/sim_node_config.h"

#include "go2_sim_bullet/sensor_suite_params.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace go2_sim_bullet {
namespace {

using go2_params::fail;
using go2_params::ParamSource;

template <typename T>
std::string str(const T& v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

// Reads `name` when set; throws naming it unless ok(value).
template <typename T, typename Check>
void readChecked(const ParamSource& s, const std::string& name, T& value, Check ok,
                 const std::string& rule) {
  if constexpr (std::is_same_v<T, double>)
    s.getDouble(name, value);
  else if constexpr (std::is_same_v<T, int>)
    s.getInt(name, value);
  else
    s.getString(name, value);
  if (!ok(value))
    fail(s, name, str(value), rule);
}

bool isMultiple(double v, double of) {
  const double ratio = v / of;
  return ratio >= 1.0 - 1e-9 && std::abs(ratio - std::round(ratio)) <= 1e-6;
}

// lockstep/required_consumers: a list of {name, period_s} or {name, trigger: points|camera},
// each optionally with `outputs: [topic, ...]` (a commanding consumer's stamped outputs).
std::vector<LockstepConsumerSpec> readConsumers(const ParamSource& s, double period_s) {
  const std::string p = "lockstep/required_consumers";
  if (!s.has(p))
    return {LockstepConsumerSpec{"controller", period_s, "", {}}};
  const std::vector<std::string> items = s.keys(p);
  if (items.empty() || items.front() != "0")
    fail(s, p, "(not a list)", "must be a list of {name, period_s} or {name, trigger}");
  std::vector<LockstepConsumerSpec> out;
  for (const std::string& i : items) {
    const std::string at = p + "/" + i;
    LockstepConsumerSpec c;
    if (!s.getString(at + "/name", c.name))
      fail(s, at, "(entry)", "must be a map with a string 'name'");
    if (c.name.empty())
      fail(s, at + "/name", "''", "must not be empty");
    for (const LockstepConsumerSpec& o : out) {
      if (o.name == c.name)
        fail(s, at + "/name", c.name, "is a duplicate");
    }
    const bool has_period = s.has(at + "/period_s"), has_trigger = s.has(at + "/trigger");
    if (has_period == has_trigger)
      fail(s, at, c.name, "needs exactly one of period_s, trigger");
    if (has_period) {
      s.getDouble(at + "/period_s", c.period_s);
      if (!std::isfinite(c.period_s) || !(c.period_s > 0.0) || !isMultiple(c.period_s, period_s))
        fail(s, at + "/period_s", str(c.period_s),
             "must be a positive multiple of lockstep/period_s (" + str(period_s) + ")");
    } else {
      s.getString(at + "/trigger", c.trigger);
      if (c.trigger != "points" && c.trigger != "camera")
        fail(s, at + "/trigger", "'" + c.trigger + "'", "must be 'points' or 'camera'");
    }
    if (s.has(at + "/outputs")) {
      for (const std::string& j : s.keys(at + "/outputs")) {
        std::string topic;
        if (!s.getString(at + "/outputs/" + j, topic) || topic.empty())
          fail(s, at + "/outputs/" + j, "(entry)", "must be a non-empty topic name");
        c.outputs.push_back(topic);
      }
    }
    out.push_back(c);
  }
  return out;
}

}  // namespace

SimNodeConfig readSimNodeConfig(const ParamSource& s) {
  SimNodeConfig p;
  if (!s.getString("scenario", p.scenario_path) || p.scenario_path.empty())
    fail(s, "scenario", "''", "is required (path of the scenario YAML file)");
  go2_params::readInRange(s, "physics_rate_hz", p.physics_rate_hz, 100.0, 10000.0);
  go2_params::readPositive(s, "control_rate_hz", p.control_rate_hz);
  if (!isMultiple(p.physics_rate_hz, p.control_rate_hz))
    fail(s, "control_rate_hz", str(p.control_rate_hz), "must divide physics_rate_hz");
  go2_params::readInRange(s, "solver_iterations", p.solver_iterations, 1, 200);
  go2_params::readNonNegative(s, "real_time_factor", p.real_time_factor);
  go2_params::readPositive(s, "clock_rate_hz", p.clock_rate_hz);
  go2_params::readPositive(s, "state_rate_hz", p.state_rate_hz);
  go2_params::readPositive(s, "status_rate_hz", p.status_rate_hz);
  go2_params::readPositive(s, "cmd_timeout_s", p.cmd_timeout_s);
  go2_params::readBool(s, "auto_recover", p.auto_recover);
  go2_params::readNonNegative(s, "recover_delay_s", p.recover_delay_s);
  readChecked(
      s, "fall_tilt_deg", p.fall_tilt_deg, [](double v) { return v > 5.0 && v < 90.0; },
      "must be in (5, 90)");
  readChecked(
      s, "max_vx", p.max_vx_mps, [](double v) { return v > 0.0 && v <= 1.5; },
      "must be in (0, 1.5]");
  readChecked(
      s, "max_vy", p.max_vy_mps, [](double v) { return v > 0.0 && v <= 0.8; },
      "must be in (0, 0.8]");
  readChecked(
      s, "max_wz", p.max_wz_radps, [](double v) { return v > 0.0 && v <= 3.0; },
      "must be in (0, 3]");
  go2_params::readInRange(s, "max_turn_accel_rough_mps2", p.max_turn_accel_rough_mps2, 0.0, 10.0);
  go2_params::readInRange(s, "max_turn_accel_flat_mps2", p.max_turn_accel_flat_mps2, 0.0, 10.0);
  go2_params::readInRange(s, "swing_height_rough_m", p.swing_height_rough_m, 0.02, 0.2);
  go2_params::readInRange(s, "spawn_seed", p.spawn_seed, -1, 2147483647);
  go2_params::readBool(s, "rigid_base", p.rigid_base);
  go2_params::readNonEmpty(s, "map_frame", p.map_frame);
  go2_params::readNonEmpty(s, "odom_frame", p.odom_frame);
  go2_params::readNonEmpty(s, "base_frame", p.base_frame);
  go2_params::readBool(s, "sensors/enabled", p.sensors_enabled);
  go2_params::readNonEmpty(s, "lidar_frame", p.sensor_frames.lidar);
  go2_params::readNonEmpty(s, "camera_frame", p.sensor_frames.camera_optical);
  go2_params::readNonEmpty(s, "imu_frame", p.sensor_frames.imu);
  p.sensors = readSensorSuiteConfig(s);
  go2_params::readBool(s, "odom_drift/correct_map_to_odom", p.odom_drift_correct_map_to_odom);
  go2_params::readBool(s, "lockstep/enabled", p.lockstep);
  const double dt = 1.0 / p.physics_rate_hz;
  readChecked(
      s, "lockstep/period_s", p.lockstep_period_s,
      [dt](double v) {
        return std::isfinite(v) && v >= dt - 1e-12 && v <= 10.0 &&
               std::abs(v / dt - std::round(v / dt)) < 1e-6;
      },
      "must be a multiple of the physics step (1 / physics_rate_hz) in [dt, 10] s");
  go2_params::readPositive(s, "lockstep/timeout_s", p.lockstep_timeout_s);
  go2_params::readPositive(s, "lockstep/startup_timeout_s", p.lockstep_startup_timeout_s);
  go2_params::readBool(s, "lockstep/exit_on_timeout", p.lockstep_exit_on_timeout);
  if (p.lockstep) {
    p.lockstep_consumers = readConsumers(s, p.lockstep_period_s);
    for (const LockstepConsumerSpec& c : p.lockstep_consumers) {
      if (!c.trigger.empty() && !p.sensors_enabled)
        fail(s, "lockstep/required_consumers", c.name,
             "is triggered by " + c.trigger + " but sensors/enabled is false");
    }
  }
  return p;
}

SimulatorConfig toSimulatorConfig(const SimNodeConfig& p) {
  SimulatorConfig c;
  c.physics_dt_s = 1.0 / p.physics_rate_hz;
  c.control_decimation = static_cast<int>(std::lround(p.physics_rate_hz / p.control_rate_hz));
  c.solver_iterations = p.solver_iterations;
  c.auto_recover = p.auto_recover;
  c.recover_delay_s = p.recover_delay_s;
  c.fall_tilt_rad = p.fall_tilt_deg * M_PI / 180.0;
  c.trot.max_vx_mps = p.max_vx_mps;
  c.trot.max_vy_mps = p.max_vy_mps;
  c.trot.max_wz_radps = p.max_wz_radps;
  c.trot.max_turn_accel_rough_mps2 = p.max_turn_accel_rough_mps2;
  c.trot.max_turn_accel_flat_mps2 = p.max_turn_accel_flat_mps2;
  c.trot.swing_height_rough_m = p.swing_height_rough_m;
  c.rigid_base = p.rigid_base;
  return c;
}

SimStepSchedulerConfig toSchedulerConfig(const SimNodeConfig& p) {
  SimStepSchedulerConfig c;
  c.physics_dt_s = 1.0 / p.physics_rate_hz;
  c.clock_rate_hz = p.clock_rate_hz;
  c.state_rate_hz = p.state_rate_hz;
  c.status_rate_hz = p.status_rate_hz;
  c.real_time_factor = p.real_time_factor;
  c.lockstep = p.lockstep;
  c.lockstep_period_s = p.lockstep_period_s;
  c.lockstep_timeout_s = p.lockstep_timeout_s;
  c.lockstep_startup_timeout_s = p.lockstep_startup_timeout_s;
  return c;
}

}  // namespace go2_sim_bullet
