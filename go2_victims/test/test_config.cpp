// readVictimConfig: the shipped config/victims.yaml holds every parameter at its default;
// a bad value or type names the parameter.
#include <go2_params/yaml_param_source.h>
#include <go2_victims/victim_config.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <functional>
#include <string>

namespace go2_victims {
namespace {

void expectError(const std::string& yaml, const std::string& name) {
  go2_params::YamlParamSource src(YAML::Load(yaml), "x.yaml");
  try {
    readVictimConfig(src);
    ADD_FAILURE() << "accepted " << yaml;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("x.yaml"), std::string::npos) << e.what();
  }
}

TEST(VictimConfig, ShippedFileHoldsEveryParameterAtItsDefault) {
  const auto src = go2_params::YamlParamSource::fromFile(GO2_VICTIMS_CONFIG);
  const VictimConfig c = readVictimConfig(src);
  const DetectorConfig d;
  const TrackerConfig t;
  EXPECT_EQ(c.detector.body.hue_min_deg, d.body.hue_min_deg);
  EXPECT_EQ(c.detector.head.sat_max, d.head.sat_max);
  EXPECT_EQ(c.detector.min_blob_area_px, d.min_blob_area_px);
  EXPECT_EQ(c.detector.no_head_factor, d.no_head_factor);
  EXPECT_EQ(c.detector.centre_offset_m, d.centre_offset_m);
  EXPECT_EQ(c.tracker.min_observations, t.min_observations);
  EXPECT_EQ(c.tracker.min_span_s, t.min_span_s);
  EXPECT_EQ(c.tracker.headless_max_log_odds, t.headless_max_log_odds);
  EXPECT_EQ(c.tracker.position_max_weight, t.position_max_weight);
  // Every core parameter is in the file: 14 detector keys (2 colour ranges of 5), 22 tracker.
  EXPECT_EQ(src.keys("detector").size(), 14u);
  EXPECT_EQ(src.keys("detector/body").size(), 5u);
  EXPECT_EQ(src.keys("detector/head").size(), 5u);
  EXPECT_EQ(src.keys("tracker").size(), 22u);
}

TEST(VictimConfig, UnsetKeepsDefaults) {
  go2_params::YamlParamSource src(YAML::Load("{}"), "empty.yaml");
  const VictimConfig c = readVictimConfig(src);
  EXPECT_EQ(c.tracker.gating_radius_m, TrackerConfig().gating_radius_m);
  go2_params::YamlParamSource one(YAML::Load("tracker: {min_observations: 7}"), "one.yaml");
  EXPECT_EQ(readVictimConfig(one).tracker.min_observations, 7);
}

TEST(VictimConfig, BadValuesNameTheParameter) {
  expectError("tracker: {min_span_s: -1}", "tracker/min_span_s");
  expectError("tracker: {gating_radius_m: .nan}", "tracker/gating_radius_m");
  expectError("tracker: {min_observations: 0}", "tracker/min_observations");
  expectError("detector: {min_blob_area_px: 0}", "detector/min_blob_area_px");
  expectError("detector: {head: {sat_min: 2}}", "detector/head/sat_min");
  expectError("detector: {max_range_m: far}", "detector/max_range_m");  // wrong type
}

}  // namespace
}  // namespace go2_victims
