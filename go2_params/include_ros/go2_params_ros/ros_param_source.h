// go2_params::ParamSource over a ros::NodeHandle (normally the private one):
// unset parameters keep their defaults, a parameter of the wrong type throws
// std::invalid_argument naming it (resolved name). Library go2_params_ros.
#pragma once

#include <go2_params/param_source.h>
#include <ros/node_handle.h>

namespace go2_params {

class RosParamSource : public ParamSource {
 public:
  explicit RosParamSource(const ros::NodeHandle& nh) : nh_(nh) {}
  bool getDouble(const std::string& name, double& value) const override;
  bool getInt(const std::string& name, int& value) const override;
  bool getBool(const std::string& name, bool& value) const override;
  bool getString(const std::string& name, std::string& value) const override;
  bool getDoubleList(const std::string& name, std::vector<double>& value) const override;
  bool has(const std::string& name) const override;
  std::vector<std::string> keys(const std::string& name) const override;
  std::string fullName(const std::string& name) const override;

 private:
  ros::NodeHandle nh_;
};

}  // namespace go2_params
