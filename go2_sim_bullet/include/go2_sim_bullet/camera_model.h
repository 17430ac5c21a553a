// RGB-D camera rendered by ray casting the World: per-object colour with
// Lambert shading under a headlight, depth along the optical axis in metres.
// Pinhole, square pixels, no distortion. ROS-free, deterministic.
#pragma once

#include <go2_params/pinhole_intrinsics.h>
#include <go2_sim_bullet/ray_caster.h>
#include <go2_sim_bullet/world.h>

#include <Eigen/Geometry>

#include <cstdint>
#include <string>
#include <vector>

namespace go2_sim_bullet {

struct CameraConfig {
  int width = 320;
  int height = 240;
  double horizontal_fov_deg = 90.0;
  double rate_hz = 10.0;
  double min_depth_m = 0.1;         // nearer: depth -inf (REP 118), colour still drawn
  double max_depth_m = 10.0;        // farther: depth +inf, colour still drawn
  double color_max_range_m = 20.0;  // colour rays stop here (background beyond)
  double ambient = 0.3;             // shade = ambient + (1 - ambient) * |cos(incidence)|
  Rgb background{0.f, 0.f, 0.f};    // colour where nothing is hit
  int render_threads = 1;           // 2: the second half of the tiles on a second thread

  // Throws std::invalid_argument naming the first bad parameter ("camera/width").
  void validate(const std::string& ns = "camera/") const;
};

// Pinhole intrinsics: pixel (u, v) (integer = pixel centre) sees the ray
// ((u - cx) / fx, (v - cy) / fy, 1) in the optical frame (z forward, x right,
// y down). cx = (width - 1) / 2, fx = fy = (width / 2) / tan(hfov / 2).
using CameraIntrinsics = go2_params::PinholeIntrinsics;  // the repo's one intrinsics struct

struct CameraFrame {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;     // row-major, 3 bytes per pixel (rgb8)
  std::vector<float> depth_m;        // row-major (32FC1): z in the optical frame
  std::vector<std::int32_t> object;  // World::objects index, RayHit::kGroundIndex or kMissIndex
};

class CameraModel {
 public:
  // Copies the colours of `world`'s objects; the caster must be built on the same world.
  CameraModel(const CameraConfig& config, const World& world);

  // Renders from the pose of the optical frame in the map. Not re-entrant (one
  // render at a time per CameraModel); uses render_threads threads.
  void render(const RayCaster& caster, const Eigen::Isometry3d& T_map_optical,
              CameraFrame& out) const;

  const CameraConfig& config() const { return config_; }
  const CameraIntrinsics& intrinsics() const { return intrinsics_; }

  // Rotation from camera_link (x forward, y left, z up) to the optical frame.
  static Eigen::Matrix3d linkToOptical();

 private:
  CameraConfig config_;
  CameraIntrinsics intrinsics_;
  // Albedo by object index + 2: [0] ground, [1] background (miss or beyond the
  // colour range, drawn unshaded), [2 + i] World::objects[i]; r, g, b, 0 (4 floats
  // per entry for 4-lane shading).
  std::vector<float> albedo_;
  // Rays in 4 x 4 tiles (one 16-wide coherent packet each), grouped in bands of 4
  // image rows; ray i sees pixel_[i] along the optical-frame unit direction
  // (dir_x_[i], dir_y_[i], dir_z_[i]).
  std::vector<float> dir_x_, dir_y_, dir_z_;
  std::vector<std::uint32_t> pixel_;
  std::vector<std::uint32_t> ray_of_pixel_;  // row-major pixel -> ray index within its band
  std::vector<std::size_t> band_begin_;  // first ray (= first row-major pixel) of each band, + n
  std::size_t max_band_rays_ = 0;
  float cast_range_m_ = 0.f;
  // Per render thread: a contiguous run of whole bands and its scratch arrays.
  std::vector<std::size_t> chunk_begin_;  // band index; render_threads + 1 entries
  struct Scratch {
    std::vector<float> range_m, abs_cos;
    std::vector<std::int32_t> object;
  };
  mutable std::vector<Scratch> scratch_;
};

}  // namespace go2_sim_bullet
