// ParamSource over a YAML document: "a/b/c" looks up nested maps. Used by the
// in-process mission runner (the same config files that roslaunch loads) and by
// tests. Errors name the file and the key.
#pragma once

#include <go2_params/param_source.h>
#include <yaml-cpp/yaml.h>

#include <memory>
#include <mutex>
#include <set>
#include <string>

namespace go2_params {

class YamlParamSource : public ParamSource {
 public:
  // `origin`: the file name shown in errors.
  YamlParamSource(YAML::Node root, std::string origin);
  // Loads `path`; throws std::invalid_argument("<path>: <yaml error>") when unreadable.
  static YamlParamSource fromFile(const std::string& path);

  bool getDouble(const std::string& name, double& value) const override;
  bool getInt(const std::string& name, int& value) const override;
  bool getBool(const std::string& name, bool& value) const override;
  bool getString(const std::string& name, std::string& value) const override;
  bool getDoubleList(const std::string& name, std::vector<double>& value) const override;
  bool has(const std::string& name) const override;
  std::vector<std::string> keys(const std::string& name) const override;
  std::string fullName(const std::string& name) const override;

  // Overlays `other` on this document (maps merged key by key, other wins), e.g.
  // methods.yaml then a command-line override.
  void merge(const YAML::Node& other);
  const YAML::Node& root() const { return root_; }

  // Whether a reader has asked for `name` ("a/b/c"): looked it up (get*, has), or listed
  // the keys of a map or list it is in. The in-process runner names a --set that nothing
  // reads (a typo would otherwise run the defaults under the experiment's name).
  // Copies share the record.
  bool wasRead(const std::string& name) const;

 private:
  YAML::Node find(const std::string& name) const;  // null node when absent
  void noteRead(const std::string& name, bool listed) const;
  YAML::Node root_;
  std::string origin_;
  struct Reads {
    std::mutex mutex;
    std::set<std::string> looked_up, listed;  // names normalised as "a/b/c"
  };
  std::shared_ptr<Reads> reads_ = std::make_shared<Reads>();
};

}  // namespace go2_params
