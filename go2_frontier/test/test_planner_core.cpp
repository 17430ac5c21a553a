// FrontierPlannerCore on the seeded synthetic building (40 x 30 m, larger than S2's
// 28 x 20 m; not a copy of S2): invariants of a full cycle.
#include <go2_frontier/frontier_planner_core.h>
#include <go2_frontier/situation_aware_scorer.h>
#include <gtest/gtest.h>

#include <cmath>

#include "synthetic_building.h"

using namespace go2_frontier;

namespace {
std::shared_ptr<FrontierScorer> sa() {
  auto s = std::make_shared<SituationAwareScorer>();
  s->initialize("SituationAwareScorer", ScorerParams());
  return s;
}
}  // namespace

TEST(FrontierPlannerCore, FullCycleOnSyntheticBuilding) {
  const SyntheticScene scene = makeSyntheticBuilding(40.0, 30.0, 0.1, 7u, 0.5);
  FrontierPlannerCore core(FrontierPlannerParams{}, sa());
  CycleInput in;
  in.map = &scene.map;
  in.coverage = &scene.coverage;
  in.terrain = &scene.terrain;
  in.cues = scene.cues;
  in.robot_m = scene.robot_m;
  const CycleResult r = core.runCycle(in);
  ASSERT_EQ(r.status, CycleResult::Status::kGoalSelected);
  ASSERT_GE(r.candidates.size(), 3u);
  EXPECT_EQ(r.non_finite_features, 0);
  double best = -1e300;
  for (const FrontierCandidate& c : r.candidates) {
    const FrontierFeatures& f = c.features;
    for (double x : {f.info_gain_norm, f.observation_deficit_norm, f.rescue_relevance_norm,
                     f.terrain_penalty_norm, f.terrain_uncertainty_norm, f.travel_cost_norm}) {
      EXPECT_GE(x, 0.0);
      EXPECT_LE(x, 1.0);
    }
    EXPECT_TRUE(std::isfinite(f.travel_cost_m));
    EXPECT_GE(f.travel_cost_m, (c.cluster.goal_m - scene.robot_m).norm() - 1e-6);
    EXPECT_LT(scene.map[c.cluster.goal_cell], 50);
    EXPECT_GE(scene.map[c.cluster.goal_cell], 0);
    best = std::max(best, c.score);
  }
  const FrontierCandidate& sel = r.candidates[static_cast<size_t>(r.selected)];
  EXPECT_DOUBLE_EQ(sel.score, best);
  ASSERT_GE(r.plan_m.size(), 2u);
  EXPECT_LT((r.plan_m.front() - scene.robot_m).norm(), 0.2);
  EXPECT_LT((r.plan_m.back() - sel.cluster.goal_m).norm(), 1e-9);
  EXPECT_NEAR(r.plan_length_m, sel.features.travel_cost_m, 0.1);

  // Deterministic: a second planner gives the same answer.
  FrontierPlannerCore again(FrontierPlannerParams{}, sa());
  const CycleResult r2 = again.runCycle(in);
  ASSERT_EQ(r2.candidates.size(), r.candidates.size());
  EXPECT_EQ(r2.selected, r.selected);
  for (size_t i = 0; i < r.candidates.size(); ++i) {
    EXPECT_DOUBLE_EQ(r2.candidates[i].score, r.candidates[i].score);
  }
}

TEST(FrontierPlannerCore, FullyExploredMapHasNoFrontier) {
  OccupancyGrid map(50, 50, 0.1, Eigen::Vector2d::Zero(), 100);
  map.fillBox({0.5, 0.5}, {4.5, 4.5}, 0);
  FrontierPlannerCore core(FrontierPlannerParams{}, sa());
  CycleInput in;
  in.map = &map;
  in.robot_m = {2.5, 2.5};
  const CycleResult r = core.runCycle(in);
  EXPECT_EQ(r.status, CycleResult::Status::kNoFrontier);
  EXPECT_EQ(r.selected, -1);
  EXPECT_TRUE(r.candidates.empty());
  std::vector<Eigen::Vector2d> plan;
  double len = 0.0;
  EXPECT_TRUE(core.planTo({1.0, 1.0}, {4.0, 4.0}, plan, len));
  EXPECT_NEAR(len, 3.0 * std::sqrt(2.0), 0.15);
}

TEST(FrontierPlannerCore, RobotInsideAnObstacleIsReported) {
  OccupancyGrid map(50, 50, 0.1, Eigen::Vector2d::Zero(), 100);
  map.fillBox({3.0, 3.0}, {4.5, 4.5}, 0);
  FrontierPlannerCore core(FrontierPlannerParams{}, sa());
  CycleInput in;
  in.map = &map;
  in.robot_m = {1.0, 1.0};
  EXPECT_EQ(core.runCycle(in).status, CycleResult::Status::kRobotBlocked);
  EXPECT_THROW(FrontierPlannerCore(FrontierPlannerParams{}, nullptr), std::invalid_argument);
}

TEST(FrontierPlannerCore, UnknownCellsUnderTheRobotCountAsFree) {
  // A known room with an unknown disk of 0.3 m radius where the robot stands
  // (a lidar blind zone): with the footprint cleared there is no frontier.
  OccupancyGrid map(50, 50, 0.1, Eigen::Vector2d::Zero(), 100);
  map.fillBox({0.5, 0.5}, {4.5, 4.5}, 0);
  for (int i = 0; i < map.size(); ++i) {
    if ((map.cellCenter(i) - Eigen::Vector2d(2.5, 2.5)).norm() <= 0.3) {
      map.data()[i] = OccupancyGrid::kUnknown;
    }
  }
  CycleInput in;
  in.map = &map;
  in.robot_m = {2.5, 2.5};
  FrontierPlannerParams p;
  p.footprint_free_radius_m = 0.4;
  EXPECT_EQ(FrontierPlannerCore(p, sa()).runCycle(in).status, CycleResult::Status::kNoFrontier);
  p.footprint_free_radius_m = 0.0;
  const CycleResult r = FrontierPlannerCore(p, sa()).runCycle(in);
  EXPECT_NE(r.status, CycleResult::Status::kNoFrontier);  // the blind ring is a frontier
  p.footprint_free_radius_m = -1.0;
  EXPECT_THROW(FrontierPlannerCore(p, sa()), std::invalid_argument);
}

TEST(FrontierPlannerCore, IncrementalCycleEqualsFullRebuildOnAMovingRobot) {
  const SyntheticScene scene = makeSyntheticBuilding(40.0, 30.0, 0.1, 21u, 0.4);
  FrontierPlannerParams pf;
  pf.incremental_extraction = false;
  FrontierPlannerParams pi;
  pi.incremental_extraction = true;
  FrontierPlannerCore full(pf, sa());
  FrontierPlannerCore inc(pi, sa());
  OccupancyGrid map = scene.map;
  int reused = 0;
  for (int i = 0; i < 25; ++i) {
    const Eigen::Vector2d robot = scene.robot_m + Eigen::Vector2d(0.5 * i, 0.0);
    revealFrom(scene.truth, robot, 6.0, map);
    CycleInput in;
    in.map = &map;
    in.coverage = &scene.coverage;
    in.terrain = &scene.terrain;
    in.cues = scene.cues;
    in.robot_m = robot;
    in.now_s = i;
    const CycleResult a = full.runCycle(in);
    const CycleResult b = inc.runCycle(in);
    ASSERT_EQ(a.candidates.size(), b.candidates.size()) << "cycle " << i;
    EXPECT_EQ(a.selected, b.selected);
    for (size_t k = 0; k < a.candidates.size(); ++k) {
      EXPECT_EQ(a.candidates[k].cluster.cells, b.candidates[k].cluster.cells);
      EXPECT_EQ(a.candidates[k].cluster.goal_cell, b.candidates[k].cluster.goal_cell);
      EXPECT_DOUBLE_EQ(a.candidates[k].features.info_gain_cells,
                       b.candidates[k].features.info_gain_cells)
          << "cycle " << i << " candidate " << k;
      EXPECT_DOUBLE_EQ(a.candidates[k].score, b.candidates[k].score);
    }
    reused += b.info_gain_reused;
    EXPECT_EQ(a.info_gain_reused, 0);
  }
  EXPECT_GT(reused, 50);  // the cache is actually used
}
