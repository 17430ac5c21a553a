// Terrain difficulty from a synthetic step and a ramp fed as voxel changes.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "go2_mapping/map_projection.h"
#include "go2_mapping/terrain_layer.h"

using go2_mapping::MapProjection;
using go2_mapping::TerrainLayer;
using go2_mapping::VoxelChange;
using go2_mapping::VoxelClass;

namespace {

constexpr double kRes = 0.1;
int key(double m) {
  return int(std::floor(m / kRes)) + 32768;
}

// Ground of height h(x) (metres, multiple of 0.1) over [-2, 2] x [-2, 2]:
// the occupied voxel whose top is h, free voxels above it up to 1.5 m.
template <typename F>
std::vector<VoxelChange> groundVoxels(F height) {
  std::vector<VoxelChange> out;
  for (double x = -1.95; x < 2.0; x += kRes) {
    for (double y = -1.95; y < 2.0; y += kRes) {
      const double h = height(x);
      const int top = key(h - 0.5 * kRes);
      out.push_back(
          {octomap::OcTreeKey(key(x), key(y), top), VoxelClass::kUnknown, VoxelClass::kOccupied});
      for (int z = top + 1; z <= key(1.5); ++z) {
        out.push_back(
            {octomap::OcTreeKey(key(x), key(y), z), VoxelClass::kUnknown, VoxelClass::kFree});
      }
    }
  }
  return out;
}

}  // namespace

TEST(Terrain, StepRaisesDifficultyAtTheEdgeOnly) {
  // Floor at 0 for x < 0, a 0.2 m step (below the 0.2 m obstacle band) for x >= 0.
  MapProjection p(kRes, 0.25, 1.0, -0.3, 0.6);
  go2_mapping::ProjectionUpdate u;
  p.apply(groundVoxels([](double x) { return x < 0 ? 0.0 : 0.2; }), &u);
  go2_mapping::TerrainConfig cfg;
  TerrainLayer t(cfg);
  t.update(p, u.terrain_changed);
  // Far from the edge: flat.
  EXPECT_EQ(t.value(key(-1.05), key(0.05)), 0);
  EXPECT_EQ(t.value(key(1.05), key(0.05)), 0);
  // At the edge: step 0.2 m -> (0.2 - 0.1) / (0.3 - 0.1) = 50, slope of the fit may add more.
  const go2_mapping::TerrainTerms edge = t.terms(p, key(-0.05), key(0.05));
  EXPECT_NEAR(edge.step_m, 0.2, 1e-9);
  EXPECT_GE(t.value(key(-0.05), key(0.05)), 50);
  EXPECT_GE(t.value(key(0.05), key(0.05)), 50);
  EXPECT_EQ(t.value(key(5.05), key(0.05)), -1);  // never mapped
}

TEST(Terrain, HighStepIsUntraversable) {
  MapProjection p(kRes, 0.5, 1.0, -0.3, 0.6);
  go2_mapping::ProjectionUpdate u;
  p.apply(groundVoxels([](double x) { return x < 0 ? 0.0 : 0.4; }), &u);
  TerrainLayer t{go2_mapping::TerrainConfig()};
  t.update(p, u.terrain_changed);
  EXPECT_EQ(t.value(key(-0.05), key(0.05)), 100);
  EXPECT_EQ(t.value(key(-1.05), key(0.05)), 0);
}

TEST(Terrain, RampSlopeIsMeasured) {
  // A 20 degree ramp, quantised to 0.1 m voxels.
  const double slope = std::tan(20.0 * M_PI / 180.0);
  MapProjection p(kRes, 1.5, 2.0, -0.3, 1.4);
  go2_mapping::ProjectionUpdate u;
  p.apply(groundVoxels([&](double x) { return std::floor((x + 2.0) * slope / kRes) * kRes; }), &u);
  TerrainLayer t{go2_mapping::TerrainConfig()};
  t.update(p, u.terrain_changed);
  const go2_mapping::TerrainTerms c = t.terms(p, key(0.05), key(0.05));
  EXPECT_NEAR(c.slope_deg, 20.0, 4.0);
  EXPECT_LE(c.step_m, 0.1 + 1e-9);
  // Difficulty from slope: (20 - 10) / (30 - 10) = 50 (+- the quantisation).
  EXPECT_NEAR(t.value(key(0.05), key(0.05)), 50, 20);
}
