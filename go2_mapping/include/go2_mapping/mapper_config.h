#pragma once
// Parameters of the ROS-free mapping core and of the mapper node. Names mirror the
// ROS parameter names (octomap_server's where they overlap); validate() and the
// readers throw std::invalid_argument naming the offending parameter. The readers
// take any go2_params::ParamSource: the node's private NodeHandle, or a YAML file of
// the same names (config/octomap_server.yaml; the in-process mission runner).
#include <go2_params/param_source.h>

#include <limits>
#include <string>

namespace go2_mapping {

struct OccupancyConfig {
  double resolution_m = 0.1;       // resolution
  double prob_hit = 0.7;           // sensor_model/hit
  double prob_miss = 0.4;          // sensor_model/miss
  double clamp_min = 0.12;         // sensor_model/min
  double clamp_max = 0.97;         // sensor_model/max
  double max_range_m = 12.0;       // sensor_model/max_range (<= 0: unlimited)
  double occupancy_min_z_m = 0.2;  // occupancy_min_z: projection band (map frame)
  double occupancy_max_z_m = 1.0;  // occupancy_max_z
  // pointcloud_min_z / pointcloud_max_z: points outside (map frame) are dropped.
  double pointcloud_min_z_m = -std::numeric_limits<double>::infinity();
  double pointcloud_max_z_m = std::numeric_limits<double>::infinity();
};

struct TerrainConfig {
  double min_z_m = -0.3;         // terrain/min_z: ground voxels searched in [min_z, max_z]
  double max_z_m = 0.6;          // terrain/max_z
  double step_free_m = 0.1;      // terrain/step_free_m: steps up to this are free (quantisation)
  double step_max_m = 0.3;       // terrain/step_max_m: step giving difficulty 100
  double rough_free_m = 0.05;    // terrain/rough_free_m
  double rough_max_m = 0.15;     // terrain/rough_max_m
  double slope_free_deg = 10.0;  // terrain/slope_free_deg
  double slope_max_deg = 30.0;   // terrain/slope_max_deg
};

struct CoverageConfig {
  double max_range_m = 4.0;     // coverage/max_range_m: victim recognition range
  double min_range_m = 0.1;     // coverage/min_range_m: closer depth pixels are ignored
  int saturation_count = 5;     // coverage/saturation_count: frames for "seen enough"
  int pixel_stride = 4;         // coverage/pixel_stride: use every n-th pixel in u and v
  bool count_ray_cells = true;  // coverage/count_ray_cells: cells crossed by a ray count too
};

struct MapperConfig {
  OccupancyConfig occupancy;
  TerrainConfig terrain;
  CoverageConfig coverage;
  // Throws std::invalid_argument("<parameter>: <reason>") on the first bad value.
  void validate() const;
};

// The node's own parameters around the core (names in the README).
struct MapperNodeConfig {
  std::string frame_id = "map";
  std::string base_frame_id = "base";
  bool filter_ground = false;
  double ground_filter_distance_m = 0.04;  // ground_filter/distance
  double ground_filter_plane_z_m = 0.0;    // ground_filter/plane_z (in base_frame_id)
  double tf_timeout_s = 0.2;
  double marker_period_s = 1.0;            // publish_markers_period_s
  double coverage_publish_period_s = 0.5;  // coverage/publish_period_s (after depth frames)
  MapperConfig mapper;
  // Lockstep (go2_sim_bullet/README.md, "Lockstep protocol"): the mapper acknowledges every
  // scan as consumer `lockstep/points_consumer` and every depth frame as
  // `lockstep/camera_consumer`, after publishing what it produced from it.
  bool lockstep = false;                                     // lockstep/enabled
  std::string lockstep_points_consumer = "mapper";           // lockstep/points_consumer
  std::string lockstep_camera_consumer = "mapper_coverage";  // lockstep/camera_consumer
};

// Reads (unset: the defaults above) and validates the core's parameters.
MapperConfig readMapperConfig(const go2_params::ParamSource& source);
// The same plus the node's parameters.
MapperNodeConfig readMapperNodeConfig(const go2_params::ParamSource& source);

}  // namespace go2_mapping
