// GoalSelector against flip-flop (issue 15): a challenger must keep winning,
// no A-B-A-B, the progress timeout is not reset by switching, every switch has
// its reason, a held (unreachable) goal is kept but never newly chosen.
#include <go2_frontier/goal_selector.h>
#include <gtest/gtest.h>

using go2_frontier::GoalCandidate;
using go2_frontier::GoalSelection;
using go2_frontier::GoalSelector;
using go2_frontier::GoalSelectorParams;
using go2_frontier::GoalSwitchReason;

namespace {
const Eigen::Vector2d kA(0.0, 5.0), kB(5.0, 0.0), kC(-5.0, 0.0);
const Eigen::Vector2d kRobot(0.0, 0.0);

std::vector<GoalCandidate> cands(std::initializer_list<std::pair<Eigen::Vector2d, double>> list) {
  std::vector<GoalCandidate> c;
  for (const auto& p : list) {
    GoalCandidate g;
    g.goal_m = p.first;
    g.score = p.second;
    c.push_back(g);
  }
  return c;
}
}  // namespace

TEST(GoalStability, SwitchNeedsAChallengerThatKeepsWinning) {
  GoalSelectorParams p;
  p.switch_confirm_cycles = 3;
  GoalSelector s(p);
  auto c = cands({{kA, 1.0}, {kB, 0.5}});
  GoalSelection sel = s.select(c, kRobot, 0.0);
  ASSERT_EQ(sel.index, 0);
  EXPECT_EQ(sel.reason, GoalSwitchReason::kFirstGoal);
  // B beats A by far in one cycle, then not: A is kept throughout.
  c = cands({{kA, 1.0}, {kB, 2.0}});
  EXPECT_EQ(s.select(c, kRobot, 1.0).index, 0);
  c = cands({{kA, 1.0}, {kB, 0.9}});
  EXPECT_EQ(s.select(c, kRobot, 2.0).index, 0);
  // Now B wins three cycles in a row: the switch comes on the third.
  c = cands({{kA, 1.0}, {kB, 2.0}});
  EXPECT_EQ(s.select(c, kRobot, 3.0).index, 0);
  EXPECT_EQ(s.select(c, kRobot, 4.0).index, 0);
  sel = s.select(c, kRobot, 5.0);
  EXPECT_EQ(sel.index, 1);
  EXPECT_TRUE(sel.changed);
  EXPECT_EQ(sel.reason, GoalSwitchReason::kBetterScore);
}

TEST(GoalStability, AlternatingChallengersDoNotAddUp) {
  GoalSelectorParams p;
  p.switch_confirm_cycles = 2;
  GoalSelector s(p);
  auto c = cands({{kA, 1.0}, {kB, 0.0}, {kC, 0.0}});
  ASSERT_EQ(s.select(c, kRobot, 0.0).index, 0);
  for (int k = 0; k < 6; ++k) {  // B, C, B, C, ...: never the same challenger twice
    c = k % 2 == 0 ? cands({{kA, 1.0}, {kB, 2.0}, {kC, 0.0}})
                   : cands({{kA, 1.0}, {kB, 0.0}, {kC, 2.0}});
    EXPECT_EQ(s.select(c, kRobot, 1.0 + k).index, 0) << k;
  }
}

// Confirmation 1 cycle, 5 goals remembered; A chosen at t 0, abandoned for B at t 1.
static GoalSelectorParams abandonParams() {
  GoalSelectorParams p;
  p.switch_confirm_cycles = 1;
  p.abandoned_memory = 5;
  return p;
}
static void abandonAForB(GoalSelector& s) {
  auto c = cands({{kA, 1.0}, {kB, 0.5}, {kC, 0.1}});
  ASSERT_EQ(s.select(c, kRobot, 0.0).index, 0);
  c = cands({{kA, 1.0}, {kB, 2.0}, {kC, 0.1}});
  ASSERT_EQ(s.select(c, kRobot, 1.0).index, 1);  // A abandoned for B
}

TEST(GoalStability, NoABAB) {
  GoalSelector s(abandonParams());
  ASSERT_NO_FATAL_FAILURE(abandonAForB(s));
  // A now beats B clearly, but was abandoned recently: not chosen while B exists.
  auto c = cands({{kA, 3.0}, {kB, 2.0}, {kC, 0.1}});
  GoalSelection sel = s.select(c, kRobot, 2.0);
  EXPECT_EQ(sel.index, 1);
  EXPECT_TRUE(c[0].suppressed);
  EXPECT_FALSE(c[2].suppressed);
  // B's frontier is explored: C, not the abandoned A, although A scores higher.
  c = cands({{kA, 3.0}, {kC, 0.1}});
  sel = s.select(c, kRobot, 3.0);
  EXPECT_EQ(sel.index, 1);
  EXPECT_EQ(sel.reason, GoalSwitchReason::kGoalGone);
  // Only abandoned goals left: the best of them is still taken (never stuck).
  c = cands({{kA, 3.0}});
  sel = s.select(c, kRobot, 4.0);
  EXPECT_EQ(sel.index, 0);
  EXPECT_EQ(sel.reason, GoalSwitchReason::kGoalGone);
}

TEST(GoalStability, NoABABWhenOnlyAbandonedGoalsAreLeft) {
  GoalSelector s(abandonParams());
  ASSERT_NO_FATAL_FAILURE(abandonAForB(s));
  auto c = cands({{kA, 1.0}, {kB, 2.0}, {kC, 3.0}});
  ASSERT_EQ(s.select(c, kRobot, 2.0).index, 2);  // B left
  // C's frontier is explored: only A and B, both abandoned; B is taken (the better).
  c = cands({{kA, 1.0}, {kB, 2.0}});
  GoalSelection sel = s.select(c, kRobot, 3.0);
  ASSERT_EQ(sel.index, 1);
  EXPECT_EQ(sel.reason, GoalSwitchReason::kGoalGone);
  // As the robot walks, A's score overtakes B's and back, again and again: B is kept.
  for (int k = 0; k < 6; ++k) {
    c = k % 2 == 0 ? cands({{kA, 3.0}, {kB, 2.0}}) : cands({{kA, 1.0}, {kB, 2.0}});
    sel = s.select(c, kRobot, 4.0 + k);
    EXPECT_EQ(sel.index, 1) << k;
    EXPECT_FALSE(sel.changed) << k;
  }
  // B reached: A, at once.
  s.reportReached();
  c = cands({{kA, 3.0}});
  sel = s.select(c, kRobot, 20.0);
  EXPECT_EQ(sel.index, 0);
  EXPECT_EQ(sel.reason, GoalSwitchReason::kReached);
}

TEST(GoalStability, ProgressTimeoutIsNotResetBySwitching) {
  GoalSelectorParams p;
  p.progress_timeout_s = 10.0;
  p.progress_min_m = 0.2;
  p.switch_confirm_cycles = 1;
  p.abandoned_memory = 0;  // allow the flip-flop, to see that it cannot reset the timer
  p.hysteresis_abs = 0.0;
  p.hysteresis_rel = 0.0;
  GoalSelector s(p);
  // The robot stands still while the goal flips between A and B every 2 s.
  bool timed_out = false;
  double when = -1.0;
  for (int k = 0; k <= 8 && !timed_out; ++k) {
    auto c = k % 2 == 0 ? cands({{kA, 1.0}, {kB, 0.5}}) : cands({{kA, 0.5}, {kB, 1.0}});
    const GoalSelection sel = s.select(c, kRobot, 2.0 * k);
    if (sel.timed_out) {
      timed_out = true;
      when = 2.0 * k;
      EXPECT_EQ(sel.reason, GoalSwitchReason::kBlacklisted);
    } else if (k > 0) {
      EXPECT_TRUE(sel.changed) << k;  // it did flip
    }
  }
  EXPECT_TRUE(timed_out) << "switching goals reset the progress timeout";
  EXPECT_DOUBLE_EQ(when, 12.0);  // first cycle more than 10 s after the first goal
}

TEST(GoalStability, ProgressTowardTheNewGoalCounts) {
  GoalSelectorParams p;
  p.progress_timeout_s = 10.0;
  p.switch_confirm_cycles = 1;
  GoalSelector s(p);
  auto c = cands({{kA, 1.0}, {kB, 0.5}});
  ASSERT_EQ(s.select(c, kRobot, 0.0).index, 0);
  c = cands({{kA, 1.0}, {kB, 2.0}});
  ASSERT_EQ(s.select(c, kRobot, 8.0).index, 1);  // switch at 8 s: timer not reset
  // Walking toward B is progress.
  const GoalSelection sel = s.select(c, {1.0, 0.0}, 12.0);
  EXPECT_FALSE(sel.timed_out);
  EXPECT_EQ(sel.index, 1);
}

TEST(GoalStability, ReasonsOfEverySwitch) {
  GoalSelectorParams p;
  p.switch_confirm_cycles = 1;
  GoalSelector s(p);
  auto c = cands({{kA, 1.0}, {kB, 0.5}, {kC, 0.2}});
  EXPECT_EQ(s.select(c, kRobot, 0.0).reason, GoalSwitchReason::kFirstGoal);
  // no switch: no reason
  GoalSelection sel = s.select(c, kRobot, 1.0);
  EXPECT_FALSE(sel.changed);
  EXPECT_EQ(sel.reason, GoalSwitchReason::kNone);
  // reached
  s.reportReached();
  c = cands({{kB, 0.5}, {kC, 0.2}});
  EXPECT_EQ(s.select(c, kRobot, 2.0).reason, GoalSwitchReason::kReached);
  // aborted -> blacklisted
  s.reportAborted();
  sel = s.select(c, kRobot, 3.0);
  EXPECT_EQ(sel.reason, GoalSwitchReason::kBlacklisted);
  EXPECT_EQ(sel.index, 1);
  // the goal's frontier still exists but is unreachable
  c = cands({{kA, 0.1}});
  sel = s.select(c, kRobot, 4.0, {kC + Eigen::Vector2d(0.5, 0.0)});
  EXPECT_EQ(sel.reason, GoalSwitchReason::kUnreachable);
  EXPECT_EQ(sel.index, 0);
  // the goal's frontier is gone
  c = cands({{kB, 0.1}});
  sel = s.select(c, kRobot, 5.0);
  EXPECT_EQ(sel.reason, GoalSwitchReason::kGoalGone);
  EXPECT_STREQ(go2_frontier::toString(GoalSwitchReason::kBetterScore), "better_score");
  EXPECT_STREQ(go2_frontier::toString(GoalSwitchReason::kNone), "");
}

TEST(GoalStability, HeldGoalIsKeptButNeverNewlyChosen) {
  GoalSelectorParams p;
  p.switch_confirm_cycles = 1;
  GoalSelector s(p);
  auto c = cands({{kA, 1.0}, {kB, 0.5}});
  ASSERT_EQ(s.select(c, kRobot, 0.0).index, 0);
  c[0].reachable = false;  // A held by the core: unreachable this cycle
  GoalSelection sel = s.select(c, kRobot, 1.0);
  EXPECT_EQ(sel.index, 0);
  EXPECT_FALSE(sel.changed);
  // A fresh selector never picks a held candidate, even the best one.
  GoalSelector t(p);
  sel = t.select(c, kRobot, 0.0);
  EXPECT_EQ(sel.index, 1);
}

TEST(GoalStability, RejectsBadParameters) {
  GoalSelectorParams p;
  p.switch_confirm_cycles = 0;
  EXPECT_THROW(GoalSelector{p}, std::invalid_argument);
  p = GoalSelectorParams();
  p.abandoned_memory = -1;
  EXPECT_THROW(GoalSelector{p}, std::invalid_argument);
}
