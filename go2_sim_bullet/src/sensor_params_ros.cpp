#include <go2_sim_bullet/sensor_params_ros.h>

#include <stdexcept>

namespace go2_sim_bullet {
namespace {

template <typename T>
bool get(const ros::NodeHandle& nh, const std::string& name, T& value, const char* type) {
  if (!nh.hasParam(name))
    return false;
  T v;
  if (!nh.getParam(name, v)) {
    throw std::invalid_argument("parameter '" + nh.resolveName(name) + "' must be a " + type);
  }
  value = v;
  return true;
}

}  // namespace

bool RosSensorParamSource::getDouble(const std::string& name, double& value) const {
  return get(nh_, name, value, "number");  // getParam(double) also accepts ints
}
bool RosSensorParamSource::getInt(const std::string& name, int& value) const {
  return get(nh_, name, value, "integer");
}
bool RosSensorParamSource::getBool(const std::string& name, bool& value) const {
  return get(nh_, name, value, "boolean");
}
bool RosSensorParamSource::getString(const std::string& name, std::string& value) const {
  return get(nh_, name, value, "string");
}

}  // namespace go2_sim_bullet
