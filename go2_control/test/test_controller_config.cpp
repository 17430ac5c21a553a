// readControllerConfig: config/controller.yaml holds every parameter with its default,
// bad values fail naming the parameter.
#include "go2_control/controller.h"
#include "go2_control/controller_config.h"

#include <go2_params/yaml_param_source.h>
#include <gtest/gtest.h>

#include <set>

using namespace go2_control;

namespace {

go2_params::YamlParamSource yaml(const std::string& text) {
  return go2_params::YamlParamSource(YAML::Load(text), "test.yaml");
}

std::string errorOf(const std::string& text) {
  try {
    readControllerConfig(yaml(text));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ControllerConfig, ShippedYamlHasEveryParameterWithItsDefault) {
  const auto src = go2_params::YamlParamSource::fromFile(GO2_CONTROL_CONFIG);
  std::set<std::string> in_file;
  for (const auto& k : src.keys("")) {
    in_file.insert(k);
  }
  const auto names = controllerParameterNames();
  EXPECT_EQ(in_file, std::set<std::string>(names.begin(), names.end()));
  // Values equal the struct's defaults: a config read from the file changes nothing.
  const ControllerConfig from_file = readControllerConfig(src);
  const ControllerConfig def;
  EXPECT_EQ(from_file.map_frame, def.map_frame);
  EXPECT_DOUBLE_EQ(from_file.max_speed_mps, 0.5);
  EXPECT_DOUBLE_EQ(from_file.max_speed_mps, def.max_speed_mps);
  EXPECT_DOUBLE_EQ(from_file.collision_lookahead_s, def.collision_lookahead_s);
  EXPECT_DOUBLE_EQ(from_file.progress_timeout_s, def.progress_timeout_s);
  EXPECT_EQ(from_file.max_recoveries, def.max_recoveries);
  EXPECT_EQ(from_file.obstacle_memory_scans, def.obstacle_memory_scans);
  EXPECT_DOUBLE_EQ(from_file.trail_length_m, def.trail_length_m);
  EXPECT_NO_THROW(from_file.validate());
}

TEST(ControllerConfig, UnsetKeepsDefaultsAndSetValuesAreRead) {
  const ControllerConfig c = readControllerConfig(yaml("max_speed_mps: 0.3\nmax_recoveries: 1\n"));
  EXPECT_DOUBLE_EQ(c.max_speed_mps, 0.3);
  EXPECT_EQ(c.max_recoveries, 1);
  EXPECT_DOUBLE_EQ(c.goal_tolerance_m, ControllerConfig().goal_tolerance_m);
}

TEST(ControllerConfig, BadValuesNameTheParameter) {
  EXPECT_NE(errorOf("max_vx_mps: 1.2\n").find("'test.yaml: max_vx_mps'"), std::string::npos)
      << errorOf("max_vx_mps: 1.2\n");
  EXPECT_NE(errorOf("max_vy_mps: -0.1\n").find("max_vy_mps"), std::string::npos);
  EXPECT_NE(errorOf("max_wz_radps: .nan\n").find("max_wz_radps"), std::string::npos);
  EXPECT_NE(errorOf("progress_timeout_s: 0\n").find("progress_timeout_s"), std::string::npos);
  EXPECT_NE(errorOf("max_recoveries: -1\n").find("max_recoveries"), std::string::npos);
  EXPECT_NE(errorOf("goal_tolerance_m: abc\n").find("goal_tolerance_m"), std::string::npos);
  EXPECT_NE(errorOf("map_frame: ''\n").find("map_frame"), std::string::npos);
  // Relations between parameters.
  EXPECT_NE(errorOf("max_speed_mps: 0.7\nmax_vx_mps: 0.6\n").find("max_speed_mps"),
            std::string::npos);
  EXPECT_NE(errorOf("min_lookahead_m: 2.0\n").find("min_lookahead_m"), std::string::npos);
  EXPECT_NE(errorOf("stop_distance_m: 3.0\n").find("stop_distance_m"), std::string::npos);
  EXPECT_NE(errorOf("allow_reversing: 3\n").find("allow_reversing"), std::string::npos);
  EXPECT_NE(errorOf("regulate_by_lowest_factor: maybe\n").find("regulate_by_lowest_factor"),
            std::string::npos);
  EXPECT_NE(errorOf("obstacle_min_height_m: 1.5\n").find("obstacle_min_height_m"),
            std::string::npos);
}

TEST(ControllerConfig, ControllerRejectsAnInvalidStruct) {
  ControllerConfig c;
  c.max_speed_mps = 2.0;
  try {
    Controller ctl(c);
    FAIL() << "accepted max_speed_mps 2.0";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("max_speed_mps"), std::string::npos);
  }
}
