// Reads every sensor parameter in one place (names as in docs/sim_sensors.md:
// "lidar/rings", "camera/width", "faults/lidar/dropout_probability", ...) from an
// abstract source, falling back to the defaults, and validates the result. The
// nodelet implements the source over its private NodeHandle
// (RosSensorParamSource); tests use a map. ROS-free.
#pragma once

#include <go2_sim_bullet/sensor_suite.h>

#include <cstdint>
#include <string>

namespace go2_sim_bullet {

class SensorParamSource {
 public:
  virtual ~SensorParamSource() = default;
  // Each returns false if the parameter is not set (the default is kept) and
  // throws std::invalid_argument naming it if it is set with the wrong type.
  virtual bool getDouble(const std::string& name, double& value) const = 0;
  virtual bool getInt(const std::string& name, int& value) const = 0;
  virtual bool getBool(const std::string& name, bool& value) const = 0;
  virtual bool getString(const std::string& name, std::string& value) const = 0;
};

// `seed` (int, optional): when set, every sensor seed is derived from it
// (lidar seed*1000+1, imu +2, odom drift +3, lidar/camera/imu faults +4/+5/+6), so
// a mission's seed fixes all sensor noise. Throws std::invalid_argument naming the
// first bad parameter.
SensorSuiteConfig readSensorSuiteConfig(const SensorParamSource& source);

}  // namespace go2_sim_bullet
