# go2_mapping octomap_server: every parameter with its default (see README.md).
frame_id: map
base_frame_id: base
resolution: 0.1
sensor_model:
  hit: 0.7
  miss: 0.4
  min: 0.12
  max: 0.97
  max_range: 12.0          # lidar max range; farther points only clear space
pointcloud_min_z: -1.0e+9  # map frame; points outside are dropped
pointcloud_max_z: 1.0e+9
occupancy_min_z: 0.2       # projected_map obstacle band (map frame, floor at z = 0)
occupancy_max_z: 1.0
filter_ground: false
ground_filter:
  distance: 0.04
  plane_z: 0.0             # ground height in base_frame_id
tf_timeout_s: 0.2
publish_markers_period_s: 1.0
terrain:
  min_z: -0.3
  max_z: 0.6
  step_free_m: 0.1
  step_max_m: 0.3
  rough_free_m: 0.05
  rough_max_m: 0.15
  slope_free_deg: 10.0
  slope_max_deg: 30.0
coverage:
  max_range_m: 4.0
  min_range_m: 0.1
  saturation_count: 5
  pixel_stride: 4
  count_ray_cells: true
  publish_period_s: 0.5
