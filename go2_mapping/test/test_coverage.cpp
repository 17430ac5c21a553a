// Camera coverage from a synthetic frustum: a camera at (0, 0, 0.5) looking
// along +x at a wall x = 3 m (every pixel z-depth 3 m).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "go2_mapping/camera_coverage.h"

using go2_mapping::CameraCoverage;
using go2_mapping::CoverageConfig;
using go2_mapping::PinholeIntrinsics;

namespace {

// Optical frame (z forward, x right, y down) looking along map +x.
Eigen::Isometry3d cameraLookingAlongX() {
  Eigen::Matrix3d r;
  r << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = r;
  t.translation() = Eigen::Vector3d(0.0, 0.0, 0.5);
  return t;
}

PinholeIntrinsics intrinsics() {
  PinholeIntrinsics k;
  k.width = 64;
  k.height = 48;
  k.fx = k.fy = 40.0;  // horizontal half angle atan(32/40) = 38.7 deg
  k.cx = 32.0;
  k.cy = 24.0;
  return k;
}

int key(const CameraCoverage& c, double m) {
  return c.cellKey(m);
}

}  // namespace

TEST(CameraCoverage, FrustumCellsCountedOncePerFrame) {
  CoverageConfig cfg;
  cfg.max_range_m = 4.0;
  cfg.saturation_count = 4;
  cfg.pixel_stride = 1;
  CameraCoverage cov(cfg, 0.1);
  const PinholeIntrinsics k = intrinsics();
  std::vector<float> depth(size_t(k.width) * size_t(k.height), 3.0f);
  cov.integrate(depth.data(), k.width, k, cameraLookingAlongX());
  // Inside the frustum (|y| < 0.8 x) and before the wall: seen once.
  EXPECT_EQ(cov.count(key(cov, 1.05), key(cov, 0.05)), 1);
  EXPECT_EQ(cov.count(key(cov, 2.55), key(cov, 1.55)), 1);
  EXPECT_EQ(cov.count(key(cov, 2.95), key(cov, -2.05)), 1);
  // Outside the frustum, behind the camera and behind the wall: never.
  EXPECT_EQ(cov.count(key(cov, 1.05), key(cov, 1.55)), 0);
  EXPECT_EQ(cov.count(key(cov, -0.55), key(cov, 0.05)), 0);
  EXPECT_EQ(cov.count(key(cov, 3.25), key(cov, 0.05)), 0);
  for (int f = 1; f < 4; ++f)
    cov.integrate(depth.data(), k.width, k, cameraLookingAlongX());
  EXPECT_EQ(cov.count(key(cov, 1.05), key(cov, 0.05)), 4);
  EXPECT_EQ(cov.value(key(cov, 1.05), key(cov, 0.05), 0), 0);     // seen enough
  EXPECT_EQ(cov.value(key(cov, 1.05), key(cov, 1.55), 0), 100);   // mapped, never seen
  EXPECT_EQ(cov.value(key(cov, -5.05), key(cov, 0.05), -1), -1);  // unknown
  EXPECT_EQ(cov.stats().frames, 4u);
}

TEST(CameraCoverage, RecognitionRangeLimitsCounting) {
  CoverageConfig cfg;
  cfg.max_range_m = 2.0;
  cfg.saturation_count = 2;
  cfg.pixel_stride = 1;
  CameraCoverage cov(cfg, 0.1);
  const PinholeIntrinsics k = intrinsics();
  std::vector<float> depth(size_t(k.width) * size_t(k.height), 3.0f);
  cov.integrate(depth.data(), k.width, k, cameraLookingAlongX());
  EXPECT_EQ(cov.count(key(cov, 1.55), key(cov, 0.05)), 1);
  EXPECT_EQ(cov.count(key(cov, 2.55), key(cov, 0.05)), 0);  // beyond 2 m
  EXPECT_EQ(cov.value(key(cov, 1.55), key(cov, 0.05), 0), 50);
}

TEST(CameraCoverage, InvalidPixelsSkippedAndCounted) {
  CoverageConfig cfg;
  cfg.pixel_stride = 1;
  CameraCoverage cov(cfg, 0.1);
  const PinholeIntrinsics k = intrinsics();
  std::vector<float> depth(size_t(k.width) * size_t(k.height),
                           std::numeric_limits<float>::quiet_NaN());
  depth[0] = 0.0f;
  const auto box = cov.integrate(depth.data(), k.width, k, cameraLookingAlongX());
  EXPECT_TRUE(box.empty());
  EXPECT_EQ(cov.stats().invalid_pixels, uint64_t(k.width) * uint64_t(k.height));
  EXPECT_EQ(cov.stats().rays, 0u);
}
