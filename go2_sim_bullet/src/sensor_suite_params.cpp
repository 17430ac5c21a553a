#include <go2_sim_bullet/sensor_suite_params.h>
#include <go2_sim_bullet/sensor_validation.h>

#include <stdexcept>

namespace go2_sim_bullet {
namespace {

void readFaults(const go2_params::ParamSource& s, const std::string& ns, SensorFaultConfig& f) {
  s.getDouble(ns + "dropout_probability", f.dropout_probability);
  s.getDouble(ns + "stall_start_s", f.stall_start_s);
  s.getDouble(ns + "stall_duration_s", f.stall_duration_s);
  f.validate(ns);
}

}  // namespace

SensorSuiteConfig readSensorSuiteConfig(const go2_params::ParamSource& s) {
  SensorSuiteConfig c;
  std::string text;
  if (s.getString("ray_backend", text))
    c.ray.backend = parseRayBackend(text, "ray_backend");
  if (s.getString("embree_mode", text))
    c.ray.embree_mode = parseEmbreeRayMode(text, "embree_mode");
  if (s.getString("embree_tile_mode", text)) {
    c.ray.embree_tile_mode = parseEmbreeRayMode(text, "embree_tile_mode");
  }
  if (s.getString("embree_isa", text)) {
    validateEmbreeIsa(text, "embree_isa");
    c.ray.embree_isa = text;
  }
  s.getInt("cylinder_segments", c.ray.cylinder_segments);
  requireInRange("cylinder_segments", c.ray.cylinder_segments, 8, 1024);
  s.getBool("bullet_triangle_mesh", c.ray.bullet_triangle_mesh);

  s.getBool("lidar/enabled", c.lidar_enabled);
  s.getBool("camera/enabled", c.camera_enabled);
  s.getBool("imu/enabled", c.imu_enabled);

  LidarConfig& l = c.lidar;
  if (s.getString("lidar/pattern", text))
    l.pattern = parseLidarPattern(text, "lidar/pattern");
  s.getInt("lidar/rings", l.rings);
  s.getDouble("lidar/min_elevation_deg", l.min_elevation_deg);
  s.getDouble("lidar/max_elevation_deg", l.max_elevation_deg);
  s.getDouble("lidar/azimuth_resolution_deg", l.azimuth_resolution_deg);
  s.getDouble("lidar/horizontal_fov_deg", l.horizontal_fov_deg);
  s.getInt("lidar/hemi_points_per_scan", l.hemi_points_per_scan);
  s.getDouble("lidar/hemi_min_elevation_deg", l.hemi_min_elevation_deg);
  s.getDouble("lidar/hemi_max_elevation_deg", l.hemi_max_elevation_deg);
  s.getInt("lidar/hemi_rings", l.hemi_rings);
  s.getDouble("lidar/rate_hz", l.rate_hz);
  s.getDouble("lidar/min_range_m", l.min_range_m);
  s.getDouble("lidar/max_range_m", l.max_range_m);
  s.getDouble("lidar/range_noise_stddev_m", l.range_noise_stddev_m);
  s.getDouble("lidar/miss_range_offset_m", l.miss_range_offset_m);
  l.validate("lidar/");

  CameraConfig& k = c.camera;
  s.getInt("camera/width", k.width);
  s.getInt("camera/height", k.height);
  s.getDouble("camera/horizontal_fov_deg", k.horizontal_fov_deg);
  s.getDouble("camera/rate_hz", k.rate_hz);
  s.getDouble("camera/min_depth_m", k.min_depth_m);
  s.getDouble("camera/max_depth_m", k.max_depth_m);
  s.getDouble("camera/color_max_range_m", k.color_max_range_m);
  s.getDouble("camera/ambient", k.ambient);
  double v = 0;
  if (s.getDouble("camera/background/r", v))
    k.background.r = static_cast<float>(v);
  if (s.getDouble("camera/background/g", v))
    k.background.g = static_cast<float>(v);
  if (s.getDouble("camera/background/b", v))
    k.background.b = static_cast<float>(v);
  s.getInt("camera/render_threads", k.render_threads);
  s.getDouble("camera/latency_s", c.camera_latency_s);
  s.getBool("camera/async", c.camera_async);
  k.validate("camera/");
  requireInRange("camera/latency_s", c.camera_latency_s, 0.0, 0.999 / k.rate_hz);

  ImuConfig& i = c.imu;
  s.getDouble("imu/rate_hz", i.rate_hz);
  s.getDouble("imu/accel_noise_stddev_mps2", i.accel_noise_stddev_mps2);
  s.getDouble("imu/gyro_noise_stddev_radps", i.gyro_noise_stddev_radps);
  s.getDouble("imu/accel_bias_walk_mps2_sqrt_s", i.accel_bias_walk_mps2_sqrt_s);
  s.getDouble("imu/gyro_bias_walk_radps_sqrt_s", i.gyro_bias_walk_radps_sqrt_s);
  i.validate("imu/");

  OdometryDriftConfig& d = c.odom_drift;
  s.getBool("odom_drift/enabled", d.enabled);
  s.getDouble("odom_drift/scale_error", d.scale_error);
  s.getDouble("odom_drift/yaw_drift_rad_per_m", d.yaw_drift_rad_per_m);
  s.getDouble("odom_drift/position_walk_m_per_sqrt_m", d.position_walk_m_per_sqrt_m);
  s.getDouble("odom_drift/yaw_walk_rad_per_sqrt_m", d.yaw_walk_rad_per_sqrt_m);
  d.validate("odom_drift/");

  readFaults(s, "faults/lidar/", c.lidar_faults);
  readFaults(s, "faults/camera/", c.camera_faults);
  readFaults(s, "faults/imu/", c.imu_faults);

  int seed = 0;
  if (s.getInt("seed", seed)) {
    requireInRange("seed", seed, 0, 2000000);
    const std::uint32_t base = static_cast<std::uint32_t>(seed) * 1000u;
    c.lidar.seed = base + 1;
    c.imu.seed = base + 2;
    c.odom_drift.seed = base + 3;
    c.lidar_faults.seed = base + 4;
    c.camera_faults.seed = base + 5;
    c.imu_faults.seed = base + 6;
  }
  return c;
}

}  // namespace go2_sim_bullet
