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

MapperConfig readMapperConfig(const go2_params::ParamSource& s) {
  MapperConfig m;
  OccupancyConfig& o = m.occupancy;
  s.getDouble("resolution", o.resolution_m);
  s.getDouble("sensor_model/hit", o.prob_hit);
  s.getDouble("sensor_model/miss", o.prob_miss);
  s.getDouble("sensor_model/min", o.clamp_min);
  s.getDouble("sensor_model/max", o.clamp_max);
  s.getDouble("sensor_model/max_range", o.max_range_m);
  s.getDouble("pointcloud_min_z", o.pointcloud_min_z_m);
  s.getDouble("pointcloud_max_z", o.pointcloud_max_z_m);
  s.getDouble("occupancy_min_z", o.occupancy_min_z_m);
  s.getDouble("occupancy_max_z", o.occupancy_max_z_m);
  TerrainConfig& t = m.terrain;
  s.getDouble("terrain/min_z", t.min_z_m);
  s.getDouble("terrain/max_z", t.max_z_m);
  s.getDouble("terrain/step_free_m", t.step_free_m);
  s.getDouble("terrain/step_max_m", t.step_max_m);
  s.getDouble("terrain/rough_free_m", t.rough_free_m);
  s.getDouble("terrain/rough_max_m", t.rough_max_m);
  s.getDouble("terrain/slope_free_deg", t.slope_free_deg);
  s.getDouble("terrain/slope_max_deg", t.slope_max_deg);
  CoverageConfig& c = m.coverage;
  s.getDouble("coverage/max_range_m", c.max_range_m);
  s.getDouble("coverage/min_range_m", c.min_range_m);
  s.getInt("coverage/saturation_count", c.saturation_count);
  s.getInt("coverage/pixel_stride", c.pixel_stride);
  s.getBool("coverage/count_ray_cells", c.count_ray_cells);
  try {
    m.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(s.fullName("") + ": " + e.what());
  }
  return m;
}

MapperNodeConfig readMapperNodeConfig(const go2_params::ParamSource& s) {
  MapperNodeConfig p;
  go2_params::readNonEmpty(s, "frame_id", p.frame_id);
  s.getString("base_frame_id", p.base_frame_id);
  go2_params::readBool(s, "filter_ground", p.filter_ground);
  if (p.filter_ground && p.base_frame_id.empty())
    go2_params::fail(s, "base_frame_id", "''", "must not be empty when filter_ground is true");
  go2_params::readPositive(s, "ground_filter/distance", p.ground_filter_distance_m);
  go2_params::readInRange(s, "ground_filter/plane_z", p.ground_filter_plane_z_m, -1e9, 1e9);
  go2_params::readInRange(s, "tf_timeout_s", p.tf_timeout_s, 0.0, 10.0);
  go2_params::readNonNegative(s, "publish_markers_period_s", p.marker_period_s);
  go2_params::readNonNegative(s, "coverage/publish_period_s", p.coverage_publish_period_s);
  go2_params::readBool(s, "lockstep/enabled", p.lockstep);
  go2_params::readNonEmpty(s, "lockstep/points_consumer", p.lockstep_points_consumer);
  go2_params::readNonEmpty(s, "lockstep/camera_consumer", p.lockstep_camera_consumer);
  p.mapper = readMapperConfig(s);
  return p;
}

}  // namespace go2_mapping
