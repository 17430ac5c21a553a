// Each scorer on a synthetic scene where its right answer is known, run
// through the full planning cycle (FrontierPlannerCore).
#include <go2_frontier/frontier_planner_core.h>
#include <go2_frontier/information_gain_scorer.h>
#include <go2_frontier/nearest_frontier_scorer.h>
#include <go2_frontier/risk_aware_scorer.h>
#include <go2_frontier/situation_aware_scorer.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>

#include "test_scenes.h"

using namespace go2_frontier;

namespace {

template <typename S>
std::shared_ptr<S> make(const std::string& name, const ScorerParams& params = ScorerParams()) {
  auto s = std::make_shared<S>();
  s->initialize(name, params);
  return s;
}

FrontierPlannerParams testParams() {
  FrontierPlannerParams p;
  p.planner.robot_radius_m = 0.2;
  p.extractor.outside_is_unknown = false;
  return p;
}

// Runs one cycle and returns the selected candidate.
FrontierCandidate choose(std::shared_ptr<const FrontierScorer> scorer, const OccupancyGrid& map,
                         const Eigen::Vector2d& robot, const OccupancyGrid* terrain = nullptr,
                         std::vector<VictimCuePoint> cues = {}) {
  FrontierPlannerCore core(testParams(), scorer);
  CycleInput in;
  in.map = &map;
  in.terrain = terrain;
  in.cues = std::move(cues);
  in.robot_m = robot;
  const CycleResult r = core.runCycle(in);
  EXPECT_EQ(r.status, CycleResult::Status::kGoalSelected);
  EXPECT_GE(r.selected, 0);
  if (r.selected < 0) {
    return FrontierCandidate{};
  }
  return r.candidates[static_cast<size_t>(r.selected)];
}

}  // namespace

TEST(NearestFrontierScorer, NearestByPathNotStraightLine) {
  const OccupancyGrid map = go2_frontier_test::behindWallMap();
  const Eigen::Vector2d robot(2.0, 5.0);
  FrontierPlannerCore core(testParams(), make<NearestFrontierScorer>("NearestFrontierScorer"));
  CycleInput in;
  in.map = &map;
  in.robot_m = robot;
  const CycleResult r = core.runCycle(in);
  ASSERT_EQ(r.status, CycleResult::Status::kGoalSelected);
  // The straight-line nearest frontier is behind the wall (A, x ~ 6).
  size_t straight = 0;
  for (size_t i = 0; i < r.candidates.size(); ++i) {
    if ((r.candidates[i].cluster.goal_m - robot).norm() <
        (r.candidates[straight].cluster.goal_m - robot).norm()) {
      straight = i;
    }
  }
  EXPECT_GT(r.candidates[straight].cluster.goal_m.x(), 5.5);
  EXPECT_GT(r.candidates[straight].features.travel_cost_m, 9.0);
  // The chosen one is B, in the south wall gap, shortest by path.
  const FrontierCandidate& sel = r.candidates[static_cast<size_t>(r.selected)];
  EXPECT_NEAR(sel.cluster.goal_m.y(), 0.05, 0.11);
  EXPECT_NEAR(sel.cluster.goal_m.x(), 2.0, 0.2);
  EXPECT_NEAR(sel.features.travel_cost_m, 4.95, 0.2);
  EXPECT_NEAR(r.plan_length_m, sel.features.travel_cost_m, 0.1);
}

TEST(InformationGainScorer, PrefersTheLargestGainAtEqualCost) {
  OccupancyGrid map = go2_frontier_test::corridorMap();
  map.fillBox({12.0, 0.0}, {12.2, 8.0}, 100);  // only a 1 m unknown pocket east of the corridor
  const FrontierCandidate sel =
      choose(make<InformationGainScorer>("InformationGainScorer"), map, {8.0, 4.0});
  EXPECT_LT(sel.cluster.goal_m.x(), 6.0);  // the west end, facing the big unknown area
}

TEST(InformationGainScorer, GainPerCostTradesDistance) {
  // Same scene; a robot right next to the east end now prefers it: the small
  // gain is cheap (score is gain per metre).
  OccupancyGrid map = go2_frontier_test::corridorMap();
  map.fillBox({12.0, 0.0}, {12.2, 8.0}, 100);
  FrontierPlannerCore core(testParams(), make<InformationGainScorer>("InformationGainScorer"));
  CycleInput in;
  in.map = &map;
  in.robot_m = {10.3, 4.0};
  const CycleResult r = core.runCycle(in);
  ASSERT_EQ(r.status, CycleResult::Status::kGoalSelected);
  ASSERT_EQ(r.candidates.size(), 2u);
  // Sanity: the west end has the larger raw gain, so the ratio is what decides.
  EXPECT_GT(
      std::max(r.candidates[0].features.info_gain_cells, r.candidates[1].features.info_gain_cells),
      2.0 * std::min(r.candidates[0].features.info_gain_cells,
                     r.candidates[1].features.info_gain_cells));
  const FrontierCandidate& sel = r.candidates[static_cast<size_t>(r.selected)];
  EXPECT_GT(sel.cluster.goal_m.x(), 10.0);
}

TEST(RiskAwareScorer, AvoidsTheRubble) {
  const OccupancyGrid map = go2_frontier_test::corridorMap();
  const OccupancyGrid terrain = go2_frontier_test::corridorTerrain(90);
  const Eigen::Vector2d robot(7.5, 4.0);  // the west end (over rubble) is nearer
  const FrontierCandidate nearest =
      choose(make<NearestFrontierScorer>("NearestFrontierScorer"), map, robot, &terrain);
  EXPECT_LT(nearest.cluster.goal_m.x(), 6.0);  // sanity: the rubble side is the nearest
  const FrontierCandidate risk =
      choose(make<RiskAwareScorer>("RiskAwareScorer"), map, robot, &terrain);
  EXPECT_GT(risk.cluster.goal_m.x(), 10.0);
  EXPECT_LT(risk.features.terrain_max, 0.2);
}

TEST(RiskAwareScorer, AvoidsUnknownTerrain) {
  const OccupancyGrid map = go2_frontier_test::corridorMap();
  OccupancyGrid terrain = go2_frontier_test::corridorTerrain(0);
  terrain.fillBox({5.0, 3.0}, {7.0, 5.0}, OccupancyGrid::kUnknown);
  const FrontierCandidate risk =
      choose(make<RiskAwareScorer>("RiskAwareScorer"), map, {7.5, 4.0}, &terrain);
  EXPECT_GT(risk.cluster.goal_m.x(), 10.0);
}

TEST(SituationAwareScorer, FollowsAStrongVictimCue) {
  const OccupancyGrid map = go2_frontier_test::corridorMap();
  const Eigen::Vector2d robot(7.5, 4.0);
  auto sa = make<SituationAwareScorer>("SituationAwareScorer");
  const FrontierCandidate no_cue = choose(sa, map, robot);
  EXPECT_LT(no_cue.cluster.goal_m.x(), 6.0);  // without a cue: the nearer west end
  const FrontierCandidate cue =
      choose(sa, map, robot, nullptr, {{Eigen::Vector2d(12.0, 4.0), 0.9}});
  EXPECT_GT(cue.cluster.goal_m.x(), 10.0);
  EXPECT_GT(cue.features.rescue_relevance_norm, 0.5);
  // A weak cue does not pull it across the corridor.
  const FrontierCandidate weak =
      choose(sa, map, robot, nullptr, {{Eigen::Vector2d(12.0, 4.0), 0.05}});
  EXPECT_LT(weak.cluster.goal_m.x(), 6.0);
}

TEST(SituationAwareScorer, JIsTheWeightedSumOfNormalisedTerms) {
  ScorerParams p("SituationAwareScorer");
  p.set("w_info", 1.0);
  p.set("w_observation", 2.0);
  p.set("w_rescue", 3.0);
  p.set("w_terrain", 4.0);
  p.set("w_distance", 5.0);
  auto sa = make<SituationAwareScorer>("SituationAwareScorer", p);
  FrontierFeatures f;
  f.info_gain_norm = 0.5;
  f.observation_deficit_norm = 0.25;
  f.rescue_relevance_norm = 0.1;
  f.terrain_penalty_norm = 0.2;
  f.travel_cost_norm = 0.4;
  EXPECT_NEAR(sa->score(f, ScoringContext{}), 0.5 + 0.5 + 0.3 - 0.8 - 2.0, 1e-12);
  EXPECT_TRUE(p.unusedKeys().empty());
}

TEST(ScorerParams, BadWeightIsRejectedWithItsName) {
  ScorerParams p("SituationAwareScorer");
  p.set("w_info", -1.0);
  p.set("w_typo", 1.0);
  SituationAwareScorer sa;
  try {
    sa.initialize("SituationAwareScorer", p);
    FAIL() << "negative weight accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("SituationAwareScorer/w_info"), std::string::npos)
        << e.what();
  }
  ScorerParams q("RiskAwareScorer");
  q.set("max_difficulty", std::nan(""));
  RiskAwareScorer ra;
  EXPECT_THROW(ra.initialize("RiskAwareScorer", q), std::invalid_argument);
  ScorerParams r("InformationGainScorer");
  r.set("w_typo", 1.0);
  InformationGainScorer ig;
  ig.initialize("InformationGainScorer", r);
  ASSERT_EQ(r.unusedKeys().size(), 1u);
  EXPECT_EQ(r.unusedKeys()[0], "w_typo");
}
