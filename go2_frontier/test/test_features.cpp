// FeatureComputer (I, O, R, T, U) and FeatureNormalizer on grids with known values.
#include <go2_frontier/feature_computer.h>
#include <go2_frontier/feature_normalizer.h>
#include <go2_frontier/grid_planner.h>
#include <gtest/gtest.h>

#include <cmath>

using go2_frontier::FeatureComputer;
using go2_frontier::FeatureComputerParams;
using go2_frontier::FeatureNormalizer;
using go2_frontier::FrontierFeatures;
using go2_frontier::NormalizerParams;
using go2_frontier::OccupancyGrid;
using go2_frontier::VictimCuePoint;

namespace {
FeatureComputerParams params() {
  FeatureComputerParams p;
  p.sensor_range_m = 2.0;
  return p;
}
}  // namespace

TEST(InformationGain, ZeroWhenEverythingInRangeIsKnown) {
  OccupancyGrid map(100, 100, 0.1, Eigen::Vector2d::Zero(), 0);
  FeatureComputer fc(params());
  EXPECT_DOUBLE_EQ(fc.informationGain(map, {5.0, 5.0}), 0.0);
}

TEST(InformationGain, HalfPlaneOfUnknownGivesHalfTheDisk) {
  OccupancyGrid map(100, 100, 0.1, Eigen::Vector2d::Zero(), OccupancyGrid::kUnknown);
  map.fillBox({0.0, 0.0}, {5.0, 10.0}, 0);  // known left half
  FeatureComputer fc(params());
  const double expected = 0.5 * M_PI * 2.0 * 2.0 / (0.1 * 0.1);  // ~628 cells
  EXPECT_NEAR(fc.informationGain(map, {4.95, 5.0}), expected, 0.1 * expected);
}

TEST(InformationGain, WallBlocksTheRays) {
  OccupancyGrid map(100, 100, 0.1, Eigen::Vector2d::Zero(), OccupancyGrid::kUnknown);
  map.fillBox({0.0, 0.0}, {5.0, 10.0}, 0);
  map.fillBox({5.0, 0.0}, {5.2, 10.0}, 100);  // known wall between the goal and the unknown
  FeatureComputer fc(params());
  EXPECT_DOUBLE_EQ(fc.informationGain(map, {4.5, 5.0}), 0.0);
}

TEST(InformationGain, OutsideTheGridCountsAsUnknownArea) {
  OccupancyGrid map(50, 100, 0.1, Eigen::Vector2d::Zero(), 0);  // known, ends at x = 5 m
  FeatureComputer fc(params());
  const double expected = 0.5 * M_PI * 2.0 * 2.0 / (0.1 * 0.1);
  EXPECT_NEAR(fc.informationGain(map, {4.95, 5.0}), expected, 0.1 * expected);
}

TEST(ObservationDeficit, AreaNotSeenByTheCamera) {
  OccupancyGrid cov(100, 100, 0.1, Eigen::Vector2d::Zero(), 100);
  FeatureComputerParams p = params();
  p.observation_radius_m = 2.0;
  FeatureComputer fc(p);
  EXPECT_NEAR(fc.observationDeficit(cov, {5.0, 5.0}), M_PI * 4.0, 0.05 * M_PI * 4.0);
  std::fill(cov.data().begin(), cov.data().end(), 0);
  EXPECT_DOUBLE_EQ(fc.observationDeficit(cov, {5.0, 5.0}), 0.0);
  std::fill(cov.data().begin(), cov.data().end(), OccupancyGrid::kUnknown);
  EXPECT_DOUBLE_EQ(fc.observationDeficit(cov, {5.0, 5.0}), 0.0);
  std::fill(cov.data().begin(), cov.data().end(), 50);  // half seen
  EXPECT_NEAR(fc.observationDeficit(cov, {5.0, 5.0}), 0.5 * M_PI * 4.0, 0.05 * M_PI * 4.0);
}

TEST(RescueRelevance, GaussianKernelWeightedByConfidence) {
  FeatureComputerParams p = params();
  p.sigma_r_m = 2.0;
  FeatureComputer fc(p);
  std::vector<VictimCuePoint> cues{{Eigen::Vector2d(1.0, 1.0), 0.8}};
  EXPECT_NEAR(fc.rescueRelevance(cues, {1.0, 1.0}), 0.8, 1e-12);
  EXPECT_NEAR(fc.rescueRelevance(cues, {3.0, 1.0}), 0.8 * std::exp(-0.5), 1e-12);
  cues.push_back({Eigen::Vector2d(std::nan(""), 0.0), 1.0});  // skipped
  cues.push_back({Eigen::Vector2d(1.0, 1.0), 7.0});           // clamped to 1
  EXPECT_NEAR(fc.rescueRelevance(cues, {1.0, 1.0}), 1.8, 1e-12);
  EXPECT_DOUBLE_EQ(fc.rescueRelevance({}, {1.0, 1.0}), 0.0);
}

TEST(TerrainCost, MeanDifficultyUncertaintyAndClearanceAlongThePath) {
  OccupancyGrid map(100, 20, 0.1, Eigen::Vector2d::Zero(), 0);
  go2_frontier::GridPlanner planner(go2_frontier::GridPlannerParams{});
  planner.setMap(map);
  std::vector<int> path;
  for (int x = 10; x <= 90; ++x) {
    path.push_back(map.index(x, 10));
  }
  OccupancyGrid terrain(100, 20, 0.1, Eigen::Vector2d::Zero(), 0);
  terrain.fillBox({0.0, 0.0}, {5.0, 2.0}, 90);  // rubble on the first half of the path
  FeatureComputer fc(params());                 // no obstacle: clearance term 0
  auto t = fc.terrainCost(map, &terrain, planner.distanceField(), path);
  EXPECT_NEAR(t.penalty, 0.9 * 40.0 / 80.0, 0.02);
  EXPECT_NEAR(t.max_difficulty, 0.9, 1e-9);
  EXPECT_DOUBLE_EQ(t.uncertainty, 0.0);
  std::fill(terrain.data().begin(), terrain.data().end(), OccupancyGrid::kUnknown);
  t = fc.terrainCost(map, &terrain, planner.distanceField(), path);
  EXPECT_NEAR(t.uncertainty, 1.0, 1e-9);
  EXPECT_NEAR(t.penalty, 0.5, 1e-9);  // unknown_terrain_difficulty
  EXPECT_DOUBLE_EQ(t.max_difficulty, 0.0);
  // Along a wall: clearance below robot_radius + margin is penalised.
  map.fillBox({0.0, 1.4}, {10.0, 1.5}, 100);  // wall 0.4 m above the path
  planner.setMap(map);
  t = fc.terrainCost(map, nullptr, planner.distanceField(), path);
  EXPECT_GT(t.penalty, 0.2);  // slack 0.1 of margin 0.3 -> 0.5 * (1 - 1/3)
  EXPECT_LT(t.penalty, 0.45);
}

TEST(FeatureNormalizer, RatioToTheLargestWithReferenceFloor) {
  std::vector<FrontierFeatures> f(2);
  f[0].info_gain_cells = 100;
  f[1].info_gain_cells = 50;
  f[0].travel_cost_m = 10.0;
  f[1].travel_cost_m = 10.1;
  f[0].rescue_relevance = 0.1;  // weak cue stays weak
  FeatureNormalizer().normalize(f);
  EXPECT_DOUBLE_EQ(f[0].info_gain_norm, 1.0);
  EXPECT_DOUBLE_EQ(f[1].info_gain_norm, 0.5);
  EXPECT_NEAR(f[0].travel_cost_norm, 10.0 / 10.1, 1e-12);  // not stretched to 0 vs 1
  EXPECT_DOUBLE_EQ(f[1].travel_cost_norm, 1.0);
  EXPECT_DOUBLE_EQ(f[0].rescue_relevance_norm, 0.1);
  EXPECT_DOUBLE_EQ(f[1].rescue_relevance_norm, 0.0);
}

TEST(FeatureNormalizer, OneCandidate) {
  std::vector<FrontierFeatures> f(1);
  f[0].info_gain_cells = 300;
  f[0].travel_cost_m = 0.5;  // below the 1 m reference
  f[0].terrain_penalty = 0.2;
  FeatureNormalizer().normalize(f);
  EXPECT_DOUBLE_EQ(f[0].info_gain_norm, 1.0);
  EXPECT_DOUBLE_EQ(f[0].travel_cost_norm, 0.5);
  EXPECT_DOUBLE_EQ(f[0].terrain_penalty_norm, 0.2);
  EXPECT_DOUBLE_EQ(f[0].rescue_relevance_norm, 0.0);
}

TEST(FeatureNormalizer, EqualValuesAndZerosAndBadValues) {
  std::vector<FrontierFeatures> f(3);
  for (auto& x : f) {
    x.info_gain_cells = 42;
    x.travel_cost_m = 0.0;
  }
  f[2].observation_deficit_m2 = std::nan("");
  f[1].observation_deficit_m2 = -3.0;
  const int bad = FeatureNormalizer().normalize(f);
  EXPECT_EQ(bad, 2);
  for (const auto& x : f) {
    EXPECT_DOUBLE_EQ(x.info_gain_norm, 1.0);
    EXPECT_DOUBLE_EQ(x.travel_cost_norm, 0.0);
    EXPECT_DOUBLE_EQ(x.observation_deficit_norm, 0.0);
    EXPECT_TRUE(std::isfinite(x.observation_deficit_m2));
  }
  std::vector<FrontierFeatures> none;
  EXPECT_EQ(FeatureNormalizer().normalize(none), 0);
  NormalizerParams p;
  p.travel_cost_ref_m = 0.0;
  EXPECT_THROW(FeatureNormalizer{p}, std::invalid_argument);
}
