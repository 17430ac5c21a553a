// GoalSelector: hysteresis, blacklist (aborted yes, preempted no), progress timeout.
#include <go2_frontier/goal_selector.h>
#include <gtest/gtest.h>

using go2_frontier::GoalCandidate;
using go2_frontier::GoalSelector;
using go2_frontier::GoalSelectorParams;

namespace {
std::vector<GoalCandidate> two(double score_a, double score_b) {
  std::vector<GoalCandidate> c(2);
  c[0].goal_m = {0.0, 5.0};
  c[0].score = score_a;
  c[1].goal_m = {5.0, 0.0};
  c[1].score = score_b;
  return c;
}
const Eigen::Vector2d kRobot(0.0, 0.0);
}  // namespace

TEST(GoalSelector, PicksTheArgmaxTiesToTheLowestIndex) {
  GoalSelector s;
  auto c = two(1.0, 2.0);
  EXPECT_EQ(s.select(c, kRobot, 0.0).index, 1);
  GoalSelector t;
  auto d = two(1.0, 1.0);
  EXPECT_EQ(t.select(d, kRobot, 0.0).index, 0);
}

TEST(GoalSelector, HysteresisKeepsTheGoalUnlessClearlyBetter) {
  GoalSelectorParams p;
  p.hysteresis_abs = 0.05;
  p.hysteresis_rel = 0.1;
  p.switch_confirm_cycles =
      1;  // the margin alone (confirmation: SwitchNeedsAChallengerThatKeepsWinning)
  GoalSelector s(p);
  auto c = two(1.0, 0.5);
  auto sel = s.select(c, kRobot, 0.0);
  ASSERT_EQ(sel.index, 0);
  EXPECT_TRUE(sel.changed);
  c = two(1.0, 1.08);  // better, but within max(0.05, 0.1 * 1.0)
  sel = s.select(c, kRobot, 1.0);
  EXPECT_EQ(sel.index, 0);
  EXPECT_FALSE(sel.changed);
  c = two(1.0, 1.2);  // clearly better
  sel = s.select(c, kRobot, 2.0);
  EXPECT_EQ(sel.index, 1);
  EXPECT_TRUE(sel.changed);
}

TEST(GoalSelector, FollowsADriftingGoalAndSwitchesWhenItsFrontierIsGone) {
  GoalSelector s;
  auto c = two(1.0, 0.5);
  ASSERT_EQ(s.select(c, kRobot, 0.0).index, 0);
  c[0].goal_m = {0.3, 5.2};  // same frontier, goal moved a little
  c[1].score = 1.05;
  auto sel = s.select(c, kRobot, 1.0);
  EXPECT_EQ(sel.index, 0);
  EXPECT_NEAR(s.goal_m().x(), 0.3, 1e-12);
  std::vector<GoalCandidate> only_b(1, c[1]);  // the current frontier was explored
  sel = s.select(only_b, kRobot, 2.0);
  EXPECT_EQ(sel.index, 0);
  EXPECT_TRUE(sel.changed);
  EXPECT_NEAR(s.goal_m().x(), 5.0, 1e-12);
}

TEST(GoalSelector, AGoalWhoseCellJumpsIsMatchedByItsFrontier) {
  // hard:22: a frontier's goal cell jumped 1.28 m (> same_goal_radius_m) between two
  // cells equally near its centroid; matched by goal cell alone each jump was goal_gone.
  GoalSelector s;
  auto c = two(1.0, 0.5);
  c[0].frontier_m = {0.0, 5.6};
  c[1].frontier_m = {5.6, 0.0};
  ASSERT_EQ(s.select(c, kRobot, 0.0).index, 0);
  c[0].goal_m = {1.28, 5.0};  // same centroid, the other cell
  auto sel = s.select(c, kRobot, 1.0);
  EXPECT_EQ(sel.index, 0);
  EXPECT_FALSE(sel.changed);
  EXPECT_NEAR(s.goal_m().x(), 1.28, 1e-12);
  c[0].goal_m = {0.0, 5.0};  // and back: still no switch, nothing abandoned
  sel = s.select(c, kRobot, 2.0);
  EXPECT_FALSE(sel.changed);
  EXPECT_TRUE(s.abandoned().empty());

  // A neighbour frontier whose centroid is 0.76 m from the goal's (hard:21 nf) is not the
  // same goal when the goal's own candidate is missing for a cycle: a counted switch.
  GoalSelector n;
  std::vector<GoalCandidate> ab(2);
  ab[0].goal_m = {23.25, 2.95};
  ab[0].frontier_m = {23.30, 1.85};
  ab[0].score = -0.9;
  ab[1].goal_m = {22.65, 1.55};
  ab[1].frontier_m = {22.62, 1.50};
  ab[1].score = -3.0;
  ASSERT_EQ(n.select(ab, kRobot, 0.0).index, 0);
  std::vector<GoalCandidate> only_neighbour(1, ab[1]);
  sel = n.select(only_neighbour, kRobot, 1.0);
  EXPECT_TRUE(sel.changed);
  EXPECT_STREQ(go2_frontier::toString(sel.reason), "goal_gone");
  EXPECT_EQ(n.abandoned().size(), 1u);

  // Without centroids the same jump is a switch (goal_gone): the match is by goal alone.
  GoalSelector t;
  auto d = two(1.0, 0.5);
  ASSERT_EQ(t.select(d, kRobot, 0.0).index, 0);
  d[0].goal_m = {1.28, 5.0};
  sel = t.select(d, kRobot, 1.0);
  EXPECT_TRUE(sel.changed);
  EXPECT_STREQ(go2_frontier::toString(sel.reason), "goal_gone");
}

TEST(GoalSelector, AbortedGoalsAreBlacklistedPreemptedAreNot) {
  GoalSelectorParams p;
  p.blacklist_retries = 0;  // the retry: the test below
  GoalSelector s(p);
  auto c = two(2.0, 1.0);
  ASSERT_EQ(s.select(c, kRobot, 0.0).index, 0);
  s.reportPreempted();
  auto sel = s.select(c, kRobot, 1.0);
  EXPECT_EQ(sel.index, 0);
  EXPECT_FALSE(c[0].blacklisted);
  s.reportAborted();
  sel = s.select(c, kRobot, 2.0);
  EXPECT_EQ(sel.index, 1);
  EXPECT_TRUE(c[0].blacklisted);
  EXPECT_FALSE(c[1].blacklisted);
  // A candidate near (within blacklist_radius_m) the aborted goal is blacklisted too.
  c[0].goal_m += Eigen::Vector2d(0.3, 0.0);
  s.select(c, kRobot, 3.0);
  EXPECT_TRUE(c[0].blacklisted);
  s.reportAborted();
  sel = s.select(c, kRobot, 4.0);
  EXPECT_EQ(sel.index, -1);  // nothing left
  EXPECT_TRUE(c[0].blacklisted && c[1].blacklisted);
}

TEST(GoalSelector, OnlyBlacklistedGoalsLeftAreTriedAgainBlacklistRetriesTimes) {
  for (int retries : {0, 1, 2}) {
    GoalSelectorParams p;
    p.blacklist_retries = retries;
    GoalSelector s(p);
    auto c = two(2.0, 1.0);
    double t = 0.0;
    int cleared = 0;
    // Abort whatever is chosen until nothing is left.
    for (int i = 0; i < 20; ++i) {
      const auto sel = s.select(c, kRobot, t += 1.0);
      cleared += sel.blacklist_cleared ? 1 : 0;
      if (sel.index < 0)
        break;
      s.reportAborted();
    }
    EXPECT_EQ(cleared, retries) << retries;
    EXPECT_TRUE(c[0].blacklisted && c[1].blacklisted) << retries;
    // Each retry clears the whole blacklist: the best candidate first again.
    GoalSelector r(p);
    auto d = two(2.0, 1.0);
    ASSERT_EQ(r.select(d, kRobot, 0.0).index, 0);
    r.reportAborted();
    ASSERT_EQ(r.select(d, kRobot, 1.0).index, 1);
    r.reportAborted();
    const auto again = r.select(d, kRobot, 2.0);
    EXPECT_EQ(again.blacklist_cleared, retries > 0);
    EXPECT_EQ(again.index, retries > 0 ? 0 : -1);
  }
  // A blacklisted candidate that is unreachable now is no reason to clear the blacklist
  // (nothing to try again).
  GoalSelectorParams one;
  one.blacklist_retries = 1;
  GoalSelector u(one);
  auto e = two(2.0, 1.0);
  ASSERT_EQ(u.select(e, kRobot, 0.0).index, 0);
  u.reportAborted();
  e[0].reachable = false;
  e[1].reachable = false;
  const auto none = u.select(e, kRobot, 1.0);
  EXPECT_EQ(none.index, -1);
  EXPECT_FALSE(none.blacklist_cleared);
  GoalSelectorParams bad;
  bad.blacklist_retries = -1;
  EXPECT_THROW(GoalSelector{bad}, std::invalid_argument);
}

TEST(GoalSelector, ReachedGoalIsForgottenWithoutHysteresis) {
  GoalSelector s;
  auto c = two(1.0, 0.5);
  ASSERT_EQ(s.select(c, kRobot, 0.0).index, 0);
  s.reportReached();
  EXPECT_FALSE(s.hasGoal());
  c = two(1.0, 1.01);  // within the margin, but there is no current goal any more
  EXPECT_EQ(s.select(c, kRobot, 1.0).index, 1);
}

TEST(GoalSelector, GoalReachedTwiceWithItsFrontierStillThereIsBlacklisted) {
  GoalSelector s;
  auto c = two(2.0, 1.0);
  ASSERT_EQ(s.select(c, kRobot, 0.0).index, 0);
  s.reportReached();
  ASSERT_EQ(s.select(c, kRobot, 1.0).index, 0);  // the frontier is still there: go again
  EXPECT_FALSE(c[0].blacklisted);
  s.reportReached();
  EXPECT_EQ(s.select(c, kRobot, 2.0).index, 1);
  EXPECT_TRUE(c[0].blacklisted);
}

TEST(GoalSelector, ProgressTimeoutBlacklistsAStuckGoal) {
  GoalSelectorParams p;
  p.progress_timeout_s = 10.0;
  p.progress_min_m = 0.2;
  GoalSelector s(p);
  auto c = two(2.0, 1.0);
  ASSERT_EQ(s.select(c, kRobot, 0.0).index, 0);  // goal 5 m away
  // Moving towards it resets the timer.
  auto sel = s.select(c, {0.0, 1.0}, 8.0);
  EXPECT_EQ(sel.index, 0);
  sel = s.select(c, {0.0, 1.05}, 17.0);  // 9 s since the last progress
  EXPECT_EQ(sel.index, 0);
  EXPECT_FALSE(sel.timed_out);
  sel = s.select(c, {0.0, 1.05}, 18.5);  // 10.5 s without progress
  EXPECT_TRUE(sel.timed_out);
  EXPECT_EQ(sel.index, 1);
  EXPECT_TRUE(c[0].blacklisted);
}

TEST(GoalSelector, RejectsBadParameters) {
  GoalSelectorParams p;
  p.hysteresis_abs = -1.0;
  EXPECT_THROW(GoalSelector{p}, std::invalid_argument);
}

TEST(GoalSelector, WithAbandonGoalTrailTheCellsAJumpingGoalLeftAreAbandonedWithIt) {
  // hard:22 ig (spawn 2): the followed goal's cell jumped 1.6 m within its frontier
  // (8.05, 14.45) -> (6.45, 14.45), a better score took over, and 7 cycles later the
  // frontier's goal cell was back at (8.05, 14.45) and won again: A-B-A, since only
  // (6.45, 14.45) had been abandoned. With abandon_goal_trail the earlier cell is abandoned
  // too; without it (the old rule) the return happens.
  for (const bool trail : {true, false}) {
    SCOPED_TRACE(trail ? "abandon_goal_trail" : "off");
    GoalSelectorParams p;
    p.switch_confirm_cycles = 1;
    p.abandon_goal_trail = trail;
    GoalSelector s(p);
    std::vector<GoalCandidate> c(2);
    c[0].goal_m = {8.05, 14.45};
    c[0].frontier_m = {7.2, 14.9};
    c[0].score = 1.0;
    c[1].goal_m = {4.25, 10.35};
    c[1].frontier_m = {4.0, 10.0};
    c[1].score = 0.5;
    ASSERT_EQ(s.select(c, kRobot, 0.0).index, 0);
    c[0].goal_m = {6.45, 14.45};  // the same frontier (centroid), its cell jumped
    auto sel = s.select(c, kRobot, 1.0);
    ASSERT_EQ(sel.index, 0);
    EXPECT_FALSE(sel.changed);
    c[1].score = 2.0;  // B clearly better: a switch, A abandoned
    sel = s.select(c, kRobot, 2.0);
    ASSERT_EQ(sel.index, 1);
    EXPECT_TRUE(sel.changed);
    ASSERT_EQ(s.abandoned().size(), 1u);
    EXPECT_EQ(s.abandoned().back().size(), trail ? 2u : 1u);
    // A's frontier is back at its first cell and beats B: suppressed only with the trail.
    c[0].goal_m = {8.05, 14.45};
    c[0].score = 3.0;
    sel = s.select(c, kRobot, 3.0);
    EXPECT_EQ(c[0].suppressed, trail);
    EXPECT_EQ(sel.index, trail ? 1 : 0);
    EXPECT_EQ(sel.changed, !trail);
    // Nothing else left: a suppressed goal is still chosen (no dead end).
    std::vector<GoalCandidate> only_a(1, c[0]);
    GoalSelector alone = s;
    if (trail) {
      sel = alone.select(only_a, kRobot, 4.0);
      EXPECT_EQ(sel.index, 0);
    }
  }
}

TEST(GoalSelector, WithAvoidRecentGoalsAReachedGoalAndACellMovedOntoItAreNotFollowedBack) {
  // hard:21's pocket near (1, 17): two frontier cells 2 m apart, A (1.05, 18.25) and
  // B (0.65, 16.35), stay frontiers when reached. Traced (nf, spawn 2): reached A, goal B,
  // B's cell moved onto A (an unreported move), reached A again, B again: two flip-flops.
  // With avoid_recent_goals a reached goal counts as abandoned (not chosen right back while
  // another candidate exists), and a followed goal whose cell moves onto a recently
  // abandoned one is dropped for the best fresh candidate (goal_gone). Off: both returns.
  const Eigen::Vector2d a(1.05, 18.25), b(0.65, 16.35), c(6.0, 17.0);
  for (const bool on : {true, false}) {
    SCOPED_TRACE(on ? "avoid_recent_goals" : "off");
    GoalSelectorParams p;
    p.avoid_recent_goals = on;
    GoalSelector s(p);
    std::vector<GoalCandidate> cand(3);
    cand[0].goal_m = a;
    cand[0].frontier_m = {1.0, 18.6};
    cand[0].score = 3.0;
    cand[1].goal_m = b;
    cand[1].frontier_m = {0.7, 16.9};
    cand[1].score = 2.0;
    cand[2].goal_m = c;
    cand[2].frontier_m = {6.3, 17.0};
    cand[2].score = 1.0;
    ASSERT_EQ(s.select(cand, kRobot, 0.0).index, 0);
    s.reportReached();
    // A is still a frontier (and still scores best).
    auto sel = s.select(cand, kRobot, 1.0);
    EXPECT_STREQ(go2_frontier::toString(sel.reason), "reached");
    EXPECT_EQ(sel.index, on ? 1 : 0);
    if (!on) {
      continue;  // off: back at A at once (the old rule)
    }
    EXPECT_TRUE(cand[0].suppressed);
    // B's cell moves onto A (same frontier by centroid): dropped, C is the fresh choice.
    cand[1].goal_m = a + Eigen::Vector2d(0.05, 0.0);
    sel = s.select(cand, kRobot, 2.0);
    EXPECT_TRUE(sel.changed);
    EXPECT_STREQ(go2_frontier::toString(sel.reason), "goal_gone");
    EXPECT_EQ(sel.index, 2);
    // Without a fresh candidate left the moved goal is followed (no dead end).
    GoalSelector t(p);
    std::vector<GoalCandidate> two_left(cand.begin(), cand.begin() + 2);
    two_left[1].goal_m = b;
    ASSERT_EQ(t.select(two_left, kRobot, 0.0).index, 0);
    t.reportReached();
    ASSERT_EQ(t.select(two_left, kRobot, 1.0).index, 1);
    two_left[1].goal_m = a + Eigen::Vector2d(0.05, 0.0);
    sel = t.select(two_left, kRobot, 2.0);
    EXPECT_FALSE(sel.changed);
    EXPECT_EQ(sel.index, 1);
  }
}
