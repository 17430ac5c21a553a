#include <go2_sim_bullet/camera_model.h>
#include <go2_sim_bullet/sensor_validation.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <thread>

namespace go2_sim_bullet {

void CameraConfig::validate(const std::string& ns) const {
  requireInRange(ns + "width", width, 1, 8192);
  requireInRange(ns + "height", height, 1, 8192);
  requireInRange(ns + "horizontal_fov_deg", horizontal_fov_deg, 1, 170);
  requireInRange(ns + "rate_hz", rate_hz, 0.1, 1000);
  requireInRange(ns + "min_depth_m", min_depth_m, 0, 1000);
  requireInRange(ns + "max_depth_m", max_depth_m, 0.01, 1000);
  requireLess(ns + "min_depth_m", min_depth_m, ns + "max_depth_m", max_depth_m);
  requireInRange(ns + "color_max_range_m", color_max_range_m, 0.01, 10000);
  requireInRange(ns + "ambient", ambient, 0, 1);
  requireInRange(ns + "background/r", background.r, 0, 1);
  requireInRange(ns + "background/g", background.g, 0, 1);
  requireInRange(ns + "background/b", background.b, 0, 1);
  requireInRange(ns + "render_threads", render_threads, 1, 2);
}

Eigen::Matrix3d CameraModel::linkToOptical() {
  Eigen::Matrix3d r;  // columns: optical x, y, z expressed in camera_link
  r << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  return r;
}

CameraModel::CameraModel(const CameraConfig& config, const World& world) : config_(config) {
  config_.validate();
  intrinsics_.width = config_.width;
  intrinsics_.height = config_.height;
  intrinsics_.fx = 0.5 * config_.width / std::tan(0.5 * config_.horizontal_fov_deg * M_PI / 180.0);
  intrinsics_.fy = intrinsics_.fx;
  intrinsics_.cx = 0.5 * (config_.width - 1);
  intrinsics_.cy = 0.5 * (config_.height - 1);
  for (const WorldObject& o : world.objects)
    colours_.push_back(o.colour);
  ground_colour_ = world.ground_colour;

  constexpr int kTile = 8;
  float min_z = 1.f;
  for (int ty = 0; ty < config_.height; ty += kTile) {
    for (int tx = 0; tx < config_.width; tx += kTile) {
      for (int v = ty; v < std::min(ty + kTile, config_.height); ++v) {
        for (int u = tx; u < std::min(tx + kTile, config_.width); ++u) {
          const Eigen::Vector3f d = Eigen::Vector3d((u - intrinsics_.cx) / intrinsics_.fx,
                                                    (v - intrinsics_.cy) / intrinsics_.fy, 1.0)
                                        .normalized()
                                        .cast<float>();
          min_z = std::min(min_z, d.z());
          directions_.push_back(d);
          pixel_.push_back(static_cast<std::uint32_t>(v * config_.width + u));
        }
      }
    }
  }
  // Cast far enough for the colour range and for the depth range in the corners.
  cast_range_m_ = std::max(static_cast<float>(config_.color_max_range_m),
                           static_cast<float>(config_.max_depth_m) / min_z);
  // Split on a tile boundary (64 rays) so each thread keeps whole coherent tiles.
  const std::size_t n = directions_.size(),
                    threads = static_cast<std::size_t>(config_.render_threads);
  const std::size_t tiles = (n + 63) / 64;
  for (std::size_t t = 0; t <= threads; ++t) {
    chunk_begin_.push_back(std::min(n, 64 * ((tiles * t) / threads)));
  }
  rays_.resize(threads);
  hits_.resize(threads);
}

void CameraModel::render(const RayCaster& caster, const Eigen::Isometry3d& T_map_optical,
                         CameraFrame& out) const {
  const std::size_t n = static_cast<std::size_t>(config_.width) * config_.height;
  out.width = config_.width;
  out.height = config_.height;
  out.rgb.resize(3 * n);
  out.depth_m.resize(n);
  out.object.resize(n);
  const Eigen::Matrix3f rot = T_map_optical.rotation().cast<float>();
  const Eigen::Vector3f origin = T_map_optical.translation().cast<float>();
  const float ambient = static_cast<float>(config_.ambient);
  const float min_depth = static_cast<float>(config_.min_depth_m);
  const float max_depth = static_cast<float>(config_.max_depth_m);
  const float color_range = static_cast<float>(config_.color_max_range_m);
  const float inf = std::numeric_limits<float>::infinity();
  // Round half up; c >= 0 after the clamp (std::lround costs a libm call per channel).
  auto to_byte = [](float c) {
    return static_cast<std::uint8_t>(255.f * std::clamp(c, 0.f, 1.f) + 0.5f);
  };
  // Blocks of kBlock rays (whole tiles): generate, cast and shade while the rays
  // and hits are still in cache. Threads write disjoint pixels.
  constexpr std::size_t kBlock = 1024;
  // Raw pointers and local copies: stores through uint8_t* may alias anything, so
  // members and vector data pointers would otherwise be reloaded per pixel.
  std::uint8_t* const rgb_out = out.rgb.data();
  float* const depth_out = out.depth_m.data();
  std::int32_t* const object_out = out.object.data();
  const Rgb* const colours = colours_.data();
  const Rgb ground = ground_colour_, background = config_.background;
  const std::uint32_t* const pixel = pixel_.data();
  const Eigen::Vector3f* const dirs = directions_.data();
  auto render_range = [=, &caster](std::size_t t) {
    std::vector<Ray>& rays = rays_[t];
    std::vector<RayHit>& hits = hits_[t];
    for (std::size_t b = chunk_begin_[t]; b < chunk_begin_[t + 1]; b += kBlock) {
      const std::size_t count = std::min(kBlock, chunk_begin_[t + 1] - b);
      rays.resize(count);
      for (std::size_t k = 0; k < count; ++k) {
        rays[k].origin_m = origin;
        rays[k].direction = rot * dirs[b + k];
      }
      caster.cast(rays, 0.f, cast_range_m_, hits, RayPattern::Tiles);
      const Ray* const ray = rays.data();
      const RayHit* const hit = hits.data();
      for (std::size_t k = 0; k < count; ++k) {
        const RayHit& h = hit[k];
        const std::uint32_t p = pixel[b + k];
        Rgb c = background;
        float depth = inf;
        std::int32_t object = RayHit::kMissIndex;
        if (h.hit) {
          depth = h.range_m * dirs[b + k].z();
          if (depth > max_depth) {
            depth = inf;
          } else if (depth < min_depth) {
            depth = -inf;
          }
          if (h.range_m <= color_range) {
            object = h.object_index;
            const Rgb albedo =
                h.object_index >= 0 ? colours[static_cast<std::size_t>(h.object_index)] : ground;
            const float shade =
                ambient + (1.f - ambient) * std::abs(h.normal.dot(ray[k].direction));
            c = Rgb{albedo.r * shade, albedo.g * shade, albedo.b * shade};
          }
        }
        depth_out[p] = depth;
        object_out[p] = object;
        std::uint8_t* px = rgb_out + 3 * static_cast<std::size_t>(p);
        px[0] = to_byte(c.r);
        px[1] = to_byte(c.g);
        px[2] = to_byte(c.b);
      }
    }
  };
  if (rays_.size() == 1 || !caster.threadSafe()) {
    for (std::size_t t = 0; t < rays_.size(); ++t) {
      render_range(t);
    }
  } else {
    std::thread second(render_range, 1);
    render_range(0);
    second.join();
  }
}

}  // namespace go2_sim_bullet
