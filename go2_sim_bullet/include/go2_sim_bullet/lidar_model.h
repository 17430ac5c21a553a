// 3-D lidar model: a fixed beam pattern (16 rings like a VLP-16, or an L1-like
// hemispherical pattern) cast against a RayCaster; points in the sensor frame
// with x, y, z, intensity, ring. ROS-free, deterministic for a given seed.
//
// Misses: a beam with no return within max_range_m is emitted along the beam at
// range max_range_m + miss_range_offset_m with intensity exactly 0. A mapper
// whose maximum range is max_range_m (octomap_server `sensor_model/max_range`)
// therefore clears the beam up to max_range_m and never marks an obstacle for
// it. Every hit has range <= max_range_m and intensity in [0.01, 1].
#pragma once

#include <go2_sim_bullet/ray_caster.h>

#include <Eigen/Geometry>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace go2_sim_bullet {

enum class LidarPattern { Rings, Hemispherical };

// Parses "rings" / "hemispherical" (throws std::invalid_argument naming `param`).
LidarPattern parseLidarPattern(const std::string& text, const std::string& param);

struct LidarConfig {
  LidarPattern pattern = LidarPattern::Rings;
  // Rings pattern: rings evenly spaced in elevation, azimuth steps over the FOV.
  int rings = 16;
  double min_elevation_deg = -15.0;
  double max_elevation_deg = 15.0;
  double azimuth_resolution_deg = 1.0;
  double horizontal_fov_deg = 360.0;
  // Hemispherical pattern (L1-like, 360 deg x elevation band): points spread on
  // the band by a golden-angle spiral, rotated every scan so successive scans
  // fill the gaps (non-repetitive, but deterministic); `ring` is the elevation band.
  int hemi_points_per_scan = 2000;
  double hemi_min_elevation_deg = 0.0;
  double hemi_max_elevation_deg = 90.0;
  int hemi_rings = 18;
  // Both patterns.
  double rate_hz = 10.0;
  double min_range_m = 0.05;
  double max_range_m = 12.0;
  double range_noise_stddev_m = 0.01;
  double miss_range_offset_m = 1.0;
  std::uint32_t seed = 1;

  // Throws std::invalid_argument naming the first bad parameter, prefixed by `ns`
  // (e.g. "lidar/rings").
  void validate(const std::string& ns = "lidar/") const;
};

struct LidarPoint {
  float x = 0.f, y = 0.f, z = 0.f;  // sensor frame [m]
  float intensity = 0.f;            // 0 = miss (clearing only), hits in [0.01, 1]
  std::uint16_t ring = 0;           // 0 = lowest elevation
};

struct LidarScan {
  std::vector<LidarPoint> points;  // one per beam, except beams closer than min_range_m
  std::size_t hits = 0;
  std::size_t misses = 0;
  std::size_t too_close = 0;  // returns nearer than min_range_m: dropped, no point
};

class LidarModel {
 public:
  explicit LidarModel(const LidarConfig& config);

  // Casts one scan from `T_map_sensor` (instantaneous, no motion distortion).
  // Advances the noise RNG and, for the hemispherical pattern, the pattern phase.
  void scan(const RayCaster& caster, const Eigen::Isometry3d& T_map_sensor, LidarScan& out);

  const LidarConfig& config() const { return config_; }
  std::size_t beamsPerScan() const { return directions_.size(); }
  int ringCount() const;
  // Unit beam directions in the sensor frame for the next scan.
  const std::vector<Eigen::Vector3f>& directions() const { return directions_; }
  const std::vector<std::uint16_t>& rings() const { return rings_; }
  // Range at which misses are emitted.
  float missRange() const {
    return static_cast<float>(config_.max_range_m + config_.miss_range_offset_m);
  }

 private:
  void buildHemisphere(std::uint64_t scan_index);

  LidarConfig config_;
  std::vector<Eigen::Vector3f> directions_;
  std::vector<std::uint16_t> rings_;
  // Scratch of one scan (castFan): sensor-frame directions (SoA) and compact hits.
  std::vector<float> dir_x_, dir_y_, dir_z_, range_m_, abs_cos_;
  std::vector<std::int32_t> object_;
  std::mt19937 rng_;
  std::uint64_t scan_index_ = 0;
};

}  // namespace go2_sim_bullet
