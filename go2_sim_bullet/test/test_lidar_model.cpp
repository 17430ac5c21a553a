// Lidar model: beam pattern, analytic ranges in a box room, miss convention,
// noise statistics, determinism and parameter validation.
#include <go2_sim_bullet/lidar_model.h>
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>

#include "sensor_test_worlds.h"

namespace go2_sim_bullet {
namespace {

constexpr double kHalfX = 5.0, kHalfY = 4.0, kWallH = 2.5;

Eigen::Isometry3d sensorPose() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0.7, -0.3, 1.2);
  T.linear() = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).matrix();
  return T;
}

// Expected range of a map-frame ray in the box room: walls, ground, or a miss
// (-1) over the walls. `ambiguous` is set near the wall top edge and corners.
double expectedRange(const Eigen::Vector3d& o, const Eigen::Vector3d& d, bool& ambiguous) {
  const double tx =
      std::abs(d.x()) < 1e-12 ? 1e9 : ((d.x() > 0 ? kHalfX : -kHalfX) - o.x()) / d.x();
  const double ty =
      std::abs(d.y()) < 1e-12 ? 1e9 : ((d.y() > 0 ? kHalfY : -kHalfY) - o.y()) / d.y();
  const double tw = std::min(tx, ty);
  const double zw = o.z() + tw * d.z();
  ambiguous = std::abs(zw - kWallH) < 0.02 || std::abs(tx - ty) < 0.02;
  if (d.z() < 0) {
    const double tg = -o.z() / d.z();
    if (tg < tw)
      return tg;
  }
  return zw <= kWallH ? tw : -1.0;
}

TEST(LidarModel, DefaultPatternIs16RingsBy360) {
  LidarModel lidar{LidarConfig()};
  EXPECT_EQ(lidar.beamsPerScan(), 16u * 360u);
  EXPECT_EQ(lidar.ringCount(), 16);
  std::set<int> rings(lidar.rings().begin(), lidar.rings().end());
  EXPECT_EQ(rings.size(), 16u);
  for (std::size_t i = 0; i < lidar.beamsPerScan(); ++i) {
    const double el = std::asin(lidar.directions()[i].z()) * 180 / M_PI;
    EXPECT_NEAR(el, -15.0 + 2.0 * lidar.rings()[i], 1e-4);
    EXPECT_NEAR(lidar.directions()[i].norm(), 1.f, 1e-6);
  }
}

TEST(LidarModel, RangesMatchTheBoxRoomWithoutNoise) {
  const World w = test::boxRoom();
  auto caster = makeRayCaster(w);
  LidarConfig cfg;
  cfg.range_noise_stddev_m = 0.0;
  LidarModel lidar(cfg);
  LidarScan scan;
  const Eigen::Isometry3d T = sensorPose();
  lidar.scan(*caster, T, scan);
  ASSERT_EQ(scan.points.size(), lidar.beamsPerScan());  // nothing nearer than 5 cm
  EXPECT_EQ(scan.hits + scan.misses, scan.points.size());
  EXPECT_GT(scan.misses, 100u);  // upper rings pass over the 2.5 m walls
  EXPECT_GT(scan.hits, 3000u);
  int checked = 0;
  for (std::size_t i = 0; i < scan.points.size(); ++i) {
    const LidarPoint& p = scan.points[i];
    const Eigen::Vector3d ps(p.x, p.y, p.z);
    const Eigen::Vector3d d = T.linear() * lidar.directions()[i].cast<double>();
    bool ambiguous = false;
    const double expected = expectedRange(T.translation(), d, ambiguous);
    if (ambiguous)
      continue;
    ++checked;
    EXPECT_EQ(p.ring, lidar.rings()[i]);
    if (expected < 0) {
      EXPECT_EQ(p.intensity, 0.f) << "beam " << i;
      EXPECT_NEAR(ps.norm(), 13.0, 1e-4) << "beam " << i;  // max_range + 1 m
    } else {
      EXPECT_GT(p.intensity, 0.f) << "beam " << i;
      EXPECT_NEAR(ps.norm(), expected, 1e-3) << "beam " << i;
    }
  }
  EXPECT_GT(checked, 5000);
}

TEST(LidarModel, MissesBeyondMaxRangeAndTooCloseDropped) {
  const World w = test::boxRoom();
  auto caster = makeRayCaster(w);
  LidarConfig cfg;
  cfg.max_range_m = 3.0;
  cfg.miss_range_offset_m = 0.5;
  LidarModel lidar(cfg);
  LidarScan scan;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(4.97, 0, 1.0);  // 3 cm from the east wall
  lidar.scan(*caster, T, scan);
  EXPECT_GT(scan.too_close, 0u);
  EXPECT_EQ(scan.points.size() + scan.too_close, lidar.beamsPerScan());
  for (const LidarPoint& p : scan.points) {
    const float r = std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
    if (p.intensity == 0.f) {
      EXPECT_NEAR(r, 3.5f, 1e-4);
    } else {
      EXPECT_LE(r, 3.0f + 1e-5f);
      EXPECT_GE(r, 0.05f - 1e-6f);
    }
  }
}

TEST(LidarModel, NoiseIsSeededAndHasTheConfiguredSpread) {
  const World w = test::boxRoom();
  auto caster = makeRayCaster(w);
  LidarConfig cfg;
  cfg.range_noise_stddev_m = 0.0;
  LidarModel exact(cfg);
  cfg.range_noise_stddev_m = 0.01;
  cfg.seed = 42;
  LidarModel a(cfg), b(cfg);
  cfg.seed = 43;
  LidarModel c(cfg);
  LidarScan s0, s1, s2, s3;
  exact.scan(*caster, sensorPose(), s0);
  a.scan(*caster, sensorPose(), s1);
  b.scan(*caster, sensorPose(), s2);
  c.scan(*caster, sensorPose(), s3);
  ASSERT_EQ(s1.points.size(), s0.points.size());
  double sum = 0, sum2 = 0;
  int n = 0;
  bool differs = false;
  for (std::size_t i = 0; i < s0.points.size(); ++i) {
    EXPECT_EQ(s1.points[i].x, s2.points[i].x);
    EXPECT_EQ(s1.points[i].z, s2.points[i].z);
    differs = differs || s1.points[i].x != s3.points[i].x;
    if (s0.points[i].intensity == 0.f)
      continue;
    const auto r = [](const LidarPoint& p) { return std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z); };
    const double e = r(s1.points[i]) - r(s0.points[i]);
    sum += e;
    sum2 += e * e;
    ++n;
  }
  EXPECT_TRUE(differs);
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.001);
  EXPECT_NEAR(sd, 0.01, 0.001);
  // The next scan of the same model draws new noise.
  LidarScan s4;
  a.scan(*caster, sensorPose(), s4);
  EXPECT_NE(s4.points[0].x, s1.points[0].x);
}

TEST(LidarModel, HemisphericalPatternCoversTheBandAndMoves) {
  LidarConfig cfg;
  cfg.pattern = LidarPattern::Hemispherical;
  cfg.hemi_points_per_scan = 1500;
  LidarModel lidar(cfg), twin(cfg);
  EXPECT_EQ(lidar.beamsPerScan(), 1500u);
  EXPECT_EQ(lidar.ringCount(), 18);
  std::set<int> rings;
  for (std::size_t i = 0; i < lidar.beamsPerScan(); ++i) {
    EXPECT_GE(lidar.directions()[i].z(), 0.f);
    EXPECT_LT(lidar.rings()[i], 18);
    rings.insert(lidar.rings()[i]);
  }
  EXPECT_EQ(rings.size(), 18u);
  const World w = test::boxRoom();
  auto caster = makeRayCaster(w);
  LidarScan s1, s2, t1;
  lidar.scan(*caster, sensorPose(), s1);
  twin.scan(*caster, sensorPose(), t1);
  lidar.scan(*caster, sensorPose(), s2);
  ASSERT_EQ(s1.points.size(), t1.points.size());
  EXPECT_EQ(s1.points[7].x, t1.points[7].x);  // deterministic
  EXPECT_NE(s1.points[7].x, s2.points[7].x);  // non-repetitive
  EXPECT_GT(s1.misses, 100u);                 // no ceiling
}

TEST(LidarModel, ValidationNamesTheParameter) {
  auto expectThrowNaming = [](LidarConfig cfg, const std::string& name) {
    try {
      LidarModel lidar(cfg);
      ADD_FAILURE() << "no exception for " << name;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("'" + name + "'"), std::string::npos) << e.what();
    }
  };
  LidarConfig c;
  c.rings = 0;
  expectThrowNaming(c, "lidar/rings");
  c = LidarConfig();
  c.max_range_m = std::nan("");
  expectThrowNaming(c, "lidar/max_range_m");
  c = LidarConfig();
  c.min_range_m = 20;
  expectThrowNaming(c, "lidar/min_range_m");
  c = LidarConfig();
  c.range_noise_stddev_m = -0.1;
  expectThrowNaming(c, "lidar/range_noise_stddev_m");
  c = LidarConfig();
  c.min_elevation_deg = 20;
  expectThrowNaming(c, "lidar/min_elevation_deg");
  c = LidarConfig();
  c.pattern = LidarPattern::Hemispherical;
  c.hemi_points_per_scan = 0;
  expectThrowNaming(c, "lidar/hemi_points_per_scan");
  EXPECT_EQ(parseLidarPattern("hemispherical", "p"), LidarPattern::Hemispherical);
  EXPECT_THROW(parseLidarPattern("spiral", "lidar/pattern"), std::invalid_argument);
}

}  // namespace
}  // namespace go2_sim_bullet
