#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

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
