#include <go2_params_ros/ros_param_source.h>

#include <stdexcept>

namespace go2_params {
namespace {

[[noreturn]] void wrongType(const ros::NodeHandle& nh, const std::string& name, const char* what) {
  throw std::invalid_argument("parameter '" + nh.resolveName(name) + "' must be " + what);
}

}  // namespace

bool RosParamSource::has(const std::string& name) const {
  return nh_.hasParam(name);
}

std::string RosParamSource::fullName(const std::string& name) const {
  return nh_.resolveName(name);
}

bool RosParamSource::getDouble(const std::string& name, double& value) const {
  XmlRpc::XmlRpcValue v;
  if (!nh_.getParam(name, v))
    return false;
  if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble)
    value = static_cast<double>(v);
  else if (v.getType() == XmlRpc::XmlRpcValue::TypeInt)
    value = static_cast<int>(v);
  else
    wrongType(nh_, name, "a number");
  return true;
}

bool RosParamSource::getInt(const std::string& name, int& value) const {
  XmlRpc::XmlRpcValue v;
  if (!nh_.getParam(name, v))
    return false;
  if (v.getType() != XmlRpc::XmlRpcValue::TypeInt)
    wrongType(nh_, name, "an integer");
  value = static_cast<int>(v);
  return true;
}

bool RosParamSource::getBool(const std::string& name, bool& value) const {
  XmlRpc::XmlRpcValue v;
  if (!nh_.getParam(name, v))
    return false;
  if (v.getType() != XmlRpc::XmlRpcValue::TypeBoolean)
    wrongType(nh_, name, "a bool");
  value = static_cast<bool>(v);
  return true;
}

bool RosParamSource::getString(const std::string& name, std::string& value) const {
  XmlRpc::XmlRpcValue v;
  if (!nh_.getParam(name, v))
    return false;
  if (v.getType() != XmlRpc::XmlRpcValue::TypeString)
    wrongType(nh_, name, "a string");
  value = static_cast<std::string>(v);
  return true;
}

bool RosParamSource::getDoubleList(const std::string& name, std::vector<double>& value) const {
  XmlRpc::XmlRpcValue v;
  if (!nh_.getParam(name, v))
    return false;
  if (v.getType() != XmlRpc::XmlRpcValue::TypeArray)
    wrongType(nh_, name, "a list of numbers");
  std::vector<double> out;
  for (int i = 0; i < v.size(); ++i) {
    if (v[i].getType() == XmlRpc::XmlRpcValue::TypeDouble)
      out.push_back(static_cast<double>(v[i]));
    else if (v[i].getType() == XmlRpc::XmlRpcValue::TypeInt)
      out.push_back(static_cast<int>(v[i]));
    else
      wrongType(nh_, name, "a list of numbers");
  }
  value = out;
  return true;
}

std::vector<std::string> RosParamSource::keys(const std::string& name) const {
  std::vector<std::string> out;
  XmlRpc::XmlRpcValue v;
  if (!nh_.getParam(name, v) || v.getType() != XmlRpc::XmlRpcValue::TypeStruct)
    return out;
  for (auto it = v.begin(); it != v.end(); ++it)
    out.push_back(it->first);
  return out;
}

}  // namespace go2_params
