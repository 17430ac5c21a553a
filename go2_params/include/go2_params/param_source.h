// One way for every package to read its parameters: an abstract, typed source
// of named values ("lidar/rings", "SituationAwareScorer/w_info", ...), with a
// ROS implementation over a NodeHandle (go2_params_ros) and a YAML one over the
// same files the launch files load (the in-process mission runner, tests).
// Each getter returns false when the parameter is not set (the caller keeps its
// default) and throws std::invalid_argument naming the parameter when it is set
// with the wrong type. ROS-free.
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace go2_params {

class ParamSource {
 public:
  virtual ~ParamSource() = default;
  virtual bool getDouble(const std::string& name, double& value) const = 0;
  virtual bool getInt(const std::string& name, int& value) const = 0;
  virtual bool getBool(const std::string& name, bool& value) const = 0;
  virtual bool getString(const std::string& name, std::string& value) const = 0;
  virtual bool getDoubleList(const std::string& name, std::vector<double>& value) const = 0;
  virtual bool has(const std::string& name) const = 0;
  // Names of the parameters directly below `name` (a map), empty when none. A list's
  // keys are its indices "0", "1", ...: an element is named by its index
  // ("lockstep/required_consumers/0/name").
  virtual std::vector<std::string> keys(const std::string& name) const = 0;
  // The parameter's full name for error messages (e.g. "/frontier_planner/w_info",
  // "config/mission.yaml: controller/max_speed_mps").
  virtual std::string fullName(const std::string& name) const = 0;
  // The same source seen from inside the namespace `ns` ("camera" -> "camera/...").
  std::unique_ptr<ParamSource> sub(const std::string& ns) const;
};

// A source that prefixes every name with `ns/` before asking `parent`.
class PrefixedParamSource : public ParamSource {
 public:
  PrefixedParamSource(const ParamSource& parent, std::string ns);
  bool getDouble(const std::string& name, double& value) const override;
  bool getInt(const std::string& name, int& value) const override;
  bool getBool(const std::string& name, bool& value) const override;
  bool getString(const std::string& name, std::string& value) const override;
  bool getDoubleList(const std::string& name, std::vector<double>& value) const override;
  bool has(const std::string& name) const override;
  std::vector<std::string> keys(const std::string& name) const override;
  std::string fullName(const std::string& name) const override;

 private:
  std::string join(const std::string& name) const;
  const ParamSource& parent_;
  std::string ns_;
};

// Reads `name` into `value` when set and checks it: finite and in [lo, hi].
// Throws std::invalid_argument("parameter '<full name>' = <v>: must be finite and in [lo, hi]").
void readInRange(const ParamSource& s, const std::string& name, double& value, double lo,
                 double hi);
void readInRange(const ParamSource& s, const std::string& name, int& value, int lo, int hi);
// Finite and > 0 / >= 0.
void readPositive(const ParamSource& s, const std::string& name, double& value);
void readNonNegative(const ParamSource& s, const std::string& name, double& value);
void readBool(const ParamSource& s, const std::string& name, bool& value);
// Non-empty string.
void readNonEmpty(const ParamSource& s, const std::string& name, std::string& value);
// Throws std::invalid_argument("parameter '<full>' = <value>: <reason>").
[[noreturn]] void fail(const ParamSource& s, const std::string& name, const std::string& value,
                       const std::string& reason);

}  // namespace go2_params
