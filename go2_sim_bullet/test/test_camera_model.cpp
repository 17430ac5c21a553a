// RGB-D camera: a known world gives the expected colour and depth at chosen
// pixels (plane facing the camera, ground, sky, a victim cylinder), both backends.
#include <go2_sim_bullet/camera_model.h>
#include <go2_sim_bullet/sensor_bench_world.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <vector>

#include "s2_test_world.h"
#include "sensor_test_worlds.h"

namespace go2_sim_bullet {
namespace {

const Rgb kWallColour{0.8f, 0.2f, 0.1f};
const Rgb kVictimColour{0.9f, 0.1f, 0.7f};
constexpr double kCamHeight = 1.0;

// A 2 m high wall whose face is at x = 4.9, a victim cylinder (radius 0.25 m,
// front at x = 2.25) in front of it, camera at (0, 0, 1) looking along +x.
World frontWall() {
  World w;
  w.objects.push_back(
      test::makeBox(ObjectKind::Wall, 5.0, 0.0, 1.0, 0.2, 20.0, 2.0, "wall", kWallColour));
  WorldObject v;
  v.kind = ObjectKind::Victim;
  v.shape = Shape::Cylinder;
  v.centre_m = Eigen::Vector3d(2.5, 0.0, 0.25);
  v.size_m = Eigen::Vector3d(0.5, 0.5, 0.5);
  v.colour = kVictimColour;
  v.id = 7;
  w.objects.push_back(v);
  return w;
}

Eigen::Isometry3d opticalPose(double yaw = 0.0) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0, 0, kCamHeight);
  T.linear() =
      Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).matrix() * CameraModel::linkToOptical();
  return T;
}

std::uint8_t shaded(float albedo, float cos_incidence, float ambient = 0.3f) {
  return static_cast<std::uint8_t>(
      std::lround(255.f * albedo * (ambient + (1 - ambient) * cos_incidence)));
}

class CameraModelTest : public ::testing::TestWithParam<RayBackend> {};

TEST_P(CameraModelTest, KnownWorldGivesExpectedColourAndDepth) {
  const World w = frontWall();
  RayCasterOptions opt;
  opt.backend = GetParam();
  auto caster = makeRayCaster(w, opt);
  CameraModel cam(CameraConfig(), w);
  const CameraIntrinsics& k = cam.intrinsics();
  EXPECT_DOUBLE_EQ(k.fx, 160.0);  // 320 px, 90 deg
  EXPECT_DOUBLE_EQ(k.cx, 159.5);
  EXPECT_DOUBLE_EQ(k.cy, 119.5);
  CameraFrame f;
  cam.render(*caster, opticalPose(), f);
  ASSERT_EQ(f.width, 320);
  ASSERT_EQ(f.rgb.size(), 320u * 240u * 3u);
  auto at = [&f](int u, int v) { return static_cast<std::size_t>(v * f.width + u); };
  auto ray_z = [&k](int u, int v) {
    return 1.0 / Eigen::Vector3d((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1).norm();
  };

  // Wall pixels (above the victim, below the wall top): depth is the plane
  // distance 4.9 m for every pixel; colour shaded by cos(incidence) = ray z.
  for (int u : {0, 40, 159, 300}) {
    const int v = 100;
    const std::size_t i = at(u, v);
    EXPECT_EQ(f.object[i], 0) << u;
    EXPECT_NEAR(f.depth_m[i], 4.9f, 1e-3f) << u;
    const float c = static_cast<float>(ray_z(u, v));
    EXPECT_EQ(f.rgb[3 * i], shaded(kWallColour.r, c)) << u;
    EXPECT_EQ(f.rgb[3 * i + 1], shaded(kWallColour.g, c)) << u;
    EXPECT_EQ(f.rgb[3 * i + 2], shaded(kWallColour.b, c)) << u;
  }
  // Sky above the 2 m wall: v = 0 looks up 36.7 deg, passing 2.0 m at x < 1.4 m.
  {
    const std::size_t i = at(160, 0);
    EXPECT_EQ(f.object[i], RayHit::kMissIndex);
    EXPECT_TRUE(std::isinf(f.depth_m[i]) && f.depth_m[i] > 0);
    EXPECT_EQ(f.rgb[3 * i], 0);
  }
  // Ground at the bottom row: depth = h * fy / (v - cy).
  {
    const int u = 20, v = 239;
    const std::size_t i = at(u, v);
    EXPECT_EQ(f.object[i], RayHit::kGroundIndex);
    EXPECT_NEAR(f.depth_m[i], kCamHeight * k.fy / (v - k.cy), 1e-3);
    const double cos_inc = ((v - k.cy) / k.fy) * ray_z(u, v);
    EXPECT_EQ(f.rgb[3 * i], shaded(w.ground_colour.r, static_cast<float>(cos_inc)));
  }
  // Victim: pixel centre column, 0.25 m above the ground at x = 2.25 m.
  {
    const int v = static_cast<int>(std::lround(k.cy + k.fy * (kCamHeight - 0.25) / 2.25));
    const std::size_t i = at(160, v);
    EXPECT_EQ(f.object[i], 1);
    EXPECT_NEAR(f.depth_m[i], 2.25f, 3e-3f);
    EXPECT_GT(f.rgb[3 * i], 150);  // magenta: strong red and blue, little green
    EXPECT_LT(f.rgb[3 * i + 1], 40);
    EXPECT_GT(f.rgb[3 * i + 2], 120);
  }
}

TEST_P(CameraModelTest, YawedCameraSeesTheSideWallAndDepthLimits) {
  World w = test::boxRoom(5.0, 4.0, 2.5);
  w.objects[2].colour = Rgb{0.f, 1.f, 0.f};  // north wall, inner face y = 4
  RayCasterOptions opt;
  opt.backend = GetParam();
  auto caster = makeRayCaster(w, opt);
  CameraConfig cfg;
  cfg.max_depth_m = 3.5;
  CameraModel cam(cfg, w);
  CameraFrame f;
  cam.render(*caster, opticalPose(M_PI / 2), f);  // looks along +y
  const std::size_t i = static_cast<std::size_t>(100 * f.width + 160);
  EXPECT_EQ(f.object[i], 2);
  EXPECT_TRUE(std::isinf(f.depth_m[i]) && f.depth_m[i] > 0);  // 4 m > max_depth 3.5 m
  EXPECT_GT(f.rgb[3 * i + 1], 200);                           // colour still drawn
  EXPECT_EQ(f.rgb[3 * i], 0);
  cfg.max_depth_m = 10;
  CameraModel cam2(cfg, w);
  cam2.render(*caster, opticalPose(M_PI / 2), f);
  EXPECT_NEAR(f.depth_m[i], 4.0f, 1e-3f);
}

TEST_P(CameraModelTest, RenderIsDeterministic) {
  const World w = frontWall();
  RayCasterOptions opt;
  opt.backend = GetParam();
  auto caster = makeRayCaster(w, opt);
  CameraModel cam(CameraConfig(), w);
  CameraFrame a, b;
  cam.render(*caster, opticalPose(0.3), a);
  cam.render(*caster, opticalPose(0.3), b);
  EXPECT_EQ(a.rgb, b.rgb);
  EXPECT_EQ(a.object, b.object);
  for (std::size_t i = 0; i < a.depth_m.size(); ++i) {
    ASSERT_TRUE(a.depth_m[i] == b.depth_m[i] ||
                (std::isnan(a.depth_m[i]) && std::isnan(b.depth_m[i])));
  }
}

TEST_P(CameraModelTest, TwoRenderThreadsGiveTheSameImage) {
  const World w = frontWall();
  RayCasterOptions opt;
  opt.backend = GetParam();
  auto caster = makeRayCaster(w, opt);
  CameraConfig cfg;
  cfg.width = 100;  // not a multiple of the 8 x 8 tiles
  cfg.height = 75;
  CameraModel one(cfg, w);
  cfg.render_threads = 2;
  CameraModel two(cfg, w);
  CameraFrame a, b;
  one.render(*caster, opticalPose(0.2), a);
  two.render(*caster, opticalPose(0.2), b);
  EXPECT_EQ(a.rgb, b.rgb);
  EXPECT_EQ(a.object, b.object);
  EXPECT_EQ(a.depth_m, b.depth_m);
  EXPECT_EQ(a.object[37 * 100 + 50], 0);  // the wall, centre of the image
}

INSTANTIATE_TEST_SUITE_P(Backends, CameraModelTest,
                         ::testing::Values(RayBackend::Embree, RayBackend::Bullet),
                         [](const ::testing::TestParamInfo<RayBackend>& info) {
                           return info.param == RayBackend::Embree ? "embree" : "bullet";
                         });

// The optimised render (16-wide packets in 4 x 4 tiles, compact fan hits, a per-triangle
// normal table, row-major shading) against a straightforward reference: every pixel
// cast on its own with rtcIntersect1 (Embree single mode, RayCaster::cast) and shaded
// by the documented formulas. Same image within float rounding.
TEST(CameraModel, OptimisedRenderMatchesPerPixelSingleRayReference) {
  const World w = test::loadS2World();
  const auto poses = freeSensorPoses(w, 6, 0.35);
  ASSERT_EQ(poses.size(), 6u);
  RayCasterOptions single_opt;
  single_opt.embree_mode = EmbreeRayMode::Single;
  single_opt.embree_tile_mode = EmbreeRayMode::Single;
  single_opt.embree_robust = true;
  auto reference_caster = makeRayCaster(w, single_opt);
  for (const EmbreeRayMode mode : {EmbreeRayMode::Packet16, EmbreeRayMode::Packet8}) {
    RayCasterOptions opt;
    opt.embree_tile_mode = mode;
    auto caster = makeRayCaster(w, opt);
    const CameraConfig cfg;
    const CameraModel cam(cfg, w);
    const CameraIntrinsics& k = cam.intrinsics();
    std::size_t object_mismatch = 0, pixels = 0, hits = 0;
    int max_rgb_diff = 0;
    double max_depth_rel = 0.0;
    for (Eigen::Isometry3d T : poses) {
      T.linear() = T.linear() * CameraModel::linkToOptical();
      CameraFrame f;
      cam.render(*caster, T, f);
      const Eigen::Matrix3f rot = T.rotation().cast<float>();
      std::vector<Ray> ray(1);
      std::vector<RayHit> hit;
      for (int v = 0; v < cfg.height; ++v) {
        for (int u = 0; u < cfg.width; ++u) {
          const Eigen::Vector3f d =
              Eigen::Vector3d((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0).normalized().cast<float>();
          ray[0].origin_m = T.translation().cast<float>();
          ray[0].direction = rot * d;
          const float max_range = std::max(static_cast<float>(cfg.color_max_range_m),
                                           static_cast<float>(cfg.max_depth_m) / 0.5f);
          reference_caster->cast(ray, 0.f, max_range, hit);
          const RayHit& h = hit[0];
          Rgb c = cfg.background;
          float depth = std::numeric_limits<float>::infinity();
          int object = RayHit::kMissIndex;
          if (h.hit) {
            depth = h.range_m * d.z();
            if (depth > cfg.max_depth_m)
              depth = std::numeric_limits<float>::infinity();
            else if (depth < cfg.min_depth_m)
              depth = -std::numeric_limits<float>::infinity();
            if (h.range_m <= cfg.color_max_range_m) {
              object = h.object_index;
              const Rgb a = object >= 0 ? w.objects[static_cast<std::size_t>(object)].colour
                                        : w.ground_colour;
              const float shade =
                  static_cast<float>(cfg.ambient) + (1.f - static_cast<float>(cfg.ambient)) *
                                                        std::abs(h.normal.dot(ray[0].direction));
              c = Rgb{a.r * shade, a.g * shade, a.b * shade};
            }
          }
          const std::size_t p = static_cast<std::size_t>(v * cfg.width + u);
          ++pixels;
          if (f.object[p] != object) {
            ++object_mismatch;
            continue;
          }
          hits += object != RayHit::kMissIndex;
          const float rgb_ref[3] = {c.r, c.g, c.b};
          for (int ch = 0; ch < 3; ++ch) {
            const int ref =
                static_cast<int>(std::lround(255.f * std::clamp(rgb_ref[ch], 0.f, 1.f)));
            max_rgb_diff =
                std::max(max_rgb_diff, std::abs(ref - static_cast<int>(f.rgb[3 * p + ch])));
          }
          if (std::isfinite(depth)) {
            ASSERT_TRUE(std::isfinite(f.depth_m[p])) << "pixel " << u << ", " << v;
            max_depth_rel = std::max(max_depth_rel,
                                     std::abs(static_cast<double>(f.depth_m[p]) - depth) / depth);
          } else {
            ASSERT_EQ(f.depth_m[p], depth) << "pixel " << u << ", " << v;
          }
        }
      }
    }
    // Only pixels whose ray grazes a triangle edge within float rounding may see a
    // different object; colour within one grey level, depth within 1e-5 relative.
    EXPECT_LE(object_mismatch, pixels / 20000) << "mode " << static_cast<int>(mode);
    EXPECT_GT(hits, pixels / 2);
    EXPECT_LE(max_rgb_diff, 1);
    EXPECT_LT(max_depth_rel, 1e-5);
    std::printf(
        "mode %d: %zu of %zu pixels with another object, max rgb diff %d, max depth "
        "rel %.2g\n",
        static_cast<int>(mode), object_mismatch, pixels, max_rgb_diff, max_depth_rel);
  }
}

TEST(CameraModel, ValidationNamesTheParameter) {
  CameraConfig c;
  c.width = 0;
  try {
    CameraModel cam(c, World());
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'camera/width'"), std::string::npos) << e.what();
  }
  c = CameraConfig();
  c.horizontal_fov_deg = 180;
  EXPECT_THROW(CameraModel(c, World()), std::invalid_argument);
  c = CameraConfig();
  c.min_depth_m = 11;
  EXPECT_THROW(CameraModel(c, World()), std::invalid_argument);
  c = CameraConfig();
  c.ambient = std::nan("");
  EXPECT_THROW(CameraModel(c, World()), std::invalid_argument);
}

}  // namespace
}  // namespace go2_sim_bullet
