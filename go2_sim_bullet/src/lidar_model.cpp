#include <go2_sim_bullet/lidar_model.h>
#include <go2_sim_bullet/sensor_validation.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace go2_sim_bullet {
namespace {
constexpr double kDeg = M_PI / 180.0;
}

LidarPattern parseLidarPattern(const std::string& text, const std::string& param) {
  if (text == "rings")
    return LidarPattern::Rings;
  if (text == "hemispherical")
    return LidarPattern::Hemispherical;
  throw std::invalid_argument("parameter '" + param + "' = '" + text +
                              "': expected 'rings' or 'hemispherical'");
}

void LidarConfig::validate(const std::string& ns) const {
  if (pattern == LidarPattern::Rings) {
    requireInRange(ns + "rings", rings, 1, 256);
    requireInRange(ns + "min_elevation_deg", min_elevation_deg, -90, 90);
    requireInRange(ns + "max_elevation_deg", max_elevation_deg, -90, 90);
    if (rings > 1) {
      requireLess(ns + "min_elevation_deg", min_elevation_deg, ns + "max_elevation_deg",
                  max_elevation_deg);
    }
    requireInRange(ns + "azimuth_resolution_deg", azimuth_resolution_deg, 0.01, 90);
    requireInRange(ns + "horizontal_fov_deg", horizontal_fov_deg, 0.01, 360);
  } else {
    requireInRange(ns + "hemi_points_per_scan", hemi_points_per_scan, 1, 1000000);
    requireInRange(ns + "hemi_min_elevation_deg", hemi_min_elevation_deg, -90, 90);
    requireInRange(ns + "hemi_max_elevation_deg", hemi_max_elevation_deg, -90, 90);
    requireLess(ns + "hemi_min_elevation_deg", hemi_min_elevation_deg,
                ns + "hemi_max_elevation_deg", hemi_max_elevation_deg);
    requireInRange(ns + "hemi_rings", hemi_rings, 1, 256);
  }
  requireInRange(ns + "rate_hz", rate_hz, 0.1, 1000);
  requireInRange(ns + "min_range_m", min_range_m, 0, 1000);
  requireInRange(ns + "max_range_m", max_range_m, 0.01, 1000);
  requireLess(ns + "min_range_m", min_range_m, ns + "max_range_m", max_range_m);
  requireInRange(ns + "range_noise_stddev_m", range_noise_stddev_m, 0, 1);
  requireInRange(ns + "miss_range_offset_m", miss_range_offset_m, 0.001, 1000);
}

LidarModel::LidarModel(const LidarConfig& config) : config_(config), rng_(config.seed) {
  config_.validate();
  if (config_.pattern == LidarPattern::Rings) {
    const bool full_circle = config_.horizontal_fov_deg >= 360.0 - 1e-9;
    const int columns =
        full_circle
            ? std::max(1, static_cast<int>(std::lround(360.0 / config_.azimuth_resolution_deg)))
            : static_cast<int>(
                  std::floor(config_.horizontal_fov_deg / config_.azimuth_resolution_deg + 1e-9)) +
                  1;
    const double az0 = full_circle ? -180.0 : -0.5 * config_.horizontal_fov_deg;
    // Column order (all rings of one azimuth, then the next): coherent packets.
    for (int c = 0; c < columns; ++c) {
      const double az = (az0 + c * config_.azimuth_resolution_deg) * kDeg;
      for (int r = 0; r < config_.rings; ++r) {
        const double el = config_.rings == 1
                              ? 0.5 * (config_.min_elevation_deg + config_.max_elevation_deg) * kDeg
                              : (config_.min_elevation_deg +
                                 r * (config_.max_elevation_deg - config_.min_elevation_deg) /
                                     (config_.rings - 1)) *
                                    kDeg;
        directions_.emplace_back(static_cast<float>(std::cos(el) * std::cos(az)),
                                 static_cast<float>(std::cos(el) * std::sin(az)),
                                 static_cast<float>(std::sin(el)));
        rings_.push_back(static_cast<std::uint16_t>(r));
      }
    }
  } else {
    buildHemisphere(0);
  }
  for (auto* v : {&dir_x_, &dir_y_, &dir_z_, &range_m_, &abs_cos_})
    v->resize(directions_.size());
  object_.resize(directions_.size());
}

int LidarModel::ringCount() const {
  return config_.pattern == LidarPattern::Rings ? config_.rings : config_.hemi_rings;
}

void LidarModel::buildHemisphere(std::uint64_t scan_index) {
  // Golden-angle spiral, uniform in solid angle over the elevation band; the
  // whole spiral turns by the golden angle times the scan index.
  const int n = config_.hemi_points_per_scan;
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  const double z0 = std::sin(config_.hemi_min_elevation_deg * kDeg);
  const double z1 = std::sin(config_.hemi_max_elevation_deg * kDeg);
  const double phase = std::fmod(golden * static_cast<double>(scan_index % 1000003), 2 * M_PI);
  const double band_deg =
      (config_.hemi_max_elevation_deg - config_.hemi_min_elevation_deg) / config_.hemi_rings;
  directions_.resize(static_cast<std::size_t>(n));
  rings_.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double z = z0 + (z1 - z0) * (i + 0.5) / n;
    const double rxy = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double az = phase + golden * i;
    directions_[i] = Eigen::Vector3f(static_cast<float>(rxy * std::cos(az)),
                                     static_cast<float>(rxy * std::sin(az)), static_cast<float>(z));
    const double el_deg = std::asin(std::clamp(z, -1.0, 1.0)) / kDeg;
    const int ring =
        std::clamp(static_cast<int>((el_deg - config_.hemi_min_elevation_deg) / band_deg), 0,
                   config_.hemi_rings - 1);
    rings_[i] = static_cast<std::uint16_t>(ring);
  }
}

void LidarModel::scan(const RayCaster& caster, const Eigen::Isometry3d& T_map_sensor,
                      LidarScan& out) {
  if (config_.pattern == LidarPattern::Hemispherical) {
    buildHemisphere(scan_index_);
  }
  ++scan_index_;
  const Eigen::Matrix3f rot = T_map_sensor.rotation().cast<float>();
  const Eigen::Vector3f origin = T_map_sensor.translation().cast<float>();
  const std::size_t n = directions_.size();
  for (auto* v : {&dir_x_, &dir_y_, &dir_z_, &range_m_, &abs_cos_})
    v->resize(n);  // the hemispherical pattern may change the beam count
  object_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {  // sensor frame; castFan rotates
    dir_x_[i] = directions_[i].x();
    dir_y_[i] = directions_[i].y();
    dir_z_[i] = directions_[i].z();
  }
  const float max_range = static_cast<float>(config_.max_range_m);
  const float min_range = static_cast<float>(config_.min_range_m);
  RayFan fan;
  fan.origin_m = origin;
  fan.rotation = rot;
  fan.dir_x = dir_x_.data();
  fan.dir_y = dir_y_.data();
  fan.dir_z = dir_z_.data();
  fan.count = n;
  FanHits hits;
  hits.range_m = range_m_.data();
  hits.object = object_.data();
  hits.abs_cos = abs_cos_.data();
  caster.castFan(fan, 0.f, max_range, hits, RayPattern::Scan);

  out.points.clear();
  out.points.reserve(directions_.size());
  out.hits = out.misses = out.too_close = 0;
  std::normal_distribution<float> noise(0.f, static_cast<float>(config_.range_noise_stddev_m));
  const bool noisy = config_.range_noise_stddev_m > 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    LidarPoint p;
    p.ring = rings_[i];
    float range;
    if (object_[i] == RayHit::kMissIndex) {
      range = missRange();
      p.intensity = 0.f;
      ++out.misses;
    } else if (range_m_[i] < min_range) {
      ++out.too_close;
      continue;
    } else {
      // Noise is drawn for every hit (not only some), so the RNG stream and
      // hence every later scan depend only on the seed and the hit pattern.
      range = range_m_[i] + (noisy ? noise(rng_) : 0.f);
      range = std::clamp(range, min_range, max_range);
      p.intensity = std::clamp(abs_cos_[i], 0.01f, 1.f);
      ++out.hits;
    }
    p.x = directions_[i].x() * range;
    p.y = directions_[i].y() * range;
    p.z = directions_[i].z() * range;
    out.points.push_back(p);
  }
}

}  // namespace go2_sim_bullet
