// Reads every sensor parameter in one place (names as in docs/sim_sensors.md:
// "lidar/rings", "camera/width", "faults/lidar/dropout_probability", ...) from a
// go2_params::ParamSource (the node's private NodeHandle, a YAML file, a test's map),
// falling back to the defaults, and validates the result. Part of
// readSimNodeConfig() (sim_node_config.h). ROS-free.
#pragma once

#include <go2_params/param_source.h>
#include <go2_sim_bullet/sensor_suite.h>

#include <cstdint>
#include <string>

namespace go2_sim_bullet {

// `seed` (int, optional): when set, every sensor seed is derived from it
// (lidar seed*1000+1, imu +2, odom drift +3, lidar/camera/imu faults +4/+5/+6), so
// a mission's seed fixes all sensor noise. Throws std::invalid_argument naming the
// first bad parameter.
SensorSuiteConfig readSensorSuiteConfig(const go2_params::ParamSource& source);

}  // namespace go2_sim_bullet
