#include "go2_mapping/mapper_config.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace go2_mapping {
namespace {

[[noreturn]] void fail(const std::string& param, const std::string& why, double value) {
  std::ostringstream s;
  s << "parameter '" << param << "' = " << value << ": " << why;
  throw std::invalid_argument(s.str());
}

void requireFinite(const std::string& param, double v) {
  if (!std::isfinite(v))
    fail(param, "must be a finite number", v);
}

void requireRange(const std::string& param, double v, double lo, double hi) {
  if (std::isnan(v) || v < lo || v > hi) {
    std::ostringstream why;
    why << "must be in [" << lo << ", " << hi << "]";
    fail(param, why.str(), v);
  }
}

}  // namespace

void MapperConfig::validate() const {
  const OccupancyConfig& o = occupancy;
  requireRange("resolution", o.resolution_m, 0.01, 2.0);
  requireRange("sensor_model/hit", o.prob_hit, 0.5000001, 1.0);
  requireRange("sensor_model/miss", o.prob_miss, 0.0, 0.4999999);
  requireRange("sensor_model/min", o.clamp_min, 0.0001, 0.4999999);
  requireRange("sensor_model/max", o.clamp_max, 0.5000001, 0.9999);
  if (std::isnan(o.max_range_m))
    fail("sensor_model/max_range", "must not be NaN", o.max_range_m);
  requireFinite("occupancy_min_z", o.occupancy_min_z_m);
  requireFinite("occupancy_max_z", o.occupancy_max_z_m);
  if (o.occupancy_max_z_m <= o.occupancy_min_z_m) {
    fail("occupancy_max_z", "must be greater than occupancy_min_z", o.occupancy_max_z_m);
  }
  if (std::isnan(o.pointcloud_min_z_m))
    fail("pointcloud_min_z", "is NaN", o.pointcloud_min_z_m);
  if (std::isnan(o.pointcloud_max_z_m))
    fail("pointcloud_max_z", "is NaN", o.pointcloud_max_z_m);
  if (o.pointcloud_max_z_m <= o.pointcloud_min_z_m) {
    fail("pointcloud_max_z", "must be greater than pointcloud_min_z", o.pointcloud_max_z_m);
  }
  const TerrainConfig& t = terrain;
  requireFinite("terrain/min_z", t.min_z_m);
  requireFinite("terrain/max_z", t.max_z_m);
  if (t.max_z_m <= t.min_z_m)
    fail("terrain/max_z", "must be greater than terrain/min_z", t.max_z_m);
  requireRange("terrain/step_free_m", t.step_free_m, 0.0, 10.0);
  requireRange("terrain/step_max_m", t.step_max_m, t.step_free_m + 1e-6, 10.0);
  requireRange("terrain/rough_free_m", t.rough_free_m, 0.0, 10.0);
  requireRange("terrain/rough_max_m", t.rough_max_m, t.rough_free_m + 1e-6, 10.0);
  requireRange("terrain/slope_free_deg", t.slope_free_deg, 0.0, 89.0);
  requireRange("terrain/slope_max_deg", t.slope_max_deg, t.slope_free_deg + 1e-6, 90.0);
  // All 2-D layers read a 64-voxel column window: both height bands must fit.
  const double lo = std::min(o.occupancy_min_z_m, t.min_z_m);
  const double hi = std::max(o.occupancy_max_z_m, t.max_z_m);
  if ((hi - lo) / o.resolution_m > 62.0) {
    fail("occupancy_max_z",
         "occupancy and terrain height bands together must span at most 62 voxels "
         "(resolution * 62 metres)",
         o.occupancy_max_z_m);
  }
  const CoverageConfig& c = coverage;
  requireRange("coverage/max_range_m", c.max_range_m, 0.1, 100.0);
  requireRange("coverage/min_range_m", c.min_range_m, 0.0, c.max_range_m);
  requireRange("coverage/saturation_count", c.saturation_count, 1, 65535);
  requireRange("coverage/pixel_stride", c.pixel_stride, 1, 64);
}

}  // namespace go2_mapping
