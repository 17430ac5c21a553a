// The planner on a recorded sequence of real S2 maps (test/data/s2_map_sequence.bin:
// the simulator's lidar + go2_mapping's OccupancyMapper along a walk past all of
// S2's pinch points, record_s2_map_sequence.cpp): the pinches are plannable with
// the Go2 footprint, reachability and D do not flicker from map to map, and the
// goal choice does not flip-flop. The landed planner's parameters are run on the
// same maps to show what the tests would catch.
#include <go2_frontier/situation_aware_scorer.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "s2_sequence_metrics.h"

using namespace go2_frontier;

namespace {
const std::vector<go2_frontier_test::RecordedMap>& sequence() {
  static const std::vector<go2_frontier_test::RecordedMap> maps =
      go2_frontier_test::readMapSequence(std::string(GO2_FRONTIER_DIR) +
                                         "/test/data/s2_map_sequence.bin");
  return maps;
}
const Eigen::Vector2d kStart(1.2, 10.0);

std::shared_ptr<FrontierScorer> sa() {
  auto s = std::make_shared<SituationAwareScorer>();
  s->initialize("SituationAwareScorer", ScorerParams());
  return s;
}

double distanceTo(const GridPlanner& planner, const Eigen::Vector2d& p) {
  int x = 0;
  int y = 0;
  if (!planner.map().worldToCell(p, x, y)) {
    return INFINITY;
  }
  return planner.distance_m(planner.map().index(x, y));
}
}  // namespace

TEST(S2Sequence, TheRecordingIsTheWalkThroughS2) {
  const auto& maps = sequence();
  ASSERT_GE(maps.size(), 60u);
  EXPECT_LT((maps.front().robot_m - kStart).norm(), 0.2);
  EXPECT_GT(maps.back().robot_m.x(), 25.0);  // reached the far east
  for (size_t k = 1; k < maps.size(); ++k) {
    EXPECT_GT(maps[k].scan, maps[k - 1].scan);
  }
}

TEST(S2Sequence, PinchPointsArePlannableWithTheGo2Footprint) {
  const OccupancyGrid& map = sequence().back().map;
  GridPlanner planner{GridPlannerParams()};
  planner.setMap(map);
  ASSERT_TRUE(planner.computeDistancesFrom(kStart));
  // Past pillar_w, below drum_ns (only through its 0.625 m gaps), past pillar_e.
  struct Target {
    const char* name;
    Eigen::Vector2d p;
    double min_m;
  };
  const Target targets[] = {{"east of pillar_w", {11.0, 10.0}, 9.5},
                            {"south of drum_ns", {14.0, 5.6}, 15.0},
                            {"east of pillar_e", {21.5, 10.0}, 20.0},
                            {"corridor's east end", {26.5, 10.4}, 25.0}};
  for (const Target& t : targets) {
    const double d = distanceTo(planner, t.p);
    ASSERT_TRUE(std::isfinite(d)) << t.name;
    EXPECT_GE(d, t.min_m) << t.name;        // D is a path length in metres ...
    EXPECT_LT(d, 1.5 * t.min_m) << t.name;  // ... of a sensible path
  }
}

TEST(S2Sequence, ReachabilityAndDDoNotFlicker) {
  const ReachabilityStability s =
      reachabilityOverSequence(sequence(), GridPlannerParams(), kStart, 0.5, 0.3);
  EXPECT_GT(s.targets, 300);
  EXPECT_GT(s.observations, 5000);
  // New obstacles may lengthen a path or close a pocket for good (a crate's
  // inside once its faces are mapped); what must not happen is a change that the
  // next maps undo.
  EXPECT_EQ(s.reach_flickers, 0) << s.lost << " targets lost";
  EXPECT_EQ(s.d_flickers, 0) << s.d_jumps << " D jumps, max D increase " << s.max_d_increase_m;
  EXPECT_LE(s.lost, 5);
  // The same metric catches the landed planner's flicker on the same maps.
  const ReachabilityStability old =
      reachabilityOverSequence(sequence(), legacyParams().planner, kStart, 0.5, 0.3);
  std::printf("legacy: lost %d, reach flickers %d, D jumps %d, D flickers %d\n", old.lost,
              old.reach_flickers, old.d_jumps, old.d_flickers);
  EXPECT_GT(old.reach_flickers + old.d_flickers, 0);
}

TEST(S2Sequence, GoalChoiceDoesNotFlipFlop) {
  const GoalStability s = goalsOverSequence(sequence(), FrontierPlannerParams(), sa());
  EXPECT_EQ(s.cycles, static_cast<int>(sequence().size()));
  EXPECT_GT(s.switches, 0);
  EXPECT_EQ(s.flip_flops, 0);
  int with_reason = 0;
  for (const auto& kv : s.reasons) {
    EXPECT_FALSE(kv.first.empty()) << "a switch without a reason";
    with_reason += kv.second;
  }
  EXPECT_EQ(with_reason, s.switches);
}

TEST(S2Sequence, DeterministicOverTheSequence) {
  const GoalStability a = goalsOverSequence(sequence(), FrontierPlannerParams(), sa());
  const GoalStability b = goalsOverSequence(sequence(), FrontierPlannerParams(), sa());
  EXPECT_EQ(a.switches, b.switches);
  EXPECT_EQ(a.reasons, b.reasons);
}
