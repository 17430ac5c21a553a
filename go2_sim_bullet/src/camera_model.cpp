#include <go2_sim_bullet/camera_model.h>
#include <go2_sim_bullet/sensor_validation.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <thread>
#ifdef __SSE2__
#include <emmintrin.h>
#endif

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
  auto add_albedo = [this](const Rgb& c) { albedo_.insert(albedo_.end(), {c.r, c.g, c.b, 0.f}); };
  add_albedo(world.ground_colour);
  add_albedo(config_.background);
  for (const WorldObject& o : world.objects)
    add_albedo(o.colour);

  constexpr int kTile = 4;  // 4 x 4 = one 16-wide packet
  float min_z = 1.f;
  for (int ty = 0; ty < config_.height; ty += kTile) {
    band_begin_.push_back(pixel_.size());
    for (int tx = 0; tx < config_.width; tx += kTile) {
      for (int v = ty; v < std::min(ty + kTile, config_.height); ++v) {
        for (int u = tx; u < std::min(tx + kTile, config_.width); ++u) {
          const Eigen::Vector3f d = Eigen::Vector3d((u - intrinsics_.cx) / intrinsics_.fx,
                                                    (v - intrinsics_.cy) / intrinsics_.fy, 1.0)
                                        .normalized()
                                        .cast<float>();
          min_z = std::min(min_z, d.z());
          dir_x_.push_back(d.x());
          dir_y_.push_back(d.y());
          dir_z_.push_back(d.z());
          pixel_.push_back(static_cast<std::uint32_t>(v * config_.width + u));
        }
      }
    }
    max_band_rays_ = std::max(max_band_rays_, pixel_.size() - band_begin_.back());
  }
  band_begin_.push_back(pixel_.size());
  ray_of_pixel_.resize(pixel_.size());
  for (std::size_t band = 0; band + 1 < band_begin_.size(); ++band) {
    for (std::size_t i = band_begin_[band]; i < band_begin_[band + 1]; ++i)
      ray_of_pixel_[pixel_[i]] = static_cast<std::uint32_t>(i - band_begin_[band]);
  }
  // Cast far enough for the colour range and for the depth range in the corners.
  cast_range_m_ = std::max(static_cast<float>(config_.color_max_range_m),
                           static_cast<float>(config_.max_depth_m) / min_z);
  // Split on a band boundary so each thread keeps whole coherent tiles.
  const std::size_t bands = band_begin_.size() - 1,
                    threads = static_cast<std::size_t>(config_.render_threads);
  for (std::size_t t = 0; t <= threads; ++t) {
    chunk_begin_.push_back((bands * t) / threads);
  }
  scratch_.resize(threads);
  for (Scratch& sc : scratch_) {
    for (auto* v : {&sc.range_m, &sc.abs_cos})
      v->resize(max_band_rays_);
    sc.object.resize(max_band_rays_);
  }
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
  const float cast_range = cast_range_m_;
  const float inf = std::numeric_limits<float>::infinity();
  // Round half up; c >= 0 after the clamp (std::lround costs a libm call per channel).
  auto to_byte = [](float c) {
    return static_cast<std::uint8_t>(255.f * std::min(std::max(c, 0.f), 1.f) + 0.5f);
  };
  // One band (4 image rows) at a time: rotate the directions, cast the fan, shade
  // while the band's arrays are in cache. Threads write disjoint pixels.
  // Raw pointers and local copies: stores through uint8_t* may alias anything, so
  // members and vector data pointers would otherwise be reloaded per pixel.
  std::uint8_t* const rgb_out = out.rgb.data();
  float* const depth_out = out.depth_m.data();
  std::int32_t* const object_out = out.object.data();
  const float* const albedos = albedo_.data();
  const std::uint32_t* const ray_of_pixel = ray_of_pixel_.data();
  const float* const ox = dir_x_.data();
  const float* const oy = dir_y_.data();
  const float* const oz = dir_z_.data();
  auto render_range = [=, &caster](std::size_t t) {
    Scratch& sc = scratch_[t];
    float* const range = sc.range_m.data();
    float* const abs_cos = sc.abs_cos.data();
    std::int32_t* const object = sc.object.data();
    for (std::size_t band = chunk_begin_[t]; band < chunk_begin_[t + 1]; ++band) {
      const std::size_t b = band_begin_[band], count = band_begin_[band + 1] - b;
      RayFan fan;
      fan.origin_m = origin;
      fan.rotation = rot;
      fan.dir_x = ox + b;
      fan.dir_y = oy + b;
      fan.dir_z = oz + b;
      fan.count = count;
      FanHits hits;
      hits.range_m = range;
      hits.object = object;
      hits.abs_cos = abs_cos;
      caster.castFan(fan, 0.f, cast_range, hits, RayPattern::Tiles);
      // Shade in row-major pixel order (the band's rows are pixels b .. b + count):
      // contiguous stores, gathers from the band's arrays in L1; branch-free.
      for (std::size_t p = b; p < b + count; ++p) {
        const std::uint32_t k = ray_of_pixel[p];
        const std::int32_t obj = object[k];
        const float r = range[k];
        const bool coloured = obj != RayHit::kMissIndex && r <= color_range;
        float depth = r * oz[b + k];  // +inf on a miss
        depth = depth > max_depth ? inf : (depth < min_depth ? -inf : depth);
        const float* const albedo = albedos + 4 * (coloured ? obj + 2 : 1);
        const float shade = coloured ? ambient + (1.f - ambient) * abs_cos[k] : 1.f;
        depth_out[p] = depth;
        object_out[p] = coloured ? obj : RayHit::kMissIndex;
        std::uint8_t* px = rgb_out + 3 * p;
#ifdef __SSE2__
        // 4 lanes, 4 bytes stored: the 4th is the next pixel of the same band (rewritten
        // next, by this thread); the band's last pixel (another thread's next) is scalar.
        if (p + 1 < b + count) {
          const __m128 c = _mm_mul_ps(_mm_loadu_ps(albedo), _mm_set1_ps(shade));
          const __m128 clamped = _mm_min_ps(_mm_max_ps(c, _mm_setzero_ps()), _mm_set1_ps(1.f));
          const __m128i v = _mm_cvttps_epi32(
              _mm_add_ps(_mm_mul_ps(clamped, _mm_set1_ps(255.f)), _mm_set1_ps(0.5f)));
          const __m128i bytes = _mm_packus_epi16(_mm_packs_epi32(v, v), _mm_setzero_si128());
          const int word = _mm_cvtsi128_si32(bytes);
          std::memcpy(px, &word, 4);
          continue;
        }
#endif
        px[0] = to_byte(albedo[0] * shade);
        px[1] = to_byte(albedo[1] * shade);
        px[2] = to_byte(albedo[2] * shade);
      }
    }
  };
  if (scratch_.size() == 1 || !caster.threadSafe()) {
    for (std::size_t t = 0; t < scratch_.size(); ++t) {
      render_range(t);
    }
  } else {
    std::thread second(render_range, 1);
    render_range(0);
    second.join();
  }
}

}  // namespace go2_sim_bullet
