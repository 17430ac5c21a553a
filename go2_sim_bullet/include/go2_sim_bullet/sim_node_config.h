// Every parameter of the simulator node in one struct, read once and validated by
// readSimNodeConfig() from any go2_params::ParamSource: the nodelet's private
// NodeHandle (RosParamSource) or a YAML file of the same names (the in-process
// mission runner, tests). Names, defaults and checks: the package README. ROS-free.
#pragma once

#include "go2_sim_bullet/sensor_sim_inputs.h"
#include "go2_sim_bullet/sensor_suite.h"
#include "go2_sim_bullet/sim_step_scheduler.h"
#include "go2_sim_bullet/simulator.h"

#include <go2_params/param_source.h>

#include <string>
#include <vector>

namespace go2_sim_bullet {

// A consumer the lockstep simulation waits for: every period_s of sim time (from 0), or
// (trigger "points" / "camera") after each message of that sensor was published.
struct LockstepConsumerSpec {
  std::string name;
  double period_s = 0.0;  // > 0 for periodic consumers
  std::string trigger;    // "points" or "camera" for triggered consumers
  // Topics a commanding consumer publishes with each command's stamp, before the command
  // (e.g. the controller's controller/status): its TwistStamped announces them in the
  // watermark. Relative names, as the consumer advertises them.
  std::vector<std::string> outputs;
};

struct SimNodeConfig {
  std::string scenario_path;
  double physics_rate_hz = 1000.0;
  double control_rate_hz = 500.0;
  int solver_iterations = 10;
  double real_time_factor = 1.0;  // 0: as fast as possible
  double clock_rate_hz = 200.0;   // sim-time rate of /clock messages
  double state_rate_hz = 50.0;    // joint_states, odom, odom->base tf
  double status_rate_hz = 2.0;
  double cmd_timeout_s = 0.5;  // sim time without cmd_vel -> zero command
  bool auto_recover = true;
  double recover_delay_s = 2.0;
  double fall_tilt_deg = 40.0;
  double max_vx_mps = 0.8, max_vy_mps = 0.4, max_wz_radps = 1.5;
  // Gait (TrotParams): the turn limiter on rough / flat ground (0 = off) and the swing
  // height on rough ground.
  double max_turn_accel_rough_mps2 = 0.45;
  double max_turn_accel_flat_mps2 = 0.0;
  double swing_height_rough_m = 0.10;
  int spawn_seed = -1;  // -1: the scenario's seed
  bool rigid_base = false;
  std::string map_frame = "map", odom_frame = "odom", base_frame = "base";
  bool sensors_enabled = true;    // the sensor publishers at all (each sensor switchable)
  SensorLinkNames sensor_frames;  // lidar_frame, camera_frame, imu_frame
  SensorSuiteConfig sensors;      // lidar/..., camera/..., imu/..., odom_drift/..., faults/...
  bool odom_drift_correct_map_to_odom = false;  // map->odom cancels the drift (else identity)
  bool lockstep = false;
  double lockstep_period_s = 0.02;           // one lockstep step (multiple of the physics step)
  double lockstep_timeout_s = 10.0;          // wall clock per step
  double lockstep_startup_timeout_s = 60.0;  // wall clock for step 0 (consumers starting)
  bool lockstep_exit_on_timeout = true;      // ros::shutdown() after reporting a timeout
  std::vector<LockstepConsumerSpec> lockstep_consumers;  // default: controller every period
};

// Reads and checks every parameter (unset ones keep the defaults above; `scenario` is
// required). Throws std::invalid_argument naming the first bad parameter.
SimNodeConfig readSimNodeConfig(const go2_params::ParamSource& source);

// The parts of the node config for the Simulator and the step scheduler.
SimulatorConfig toSimulatorConfig(const SimNodeConfig& c);
SimStepSchedulerConfig toSchedulerConfig(const SimNodeConfig& c);

}  // namespace go2_sim_bullet
