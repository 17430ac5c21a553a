// The planner on a recorded sequence of real S2 maps (test/data/s2_map_sequence.bin:
// the simulator's lidar + go2_mapping's OccupancyMapper along a walk past all of
// S2's pinch points, record_s2_map_sequence.cpp): the pinches are plannable with
// the Go2 footprint, reachability and D do not flicker from map to map, and the
// goal choice does not flip-flop. The landed planner's parameters are run on the
// same maps to show what the tests would catch.
#include <go2_frontier/frontier_mission.h>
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

TEST(S2Sequence, MissionOverTheSequence) {
  // The mission logic on real maps: never "finished" while S2 is being
  // explored, plan ids strictly increasing, every plan starts at the robot.
  FrontierMission mission(FrontierPlannerParams(), MissionParams(), sa());
  int64_t last_id = 0;
  int plans = 0;
  for (size_t k = 0; k < sequence().size(); ++k) {
    CycleInput in;
    in.map = &sequence()[k].map;
    in.robot_m = sequence()[k].robot_m;
    in.now_s = 0.5 * static_cast<double>(k);
    const MissionStep s = mission.step(in);
    EXPECT_FALSE(s.exploration_finished) << "map " << k;
    EXPECT_EQ(s.state, MissionState::kExploring) << "map " << k;
    if (s.new_plan) {
      ++plans;
      EXPECT_GT(s.plan.stamp_ns, last_id);
      last_id = s.plan.stamp_ns;
      ASSERT_FALSE(s.plan.poses_m.empty());
      EXPECT_LT((s.plan.poses_m.front() - in.robot_m).norm(), 0.15);
    } else {
      EXPECT_EQ(s.plan.stamp_ns, last_id);
    }
  }
  EXPECT_GT(plans, 1);
}

TEST(S2Sequence, SingleCellChangesAtThePinchesChangeNeitherReachabilityNorD) {
  // On recorded maps: every cell on an obstacle edge within 0.8 m of pillar_w,
  // drum_ns or pillar_e is flipped (free edge cell -> occupied, occupied edge
  // cell -> free), one at a time; the target beyond that pinch must stay
  // reachable with D within 0.3 m. The landed planner fails this.
  struct Pinch {
    Eigen::Vector2d centre, beyond;
  };
  const Pinch pinches[] = {
      {{10.0, 10.0}, {11.0, 10.0}}, {{14.0, 6.5}, {14.0, 5.6}}, {{20.5, 10.0}, {21.5, 10.0}}};
  auto run = [&](const GridPlannerParams& params, int* checked) {
    int failures = 0;
    for (size_t k = 21; k < sequence().size(); k += 24) {
      const OccupancyGrid& base = sequence()[k].map;
      GridPlanner planner(params);
      planner.setMap(base);
      if (!planner.computeDistancesFrom(kStart)) {
        continue;
      }
      for (const Pinch& p : pinches) {
        const double d0 = distanceTo(planner, p.beyond);
        if (!std::isfinite(d0)) {
          continue;  // not mapped (or not passable) here yet
        }
        int cx = 0;
        int cy = 0;
        base.worldToCell(p.centre, cx, cy);
        for (int y = cy - 8; y <= cy + 8; ++y) {
          for (int x = cx - 8; x <= cx + 8; ++x) {
            if (!base.inBounds(x - 1, y - 1) || !base.inBounds(x + 1, y + 1)) {
              continue;
            }
            const bool occ = base.at(x, y) >= 50;
            const bool free = base.at(x, y) >= 0 && !occ;
            bool edge = false;
            for (auto [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
              const int8_t n = base.at(x + dx, y + dy);
              edge = edge || (occ && n >= 0 && n < 50) || (free && n >= 50);
            }
            if (!edge) {
              continue;
            }
            OccupancyGrid changed = base;
            changed.at(x, y) = occ ? 0 : 100;
            GridPlanner q(params);
            q.setMap(changed);
            ++*checked;
            const double d = q.computeDistancesFrom(kStart) ? distanceTo(q, p.beyond) : INFINITY;
            failures += std::isfinite(d) && std::abs(d - d0) <= 0.3 ? 0 : 1;
          }
        }
      }
    }
    return failures;
  };
  int checked = 0;
  EXPECT_EQ(run(GridPlannerParams(), &checked), 0);
  EXPECT_GT(checked, 200);
  int legacy_checked = 0;
  const int legacy_failures = run(legacyParams().planner, &legacy_checked);
  std::printf("single-cell flips: %d checked; landed planner: %d of %d failed\n", checked,
              legacy_failures, legacy_checked);
  EXPECT_GT(legacy_failures, 0);
}
