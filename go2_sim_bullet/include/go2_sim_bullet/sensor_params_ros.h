// SensorParamSource over a ros::NodeHandle (the nodelet's private handle):
// unset parameters keep their defaults, a parameter of the wrong type throws
// std::invalid_argument naming it. Library go2_sim_sensors_ros.
#pragma once

#include <go2_sim_bullet/sensor_suite_params.h>
#include <ros/node_handle.h>

namespace go2_sim_bullet {

class RosSensorParamSource : public SensorParamSource {
 public:
  explicit RosSensorParamSource(const ros::NodeHandle& nh) : nh_(nh) {}
  bool getDouble(const std::string& name, double& value) const override;
  bool getInt(const std::string& name, int& value) const override;
  bool getBool(const std::string& name, bool& value) const override;
  bool getString(const std::string& name, std::string& value) const override;

 private:
  ros::NodeHandle nh_;
};

}  // namespace go2_sim_bullet
