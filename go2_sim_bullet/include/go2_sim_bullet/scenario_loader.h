// Reads and validates a YAML scenario file (format: go2_rescue/scenarios/README.md).
// Every field is checked; a bad file is rejected with a ScenarioError naming the file,
// the line, the field path (e.g. walls[3].thickness) and the reason. ROS-free.
#pragma once

#include "go2_sim_bullet/scenario.h"

#include <stdexcept>
#include <string>

namespace go2_sim_bullet {

class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(const std::string& file, int line, const std::string& field,
                const std::string& reason);
  const std::string& file() const { return file_; }
  const std::string& field() const { return field_; }
  const std::string& reason() const { return reason_; }
  int line() const { return line_; }  // 1-based, 0 if unknown

 private:
  std::string file_, field_, reason_;
  int line_ = 0;
};

class ScenarioLoader {
 public:
  // Robot clearance used to reject spawn poses inside or next to obstacles [m].
  static constexpr double kSpawnClearanceM = 0.35;

  static Scenario loadFile(const std::string& path);
  // `source` names the text in error messages.
  static Scenario parse(const std::string& yaml_text, const std::string& source);
};

}  // namespace go2_sim_bullet
