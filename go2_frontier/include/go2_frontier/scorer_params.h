// ROS-free parameter set handed to a FrontierScorer: the numeric values found
// under the scorer's own namespace (e.g. ~SituationAwareScorer/w_info).
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

namespace go2_frontier {

class ScorerParams {
 public:
  explicit ScorerParams(std::string ns = "") : ns_(std::move(ns)) {}

  void set(const std::string& key, double value) { values_[key] = value; }
  bool has(const std::string& key) const { return values_.count(key) != 0; }
  const std::string& ns() const { return ns_; }

  // The value of `key` (or `fallback` when absent); throws std::invalid_argument
  // naming "<ns>/<key>" when it is not finite or outside [min, max].
  double get(const std::string& key, double fallback, double min, double max) const;
  // A weight: finite and >= 0.
  double weight(const std::string& key, double fallback) const;
  // Keys set but never read (typos in the YAML).
  std::vector<std::string> unusedKeys() const;

 private:
  std::string ns_;
  std::map<std::string, double> values_;
  mutable std::set<std::string> used_;
};

}  // namespace go2_frontier
