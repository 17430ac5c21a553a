// Ray casting against analytic answers in a box room, for every backend.
#include <go2_sim_bullet/embree_ray_caster.h>
#include <go2_sim_bullet/lidar_model.h>
#include <go2_sim_bullet/ray_caster.h>
#include <go2_sim_bullet/sensor_bench_world.h>
#include <go2_sim_bullet/world.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "s2_test_world.h"

namespace go2_sim_bullet {
namespace {

constexpr double kHalfX = 5.0, kHalfY = 4.0, kWallT = 0.2, kWallH = 2.5;
constexpr float kTol = 1e-3f;

WorldObject box(ObjectKind kind, double x, double y, double z, double sx, double sy, double sz,
                double yaw = 0.0, const std::string& name = "") {
  WorldObject o;
  o.kind = kind;
  o.shape = Shape::Box;
  o.centre_m = Eigen::Vector3d(x, y, z);
  o.size_m = Eigen::Vector3d(sx, sy, sz);
  o.yaw_rad = yaw;
  o.name = name;
  return o;
}

// Room with inner faces at x = +-5, y = +-4; walls 2.5 m high, no ceiling.
World boxRoom() {
  World w;
  w.min_x_m = -kHalfX - kWallT;
  w.max_x_m = kHalfX + kWallT;
  w.min_y_m = -kHalfY - kWallT;
  w.max_y_m = kHalfY + kWallT;
  const double h = kWallH / 2;
  w.objects.push_back(box(ObjectKind::Wall, kHalfX + kWallT / 2, 0, h, kWallT,
                          2 * kHalfY + 2 * kWallT, kWallH, 0, "wall_east"));
  w.objects.push_back(box(ObjectKind::Wall, -kHalfX - kWallT / 2, 0, h, kWallT,
                          2 * kHalfY + 2 * kWallT, kWallH, 0, "wall_west"));
  w.objects.push_back(box(ObjectKind::Wall, 0, kHalfY + kWallT / 2, h, 2 * kHalfX, kWallT, kWallH,
                          0, "wall_north"));
  w.objects.push_back(box(ObjectKind::Wall, 0, -kHalfY - kWallT / 2, h, 2 * kHalfX, kWallT, kWallH,
                          0, "wall_south"));
  return w;
}

struct BackendCase {
  RayBackend backend;
  EmbreeRayMode mode;
  bool bullet_mesh;
  const char* label;
};

class RayCasterTest : public ::testing::TestWithParam<BackendCase> {
 protected:
  std::unique_ptr<RayCaster> make(const World& w) {
    RayCasterOptions opt;
    opt.backend = GetParam().backend;
    opt.embree_mode = GetParam().mode;
    opt.bullet_triangle_mesh = GetParam().bullet_mesh;
    return makeRayCaster(w, opt);
  }
};

Ray ray(float ox, float oy, float oz, float dx, float dy, float dz) {
  Ray r;
  r.origin_m = Eigen::Vector3f(ox, oy, oz);
  r.direction = Eigen::Vector3f(dx, dy, dz).normalized();
  return r;
}

TEST_P(RayCasterTest, HorizontalRingMatchesAnalyticRanges) {
  const World w = boxRoom();
  auto caster = make(w);
  std::vector<Ray> rays;
  const float ox = 0.7f, oy = -0.3f, oz = 1.2f;
  for (int i = 0; i < 361; ++i) {  // 361: not a multiple of any packet width
    const double a = 2 * M_PI * i / 361.0 + 0.001;
    rays.push_back(ray(ox, oy, oz, std::cos(a), std::sin(a), 0));
  }
  std::vector<RayHit> hits;
  caster->cast(rays, 0.f, 30.f, hits);
  ASSERT_EQ(hits.size(), rays.size());
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const double dx = rays[i].direction.x(), dy = rays[i].direction.y();
    const double tx = dx > 0 ? (kHalfX - ox) / dx : (-kHalfX - ox) / dx;
    const double ty = dy > 0 ? (kHalfY - oy) / dy : (-kHalfY - oy) / dy;
    const double expected =
        std::min(std::abs(dx) < 1e-12 ? 1e9 : tx, std::abs(dy) < 1e-12 ? 1e9 : ty);
    const int expected_obj = tx < ty ? (dx > 0 ? 0 : 1) : (dy > 0 ? 2 : 3);
    ASSERT_TRUE(hits[i].hit) << "beam " << i;
    EXPECT_NEAR(hits[i].range_m, expected, kTol) << "beam " << i;
    EXPECT_EQ(hits[i].object_index, expected_obj) << "beam " << i;
    const Eigen::Vector3f n_expected = expected_obj == 0   ? Eigen::Vector3f(-1, 0, 0)
                                       : expected_obj == 1 ? Eigen::Vector3f(1, 0, 0)
                                       : expected_obj == 2 ? Eigen::Vector3f(0, -1, 0)
                                                           : Eigen::Vector3f(0, 1, 0);
    EXPECT_LT((hits[i].normal - n_expected).norm(), 1e-3f) << "beam " << i;
  }
}

TEST_P(RayCasterTest, MissesAreFlaggedAndGroundIsHit) {
  auto caster = make(boxRoom());
  std::vector<Ray> rays = {ray(0, 0, 1, 0, 0, 1),    // straight up: no ceiling
                           ray(0, 0, 1, 1, 0, 1),    // over the 2.5 m wall
                           ray(0, 0, 1, 1, 0, 0),    // wall at 5 m, beyond 3 m
                           ray(0, 0, 1, 1, 0, -1),   // ground at sqrt(2) m
                           ray(0, 0, 1, 0, 0, -1)};  // ground at 1 m
  std::vector<RayHit> hits;
  caster->cast(rays, 0.f, 3.f, hits);
  for (int i = 0; i < 3; ++i) {
    EXPECT_FALSE(hits[i].hit) << "ray " << i;
    EXPECT_EQ(hits[i].object_index, RayHit::kMissIndex) << "ray " << i;
    EXPECT_TRUE(std::isinf(hits[i].range_m)) << "ray " << i;
    EXPECT_EQ(hits[i].normal, Eigen::Vector3f::Zero()) << "ray " << i;
  }
  EXPECT_TRUE(hits[3].hit);
  EXPECT_EQ(hits[3].object_index, RayHit::kGroundIndex);
  EXPECT_NEAR(hits[3].range_m, std::sqrt(2.f), kTol);
  EXPECT_LT((hits[3].normal - Eigen::Vector3f::UnitZ()).norm(), 1e-6f);
  EXPECT_NEAR(hits[4].range_m, 1.f, kTol);
  // Over the wall with a long range: still a miss (the world has no ceiling).
  caster->cast(rays, 0.f, 100.f, hits);
  EXPECT_FALSE(hits[0].hit);
  EXPECT_FALSE(hits[1].hit);
  EXPECT_TRUE(hits[2].hit);
  EXPECT_NEAR(hits[2].range_m, 5.f, kTol);
}

TEST_P(RayCasterTest, MinRangeSkipsNearSurfaces) {
  auto caster = make(boxRoom());
  std::vector<RayHit> hits;
  caster->cast({ray(4.5f, 0, 1, 1, 0, 0)}, 0.f, 10.f, hits);
  EXPECT_NEAR(hits[0].range_m, 0.5f, kTol);
  // The whole 0.2 m east wall is nearer than min_range: skipped, a miss.
  caster->cast({ray(4.5f, 0, 1, 1, 0, 0)}, 0.8f, 10.f, hits);
  EXPECT_FALSE(hits[0].hit);
}

TEST_P(RayCasterTest, RotatedBoxAndCylinder) {
  World w = boxRoom();
  w.objects.push_back(box(ObjectKind::Box, 3, 0, 1, 1, 1, 2, M_PI / 4, "diamond"));  // index 4
  WorldObject cyl;
  cyl.kind = ObjectKind::Victim;
  cyl.shape = Shape::Cylinder;
  cyl.centre_m = Eigen::Vector3d(-2, 2, 0.5);
  cyl.size_m = Eigen::Vector3d(1.0, 1.0, 1.0);  // radius 0.5
  w.objects.push_back(cyl);                     // index 5
  auto caster = make(w);
  std::vector<RayHit> hits;
  caster->cast({ray(0, 0.1f, 1, 1, 0, 0), ray(0, 0, 0.5f, -1, 1, 0), ray(-2, 2, 3, 0, 0, -1)}, 0.f,
               20.f, hits);
  // Diamond |x - 3| + |y| = sqrt(2)/2 at y = 0.1.
  ASSERT_TRUE(hits[0].hit);
  EXPECT_EQ(hits[0].object_index, 4);
  EXPECT_NEAR(hits[0].range_m, 3.0 - (std::sqrt(0.5) - 0.1), kTol);
  EXPECT_LT((hits[0].normal - Eigen::Vector3f(-1, 1, 0).normalized()).norm(), 1e-3f);
  // Cylinder side: |c| - r; the Embree prism is within 1 mm of the circle.
  ASSERT_TRUE(hits[1].hit);
  EXPECT_EQ(hits[1].object_index, 5);
  EXPECT_NEAR(hits[1].range_m, std::sqrt(8.0) - 0.5, 1.5e-3);
  EXPECT_LT((hits[1].normal - Eigen::Vector3f(1, -1, 0).normalized()).norm(), 1e-3f);
  // Cylinder top cap from above.
  ASSERT_TRUE(hits[2].hit);
  EXPECT_EQ(hits[2].object_index, 5);
  EXPECT_NEAR(hits[2].range_m, 2.0, kTol);
  EXPECT_LT((hits[2].normal - Eigen::Vector3f::UnitZ()).norm(), 1e-3f);
}

TEST_P(RayCasterTest, DeterministicAcrossCallsAndInstances) {
  const World w = boxRoom();
  auto a = make(w);
  auto b = make(w);
  std::vector<Ray> rays;
  for (int i = 0; i < 1000; ++i) {
    rays.push_back(ray(0.1f * (i % 7), -0.2f, 0.3f + 0.001f * i, std::cos(0.37 * i),
                       std::sin(0.37 * i), std::sin(0.11 * i)));
  }
  std::vector<RayHit> h1, h2, h3;
  a->cast(rays, 0.f, 8.f, h1);
  a->cast(rays, 0.f, 8.f, h2);
  b->cast(rays, 0.f, 8.f, h3);
  for (std::size_t i = 0; i < rays.size(); ++i) {
    EXPECT_EQ(h1[i].hit, h2[i].hit);
    EXPECT_EQ(h1[i].range_m, h2[i].range_m);
    EXPECT_EQ(h1[i].object_index, h2[i].object_index);
    EXPECT_EQ(h1[i].range_m, h3[i].range_m);
    EXPECT_EQ(h1[i].object_index, h3[i].object_index);
  }
}

TEST_P(RayCasterTest, EmptyWorldHasOnlyGround) {
  auto caster = make(World());
  std::vector<RayHit> hits;
  caster->cast({ray(0, 0, 2, 1, 0, -1), ray(0, 0, 2, 1, 0, 0)}, 0.f, 10.f, hits);
  EXPECT_EQ(hits[0].object_index, RayHit::kGroundIndex);
  EXPECT_NEAR(hits[0].range_m, 2 * std::sqrt(2.f), kTol);
  EXPECT_FALSE(hits[1].hit);
}

INSTANTIATE_TEST_SUITE_P(
    Backends, RayCasterTest,
    ::testing::Values(
        BackendCase{RayBackend::Bullet, EmbreeRayMode::Single, true, "bullet_mesh"},
        BackendCase{RayBackend::Bullet, EmbreeRayMode::Single, false, "bullet_primitives"},
        BackendCase{RayBackend::Embree, EmbreeRayMode::Single, true, "embree_single"},
        BackendCase{RayBackend::Embree, EmbreeRayMode::Packet8, true, "embree_packet8"},
        BackendCase{RayBackend::Embree, EmbreeRayMode::Packet16, true, "embree_packet16"},
        BackendCase{RayBackend::Embree, EmbreeRayMode::Stream, true, "embree_stream"}),
    [](const ::testing::TestParamInfo<BackendCase>& info) { return info.param.label; });

// Exact reference: slab test for boxes, quadric + caps for cylinders (radius scaled by
// `cylinder_radius_scale`), ground. Returns the range (or -1 for a miss within
// max_range) and the object.
double exactRange(const World& w, const Ray& r, double max_range, int& obj,
                  double cylinder_radius_scale = 1.0) {
  double best = max_range;
  obj = RayHit::kMissIndex;
  if (r.direction.z() < 0 && -r.origin_m.z() / r.direction.z() < best) {
    best = -r.origin_m.z() / r.direction.z();
    obj = RayHit::kGroundIndex;
  }
  for (std::size_t i = 0; i < w.objects.size(); ++i) {
    const WorldObject& o = w.objects[i];
    const Eigen::Matrix3d rt =
        Eigen::AngleAxisd(o.yaw_rad, Eigen::Vector3d::UnitZ()).matrix().transpose();
    const Eigen::Vector3d p = rt * (r.origin_m.cast<double>() - o.centre_m);
    const Eigen::Vector3d d = rt * r.direction.cast<double>();
    const Eigen::Vector3d h = 0.5 * o.size_m;
    double t0 = 0, t1 = 1e9;
    auto slab = [&](int k) {
      if (std::abs(d[k]) < 1e-12) {
        if (std::abs(p[k]) > h[k])
          t0 = 2e9;
        return;
      }
      double a = (-h[k] - p[k]) / d[k], b = (h[k] - p[k]) / d[k];
      if (a > b)
        std::swap(a, b);
      t0 = std::max(t0, a);
      t1 = std::min(t1, b);
    };
    if (o.shape == Shape::Box) {
      slab(0);
      slab(1);
    } else {
      const double qa = d.x() * d.x() + d.y() * d.y(), qb = 2 * (p.x() * d.x() + p.y() * d.y());
      const double radius = cylinder_radius_scale * h.x();
      const double qc = p.x() * p.x() + p.y() * p.y() - radius * radius;
      const double disc = qb * qb - 4 * qa * qc;
      if (qa < 1e-12 || disc < 0) {
        if (qc > 0)
          t0 = 2e9;
      } else {
        t0 = std::max(t0, (-qb - std::sqrt(disc)) / (2 * qa));
        t1 = std::min(t1, (-qb + std::sqrt(disc)) / (2 * qa));
      }
    }
    slab(2);
    if (t0 <= t1 && t0 > 0 && t0 < best) {
      best = t0;
      obj = static_cast<int>(i);
    }
  }
  return obj == RayHit::kMissIndex ? -1.0 : best;
}

// Every backend against the exact reference on lidar scans of the real S2 (go2_rescue's
// scenarios/s2.yaml, 297 objects). Embree and the Bullet mesh are exact up to a few
// grazing edge rays; Bullet's GJK on primitives misses some thin walls at close range.
// Cylinders are meshed as the documented prisms (cylinder_segments sides, vertex radius
// 2 r / (1 + cos(pi / n)), facet midpoints at that times cos(pi / n)), so a beam tangent
// to a cylinder within that band may hit or miss it: such a beam is right if it matches
// the reference with either bounding radius (elsewhere both references agree within
// 1.5 mm); the true cylinder of the Bullet primitives lies between the two.
TEST(RayCasterS2, BackendsAgreeWithExactReference) {
  const World w = test::loadS2World();
  LidarModel lidar{LidarConfig()};
  const auto poses = freeSensorPoses(w, 10, 0.45);
  ASSERT_EQ(poses.size(), 10u);
  struct Case {
    RayCasterOptions opt;
    double max_wrong_fraction;
  };
  std::vector<Case> cases(4);
  cases[0].opt.embree_mode = EmbreeRayMode::Packet8;
  cases[0].max_wrong_fraction = 2e-5;
  cases[1].opt.embree_mode = EmbreeRayMode::Stream;
  cases[1].max_wrong_fraction = 2e-5;
  cases[2].opt.backend = RayBackend::Bullet;
  cases[2].max_wrong_fraction = 5e-4;
  cases[3].opt.backend = RayBackend::Bullet;
  cases[3].opt.bullet_triangle_mesh = false;
  cases[3].max_wrong_fraction = 1e-2;
  // Every other kernel ISA this CPU runs (the default is avx2, case 0).
  for (const char* isa : {"native", "sse2", "sse4.2", "avx", "avx512"}) {
    if (!cpuSupportsEmbreeIsa(isa))
      continue;
    Case c;
    c.opt.embree_isa = isa;
    c.max_wrong_fraction = 2e-5;
    cases.push_back(c);
  }
  std::vector<std::unique_ptr<RayCaster>> casters;
  for (const Case& c : cases)
    casters.push_back(makeRayCaster(w, c.opt));
  std::vector<int> wrong(cases.size(), 0);
  int total = 0, hits = 0;
  std::vector<Ray> rays(lidar.beamsPerScan());
  std::vector<RayHit> out;
  for (const auto& T : poses) {
    for (std::size_t i = 0; i < rays.size(); ++i) {
      rays[i].origin_m = T.translation().cast<float>();
      rays[i].direction = T.linear().cast<float>() * lidar.directions()[i];
    }
    const double n_sides = RayCasterOptions().cylinder_segments;
    const double outer = 2.0 / (1.0 + std::cos(M_PI / n_sides)),
                 inner = outer * std::cos(M_PI / n_sides);
    std::vector<double> expected(rays.size()), expected_in(rays.size()), expected_out(rays.size());
    std::vector<int> expected_obj(rays.size());
    for (std::size_t i = 0; i < rays.size(); ++i) {
      expected[i] = exactRange(w, rays[i], 12.0, expected_obj[i]);
      int unused = 0;
      expected_in[i] = exactRange(w, rays[i], 12.0, unused, inner);
      expected_out[i] = exactRange(w, rays[i], 12.0, unused, outer);
      hits += expected[i] >= 0;
    }
    total += static_cast<int>(rays.size());
    for (std::size_t c = 0; c < cases.size(); ++c) {
      casters[c]->cast(rays, 0.f, 12.f, out);
      for (std::size_t i = 0; i < rays.size(); ++i) {
        auto matches = [&](double e) {
          return e < 0 ? !out[i].hit : out[i].hit && std::abs(out[i].range_m - e) < 0.02;
        };
        wrong[c] += !matches(expected_in[i]) && !matches(expected_out[i]);
      }
    }
  }
  EXPECT_GT(hits, total / 2);
  for (std::size_t c = 0; c < cases.size(); ++c) {
    EXPECT_LE(wrong[c], cases[c].max_wrong_fraction * total)
        << casters[c]->name() << ": " << wrong[c] << " of " << total << " beams wrong";
    std::printf("%s: %d of %d beams wrong\n", casters[c]->name().c_str(), wrong[c], total);
  }
}

// castFan (compact SoA hits; Embree: packets straight from the arrays, per-triangle
// normal table) gives the same hits as cast() for every mode, backend and pattern,
// including a partial last packet (5759 beams).
TEST(RayCasterS2, CastFanMatchesCast) {
  const World w = test::loadS2World();
  LidarModel lidar{LidarConfig()};
  const auto poses = freeSensorPoses(w, 4, 0.45);
  ASSERT_EQ(poses.size(), 4u);
  std::vector<RayCasterOptions> opts;
  for (const EmbreeRayMode m : {EmbreeRayMode::Single, EmbreeRayMode::Packet8,
                                EmbreeRayMode::Packet16, EmbreeRayMode::Stream}) {
    RayCasterOptions o;
    o.embree_mode = o.embree_tile_mode = m;
    opts.push_back(o);
  }
  opts.emplace_back();
  opts.back().backend = RayBackend::Bullet;
  const std::size_t n = lidar.beamsPerScan() - 1;
  std::vector<Ray> rays(n);
  std::vector<float> x(n), y(n), z(n), range(n), abs_cos(n);
  std::vector<std::int32_t> object(n);
  std::vector<RayHit> ref;
  int compared = 0, hits = 0;
  for (const RayCasterOptions& o : opts) {
    auto caster = makeRayCaster(w, o);
    for (const RayPattern pattern : {RayPattern::Scan, RayPattern::Tiles}) {
      for (const auto& T : poses) {
        for (std::size_t i = 0; i < n; ++i) {
          rays[i].origin_m = T.translation().cast<float>();
          rays[i].direction = T.linear().cast<float>() * lidar.directions()[i];
          x[i] = rays[i].direction.x();
          y[i] = rays[i].direction.y();
          z[i] = rays[i].direction.z();
        }
        caster->cast(rays, 0.05f, 12.f, ref, pattern);
        RayFan fan;
        fan.origin_m = rays[0].origin_m;
        fan.dir_x = x.data();
        fan.dir_y = y.data();
        fan.dir_z = z.data();
        fan.count = n;
        FanHits out;
        out.range_m = range.data();
        out.object = object.data();
        out.abs_cos = abs_cos.data();
        caster->castFan(fan, 0.05f, 12.f, out, pattern);
        for (std::size_t i = 0; i < n; ++i) {
          const RayHit& h = ref[i];
          ++compared;
          hits += h.hit;
          ASSERT_EQ(object[i], h.hit ? h.object_index : RayHit::kMissIndex)
              << caster->name() << " beam " << i;
          if (h.hit) {
            ASSERT_EQ(range[i], h.range_m) << caster->name() << " beam " << i;
            ASSERT_NEAR(abs_cos[i], std::abs(h.normal.dot(rays[i].direction)), 1e-5f)
                << caster->name() << " beam " << i;
          } else {
            ASSERT_EQ(range[i], std::numeric_limits<float>::infinity());
            ASSERT_EQ(abs_cos[i], 0.f);
          }
        }
      }
    }
  }
  EXPECT_GT(hits, compared / 2);
}

TEST(RayCasterValidation, BadGeometryNamesTheObject) {
  World w = boxRoom();
  w.objects[2].size_m.y() = 0.0;
  for (RayBackend b : {RayBackend::Embree, RayBackend::Bullet}) {
    RayCasterOptions opt;
    opt.backend = b;
    try {
      makeRayCaster(w, opt);
      FAIL() << "expected std::invalid_argument";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("wall_north"), std::string::npos) << e.what();
    }
  }
  w = boxRoom();
  w.objects[0].centre_m.x() = std::nan("");
  EXPECT_THROW(makeRayCaster(w), std::invalid_argument);
}

TEST(RayCasterValidation, OptionsAndParsing) {
  RayCasterOptions opt;
  opt.cylinder_segments = 3;
  EXPECT_THROW(makeRayCaster(boxRoom(), opt), std::invalid_argument);
  EXPECT_EQ(parseRayBackend("bullet", "p"), RayBackend::Bullet);
  EXPECT_EQ(parseEmbreeRayMode("packet16", "p"), EmbreeRayMode::Packet16);
  try {
    parseRayBackend("optix", "ray_backend");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ray_backend"), std::string::npos);
  }
  EXPECT_THROW(parseEmbreeRayMode("packet4", "embree_mode"), std::invalid_argument);
}

// The kernels' ISA is pinned to avx2 by default (other ISAs round some hits differently,
// and a mission diverges from one different hit); a CPU without it falls back to Embree's
// own pick, and says so.
TEST(RayCasterValidation, EmbreeIsaIsPinnedAndChecked) {
  EXPECT_EQ(RayCasterOptions().embree_isa, "avx2");
  EmbreeRayCaster pinned(boxRoom(), RayCasterOptions());
  EXPECT_EQ(pinned.isa(), cpuSupportsEmbreeIsa("avx2") ? "avx2" : "native");
  EXPECT_NE(pinned.name().find("/isa:" + pinned.isa()), std::string::npos) << pinned.name();
  EXPECT_TRUE(cpuSupportsEmbreeIsa("native"));
  EXPECT_FALSE(cpuSupportsEmbreeIsa("avx3"));
  for (const char* isa : {"native", "sse2", "sse4.2", "avx", "avx2", "avx512"})
    EXPECT_NO_THROW(validateEmbreeIsa(isa, "embree_isa")) << isa;
  try {
    validateEmbreeIsa("AVX2", "embree_isa");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'embree_isa' = 'AVX2'"), std::string::npos) << e.what();
  }
  RayCasterOptions bad;
  bad.embree_isa = "neon";
  EXPECT_THROW(makeRayCaster(boxRoom(), bad), std::invalid_argument);
}

}  // namespace
}  // namespace go2_sim_bullet
