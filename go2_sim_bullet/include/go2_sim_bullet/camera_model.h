// RGB-D camera rendered by ray casting the World: per-object colour with
// Lambert shading under a headlight, depth along the optical axis in metres.
// Pinhole, square pixels, no distortion. ROS-free, deterministic.
#pragma once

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
struct CameraIntrinsics {
  int width = 0, height = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0;
};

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
  std::vector<Rgb> colours_;
  Rgb ground_colour_;
  // Rays in 8 x 8 tiles (coherent packets); pixel_[i] is the pixel of ray i.
  std::vector<Eigen::Vector3f> directions_;  // optical frame, unit
  std::vector<std::uint32_t> pixel_;
  float cast_range_m_ = 0.f;
  // Per render thread: a contiguous run of whole tiles and its block buffers.
  std::vector<std::size_t> chunk_begin_;  // render_threads + 1 entries
  mutable std::vector<std::vector<Ray>> rays_;
  mutable std::vector<std::vector<RayHit>> hits_;
};

}  // namespace go2_sim_bullet
