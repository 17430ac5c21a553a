#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include <go2_params/yaml_param_source.h>

#include "go2_mapping/mapper_config.h"
#include "go2_mapping/occupancy_mapper.h"

using go2_mapping::MapperConfig;

namespace {

std::string errorOf(const MapperConfig& c) {
  try {
    c.validate();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(MapperConfig, DefaultsAreValid) {
  EXPECT_EQ(errorOf(MapperConfig()), "");
}

TEST(MapperConfig, BadValuesNameTheParameter) {
  MapperConfig c;
  c.occupancy.resolution_m = 0.0;
  EXPECT_NE(errorOf(c).find("'resolution'"), std::string::npos) << errorOf(c);
  c = MapperConfig();
  c.occupancy.prob_hit = std::nan("");
  EXPECT_NE(errorOf(c).find("'sensor_model/hit'"), std::string::npos) << errorOf(c);
  c = MapperConfig();
  c.occupancy.prob_miss = 0.6;
  EXPECT_NE(errorOf(c).find("'sensor_model/miss'"), std::string::npos) << errorOf(c);
  c = MapperConfig();
  c.occupancy.occupancy_max_z_m = -1.0;
  EXPECT_NE(errorOf(c).find("'occupancy_max_z'"), std::string::npos) << errorOf(c);
  c = MapperConfig();
  c.coverage.saturation_count = 0;
  EXPECT_NE(errorOf(c).find("'coverage/saturation_count'"), std::string::npos) << errorOf(c);
  c = MapperConfig();
  c.terrain.step_max_m = 0.05;  // below step_free_m
  EXPECT_NE(errorOf(c).find("'terrain/step_max_m'"), std::string::npos) << errorOf(c);
}

TEST(MapperConfig, MapperRefusesBadConfig) {
  MapperConfig c;
  c.occupancy.clamp_max = 1.5;
  EXPECT_THROW(go2_mapping::OccupancyMapper m(c), std::invalid_argument);
}

// readMapperNodeConfig over YAML: the shipped config file is the defaults; bad values
// name the parameter (the node reads the same names through RosParamSource).
TEST(MapperConfig, ReadsTheShippedYamlAsTheDefaults) {
  const go2_mapping::MapperNodeConfig c =
      go2_mapping::readMapperNodeConfig(go2_params::YamlParamSource::fromFile(GO2_MAPPING_CONFIG));
  const go2_mapping::MapperNodeConfig d;
  EXPECT_EQ(c.frame_id, d.frame_id);
  EXPECT_EQ(c.base_frame_id, d.base_frame_id);
  EXPECT_EQ(c.tf_timeout_s, d.tf_timeout_s);
  EXPECT_EQ(c.coverage_publish_period_s, d.coverage_publish_period_s);
  EXPECT_EQ(c.mapper.occupancy.resolution_m, d.mapper.occupancy.resolution_m);
  EXPECT_EQ(c.mapper.occupancy.max_range_m, d.mapper.occupancy.max_range_m);
  EXPECT_EQ(c.mapper.terrain.slope_max_deg, d.mapper.terrain.slope_max_deg);
  EXPECT_EQ(c.mapper.coverage.saturation_count, d.mapper.coverage.saturation_count);
  EXPECT_EQ(c.mapper.coverage.count_ray_cells, d.mapper.coverage.count_ray_cells);
  EXPECT_EQ(c.mapper.occupancy.pointcloud_min_z_m, -1e9);
}

TEST(MapperConfig, YamlBadValuesNameTheParameter) {
  auto errorFor = [](const std::string& text) -> std::string {
    try {
      go2_mapping::readMapperNodeConfig(go2_params::YamlParamSource(YAML::Load(text), "m.yaml"));
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(errorFor("resolution: -1").find("resolution"), std::string::npos);
  EXPECT_NE(errorFor("sensor_model: {hit: 0.3}").find("sensor_model/hit"), std::string::npos);
  EXPECT_NE(errorFor("coverage: {saturation_count: abc}").find("coverage/saturation_count"),
            std::string::npos);
  EXPECT_NE(errorFor("tf_timeout_s: 20").find("tf_timeout_s"), std::string::npos);
  EXPECT_NE(errorFor("frame_id: ''").find("frame_id"), std::string::npos);
  EXPECT_NE(errorFor("filter_ground: true\nbase_frame_id: ''").find("base_frame_id"),
            std::string::npos);
  EXPECT_EQ(errorFor("resolution: 0.05"), "");
  EXPECT_EQ(go2_mapping::readMapperConfig(
                go2_params::YamlParamSource(YAML::Load("resolution: 0.05"), "m.yaml"))
                .occupancy.resolution_m,
            0.05);
}
