#include <go2_params_ros/ros_param_source.h>

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace go2_params {
namespace {

bool isIndex(const std::string& part) {
  return !part.empty() && part.size() <= 9 &&
         part.find_first_not_of("0123456789") == std::string::npos;
}

// Splits "a/b/0/c" at its first list index: the ROS parameter name "a/b" and the
// path inside its value {"0", "c"} (ROS names cannot address list elements).
void splitAtIndex(const std::string& name, std::string& ros_name, std::vector<std::string>& rest) {
  ros_name = name;
  rest.clear();
  std::size_t start = 0;
  while (start <= name.size()) {
    const std::size_t end = std::min(name.find('/', start), name.size());
    if (isIndex(name.substr(start, end - start))) {
      ros_name = name.substr(0, start == 0 ? 0 : start - 1);
      std::size_t p = start;
      while (p < name.size()) {
        const std::size_t e = std::min(name.find('/', p), name.size());
        if (e > p)
          rest.push_back(name.substr(p, e - p));
        p = e + 1;
      }
      return;
    }
    start = end + 1;
  }
}

// The value of `name`, list elements included; false when unset.
bool lookup(const ros::NodeHandle& nh, const std::string& name, XmlRpc::XmlRpcValue& out) {
  std::string ros_name;
  std::vector<std::string> rest;
  splitAtIndex(name, ros_name, rest);
  XmlRpc::XmlRpcValue v;
  if (!nh.getParam(ros_name, v))
    return false;
  for (const std::string& part : rest) {
    if (v.getType() == XmlRpc::XmlRpcValue::TypeArray && isIndex(part)) {
      const int i = std::stoi(part);
      if (i >= v.size())
        return false;
      XmlRpc::XmlRpcValue e = v[i];
      v = e;
    } else if (v.getType() == XmlRpc::XmlRpcValue::TypeStruct && v.hasMember(part)) {
      XmlRpc::XmlRpcValue e = v[part];
      v = e;
    } else {
      return false;
    }
  }
  out = v;
  return true;
}

std::string resolved(const ros::NodeHandle& nh, const std::string& name) {
  std::string ros_name;
  std::vector<std::string> rest;
  splitAtIndex(name, ros_name, rest);
  std::string full = nh.resolveName(ros_name);
  for (const std::string& part : rest)
    full += "/" + part;
  return full;
}

[[noreturn]] void wrongType(const ros::NodeHandle& nh, const std::string& name, const char* what) {
  throw std::invalid_argument("parameter '" + resolved(nh, name) + "' must be " + what);
}

}  // namespace

bool RosParamSource::has(const std::string& name) const {
  XmlRpc::XmlRpcValue v;
  return lookup(nh_, name, v);
}

std::string RosParamSource::fullName(const std::string& name) const {
  return resolved(nh_, name);
}

bool RosParamSource::getDouble(const std::string& name, double& value) const {
  XmlRpc::XmlRpcValue v;
  if (!lookup(nh_, name, v))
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
  if (!lookup(nh_, name, v))
    return false;
  if (v.getType() != XmlRpc::XmlRpcValue::TypeInt)
    wrongType(nh_, name, "an integer");
  value = static_cast<int>(v);
  return true;
}

bool RosParamSource::getBool(const std::string& name, bool& value) const {
  XmlRpc::XmlRpcValue v;
  if (!lookup(nh_, name, v))
    return false;
  if (v.getType() != XmlRpc::XmlRpcValue::TypeBoolean)
    wrongType(nh_, name, "a bool");
  value = static_cast<bool>(v);
  return true;
}

bool RosParamSource::getString(const std::string& name, std::string& value) const {
  XmlRpc::XmlRpcValue v;
  if (!lookup(nh_, name, v))
    return false;
  if (v.getType() != XmlRpc::XmlRpcValue::TypeString)
    wrongType(nh_, name, "a string");
  value = static_cast<std::string>(v);
  return true;
}

bool RosParamSource::getDoubleList(const std::string& name, std::vector<double>& value) const {
  XmlRpc::XmlRpcValue v;
  if (!lookup(nh_, name, v))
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
  if (!lookup(nh_, name, v))
    return out;
  if (v.getType() == XmlRpc::XmlRpcValue::TypeStruct) {
    for (auto it = v.begin(); it != v.end(); ++it)
      out.push_back(it->first);
  } else if (v.getType() == XmlRpc::XmlRpcValue::TypeArray) {
    for (int i = 0; i < v.size(); ++i)
      out.push_back(std::to_string(i));
  }
  return out;
}

}  // namespace go2_params
