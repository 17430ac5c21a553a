// FrontierMission (the state machine that was in the ROS shell): plan ids,
// controller feedback matched by plan id, republish rules, held goals keep
// their plan, "finished" only when the map is closed, return to start.
#include <go2_frontier/frontier_mission.h>
#include <go2_frontier/nearest_frontier_scorer.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <string>
#include <tuple>

#include "test_scenes.h"

using namespace go2_frontier;

namespace {
std::shared_ptr<FrontierScorer> nf() {
  auto s = std::make_shared<NearestFrontierScorer>();
  s->initialize("NearestFrontierScorer", ScorerParams());
  return s;
}

const Eigen::Vector2d kRobot(7.5, 4.0);

CycleInput at(const OccupancyGrid& map, double now_s, Eigen::Vector2d robot = kRobot) {
  CycleInput in;
  in.map = &map;
  in.robot_m = robot;
  in.now_s = now_s;
  return in;
}

OccupancyGrid closedCorridor() {
  OccupancyGrid map = go2_frontier_test::corridorMap();
  map.fillBox({4.8, 2.8}, {5.0, 5.2}, 100);
  map.fillBox({11.0, 2.8}, {11.2, 5.2}, 100);
  return map;
}
}  // namespace

TEST(FrontierMission, PlanIdsAreSimTimeAndStrictlyIncreasing) {
  FrontierMission m(FrontierPlannerParams{}, MissionParams{}, nf());
  EXPECT_FALSE(m.plan().valid());
  const OccupancyGrid map = go2_frontier_test::corridorMap();
  MissionStep s = m.step(at(map, 10.0));
  ASSERT_TRUE(s.new_plan);
  EXPECT_EQ(s.plan.stamp_ns, 10000000000LL);
  EXPECT_EQ(s.switch_reason, GoalSwitchReason::kFirstGoal);
  EXPECT_LT(s.plan.goal_m.x(), 6.0);  // nearest: west
  // ABORTED of this plan: replan due now; the new plan at the same sim time is 1 ns later.
  EXPECT_TRUE(m.onControllerStatus(ControllerState::kAborted, s.plan.stamp_ns));
  s = m.step(at(map, 10.0));
  ASSERT_TRUE(s.new_plan);
  EXPECT_EQ(s.plan.stamp_ns, 10000000001LL);
  EXPECT_GT(s.plan.goal_m.x(), 10.0);  // the west goal is blacklisted
  EXPECT_EQ(s.switch_reason, GoalSwitchReason::kBlacklisted);
}

TEST(FrontierMission, StatusesOfOtherPlansAndRepeatsAreIgnored) {
  MissionParams mp;
  mp.replan_while_recovering = false;  // RECOVERING of the plan in force: its own test
  FrontierMission m(FrontierPlannerParams{}, mp, nf());
  const OccupancyGrid map = go2_frontier_test::corridorMap();
  const MissionStep first = m.step(at(map, 1.0));
  ASSERT_TRUE(first.new_plan);
  EXPECT_FALSE(m.onControllerStatus(ControllerState::kAborted, first.plan.stamp_ns + 1));
  EXPECT_FALSE(m.onControllerStatus(ControllerState::kActive, first.plan.stamp_ns));
  EXPECT_FALSE(m.onControllerStatus(ControllerState::kPreempted, first.plan.stamp_ns));
  EXPECT_FALSE(m.onControllerStatus(ControllerState::kRecovering, first.plan.stamp_ns));
  MissionStep s = m.step(at(map, 2.0));
  EXPECT_FALSE(s.new_plan);  // nothing happened to the plan in force
  EXPECT_EQ(s.plan.stamp_ns, first.plan.stamp_ns);
  EXPECT_TRUE(m.core().selector().blacklist().empty());
  EXPECT_TRUE(m.onControllerStatus(ControllerState::kReached, first.plan.stamp_ns));
  EXPECT_FALSE(m.onControllerStatus(ControllerState::kReached, first.plan.stamp_ns));  // once
  s = m.step(at(map, 3.0));
  EXPECT_TRUE(s.new_plan);  // REACHED forces a new plan, even to the same frontier
  EXPECT_EQ(s.plan.stamp_ns, 3000000000LL);
  EXPECT_EQ(s.switch_reason, GoalSwitchReason::kReached);
}

TEST(FrontierMission, NewPlanOnlyWhenTheGoalChangesOrDrifts) {
  MissionParams mp;
  mp.goal_replan_shift_m = 0.5;
  FrontierMission m(FrontierPlannerParams{}, mp, nf());
  OccupancyGrid map = go2_frontier_test::corridorMap();
  const MissionStep first = m.step(at(map, 1.0));
  ASSERT_TRUE(first.new_plan);
  const MissionStep same = m.step(at(map, 2.0));
  EXPECT_FALSE(same.new_plan);
  EXPECT_EQ(same.plan.stamp_ns, first.plan.stamp_ns);
  // The west end is explored 0.8 m further: the frontier's goal cell is within
  // goal_keep_radius_m (0.9) of the followed one, which stays; 1.0 m further, it is not: the
  // same frontier (within the selector's same_goal_radius_m), its goal moved.
  auto exploreWestTo = [&map](double x0, double x1) {  // corridor and its walls
    map.fillBox({x0, 3.0}, {x1, 5.0}, 0);
    map.fillBox({x0, 2.8}, {x1, 3.0}, 100);
    map.fillBox({x0, 5.0}, {x1, 5.2}, 100);
  };
  exploreWestTo(4.2, 5.0);
  const MissionStep kept = m.step(at(map, 3.0));
  EXPECT_FALSE(kept.new_plan);
  EXPECT_EQ(kept.plan.goal_m, first.plan.goal_m);
  exploreWestTo(4.0, 4.2);
  const MissionStep moved = m.step(at(map, 4.0));
  EXPECT_TRUE(moved.new_plan);
  EXPECT_EQ(moved.switch_reason, GoalSwitchReason::kNone);  // not a switch: a drift
  EXPECT_GT((moved.plan.goal_m - first.plan.goal_m).norm(), 0.5);
}

TEST(FrontierMission, FinishedOnlyWhenTheMapIsClosed) {
  MissionParams mp;
  mp.finished_after_cycles = 2;
  FrontierMission m(FrontierPlannerParams{}, mp, nf());
  const OccupancyGrid open = go2_frontier_test::corridorMap();
  ASSERT_TRUE(m.step(at(open, 1.0)).new_plan);
  const OccupancyGrid closed = closedCorridor();
  MissionStep s = m.step(at(closed, 2.0));
  EXPECT_FALSE(s.exploration_finished);  // one cycle is not enough
  EXPECT_FALSE(s.new_plan);
  s = m.step(at(closed, 3.0));
  EXPECT_TRUE(s.exploration_finished);
  EXPECT_EQ(s.state, MissionState::kFinished);
  ASSERT_TRUE(s.new_plan);
  EXPECT_TRUE(s.plan.poses_m.empty());  // the stop plan
  EXPECT_EQ(s.plan.stamp_ns, 3000000000LL);
  // New frontiers resume exploration.
  s = m.step(at(open, 4.0));
  EXPECT_EQ(s.state, MissionState::kExploring);
  EXPECT_TRUE(s.new_plan);
  EXPECT_FALSE(s.exploration_finished);
}

TEST(FrontierMission, FrontiersBehindATooNarrowPassageAreNotFinished) {
  MissionParams mp;
  mp.finished_after_cycles = 1;
  FrontierPlannerParams p;
  p.unreachable_hold_cycles = 0;
  FrontierMission m(p, mp, nf());
  OccupancyGrid map = closedCorridor();
  map.fillBox({9.0, 3.0}, {11.0, 5.0}, OccupancyGrid::kUnknown);  // east part unknown again
  map.fillBox({8.0, 3.0}, {8.2, 5.0}, 100);                       // a wall across ...
  map.fillBox({8.0, 3.9}, {8.2, 4.1}, 0);                         // ... with a 0.2 m slot
  map.fillBox({8.2, 3.0}, {9.0, 5.0}, 0);                         // free strip beyond it
  const MissionStep s = m.step(at(map, 1.0));
  EXPECT_EQ(s.state, MissionState::kNoReachableFrontier);
  EXPECT_FALSE(s.exploration_finished);
  EXPECT_GT(s.cycle.open_unreachable, 0);
  ASSERT_TRUE(s.new_plan);
  EXPECT_TRUE(s.plan.poses_m.empty());  // stop: nothing reachable to go to
}

TEST(FrontierMission, FrontiersBehindATooNarrowPassageAreGivenUpAfterUnreachableFinishS) {
  // Generated hard world 21 with nf (spawn 2): the robot stood 340 s with only frontiers
  // behind too narrow passages left (no_reachable_frontier) until the budget ran out. Now
  // unreachable_finish_s of it finishes the exploration, those frontiers given up; 0 = never.
  OccupancyGrid map = closedCorridor();
  map.fillBox({9.0, 3.0}, {11.0, 5.0}, OccupancyGrid::kUnknown);
  map.fillBox({8.0, 3.0}, {8.2, 5.0}, 100);
  map.fillBox({8.0, 3.9}, {8.2, 4.1}, 0);  // a 0.2 m slot
  map.fillBox({8.2, 3.0}, {9.0, 5.0}, 0);
  FrontierPlannerParams p;
  p.unreachable_hold_cycles = 0;
  for (const double finish_s : {30.0, 0.0}) {
    SCOPED_TRACE("unreachable_finish_s " + std::to_string(finish_s));
    MissionParams mp;
    mp.finished_after_cycles = 1;
    mp.unreachable_finish_s = finish_s;
    FrontierMission m(p, mp, nf());
    MissionStep s = m.step(at(map, 1.0));
    ASSERT_EQ(s.state, MissionState::kNoReachableFrontier);
    const int left = s.cycle.open_unreachable;
    ASSERT_GT(left, 0);
    for (int t = 2; t < 31; ++t) {
      s = m.step(at(map, t));
      ASSERT_EQ(s.state, MissionState::kNoReachableFrontier) << "t " << t;
      EXPECT_FALSE(s.new_plan);
      EXPECT_EQ(s.unreachable_left, 0);
    }
    s = m.step(at(map, 31.0));  // 30 s after it settled
    if (finish_s > 0.0) {
      EXPECT_EQ(s.state, MissionState::kFinished);
      EXPECT_TRUE(s.exploration_finished);
      EXPECT_EQ(s.unreachable_left, left);
      ASSERT_TRUE(s.new_plan);
      EXPECT_TRUE(s.plan.poses_m.empty());
      s = m.step(at(map, 32.0));  // settled: reported once
      EXPECT_EQ(s.state, MissionState::kFinished);
      EXPECT_EQ(s.unreachable_left, 0);
      EXPECT_FALSE(s.new_plan);
    } else {
      for (int t = 31; t <= 200; t += 10)
        s = m.step(at(map, t));
      EXPECT_EQ(s.state, MissionState::kNoReachableFrontier);
      EXPECT_FALSE(s.exploration_finished);
    }
  }
  MissionParams bad;
  bad.unreachable_finish_s = -1.0;
  try {
    FrontierMission m(p, bad, nf());
    ADD_FAILURE() << "a negative unreachable_finish_s was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("unreachable_finish_s"), std::string::npos) << e.what();
  }
}

TEST(FrontierMission, AnEnclosedPocketDoesNotHoldOffFinished) {
  MissionParams mp;
  mp.finished_after_cycles = 1;
  FrontierMission m(FrontierPlannerParams{}, mp, nf());
  OccupancyGrid map = closedCorridor();
  // e.g. the inside of a crate mapped before its faces: free cells around an
  // unknown core, closed in by occupied cells -- a frontier nobody can reach.
  map.fillBox({9.0, 3.4}, {10.2, 4.6}, 100);
  map.fillBox({9.1, 3.5}, {10.1, 4.5}, 0);
  map.fillBox({9.3, 3.7}, {9.9, 4.3}, OccupancyGrid::kUnknown);
  const MissionStep s = m.step(at(map, 1.0));
  EXPECT_GT(s.cycle.unreachable_dropped, 0);
  EXPECT_EQ(s.cycle.open_unreachable, 0);
  EXPECT_TRUE(s.exploration_finished);
  EXPECT_EQ(s.state, MissionState::kFinished);
}

TEST(FrontierMission, ReturnsToTheStartWhenFinished) {
  MissionParams mp;
  mp.finished_after_cycles = 1;
  mp.return_to_start = true;
  FrontierMission m(FrontierPlannerParams{}, mp, nf());
  const OccupancyGrid open = go2_frontier_test::corridorMap();
  m.step(at(open, 1.0, {7.5, 4.0}));
  const MissionStep s = m.step(at(closedCorridor(), 2.0, {9.5, 4.0}));
  ASSERT_TRUE(s.exploration_finished);
  ASSERT_TRUE(s.new_plan);
  EXPECT_TRUE(s.plan.to_start);
  ASSERT_GE(s.plan.poses_m.size(), 2u);
  EXPECT_LT((s.plan.poses_m.back() - Eigen::Vector2d(7.5, 4.0)).norm(), 0.1);
  EXPECT_NEAR(s.plan.length_m, 2.0, 0.15);
  const MissionStep again = m.step(at(closedCorridor(), 3.0, {9.0, 4.0}));
  EXPECT_FALSE(again.new_plan);  // once
}

TEST(FrontierMission, AGoalThatBecomesUnreachableIsHeldThenDroppedAsUnreachable) {
  FrontierPlannerParams p;
  p.unreachable_hold_cycles = 3;
  FrontierMission m(p, MissionParams{}, nf());
  OccupancyGrid map = go2_frontier_test::corridorMap();
  const MissionStep first = m.step(at(map, 1.0));
  ASSERT_LT(first.plan.goal_m.x(), 6.0);     // west
  map.fillBox({6.4, 3.0}, {6.6, 5.0}, 100);  // the corridor is cut west of the robot
  for (int k = 1; k <= 3; ++k) {
    const MissionStep s = m.step(at(map, 1.0 + k));
    ASSERT_GE(s.cycle.selected, 0);
    const FrontierCandidate& sel = s.cycle.candidates[static_cast<size_t>(s.cycle.selected)];
    EXPECT_FALSE(sel.reachable) << k;
    EXPECT_EQ(sel.unreachable_cycles, k);
    EXPECT_FALSE(s.new_plan) << k;  // the plan in force stays
    EXPECT_EQ(s.plan.stamp_ns, first.plan.stamp_ns);
    EXPECT_EQ(s.cycle.held, 1);
  }
  const MissionStep s = m.step(at(map, 5.0));
  EXPECT_TRUE(s.new_plan);
  EXPECT_EQ(s.switch_reason, GoalSwitchReason::kUnreachable);
  EXPECT_GT(s.plan.goal_m.x(), 10.0);
}

TEST(FrontierMission, EnsurePlanGivesAStampedStopPlanBeforeTheFirstGoal) {
  FrontierMission m(FrontierPlannerParams{}, MissionParams{}, nf());
  const Plan& p = m.ensurePlan(0.5);
  EXPECT_EQ(p.stamp_ns, 500000000LL);
  EXPECT_TRUE(p.poses_m.empty());
  EXPECT_EQ(m.ensurePlan(0.7).stamp_ns, 500000000LL);  // unchanged until a real plan
  const OccupancyGrid map = go2_frontier_test::corridorMap();
  EXPECT_EQ(m.step(at(map, 0.5)).plan.stamp_ns, 500000001LL);
}

TEST(FrontierMission, RejectsBadParameters) {
  MissionParams mp;
  mp.finished_after_cycles = 0;
  EXPECT_THROW(FrontierMission(FrontierPlannerParams{}, mp, nf()), std::invalid_argument);
  mp = MissionParams();
  mp.goal_replan_shift_m = -1.0;
  EXPECT_THROW(FrontierMission(FrontierPlannerParams{}, mp, nf()), std::invalid_argument);
  EXPECT_THROW(FrontierMission(FrontierPlannerParams{}, MissionParams{}, nullptr),
               std::invalid_argument);
}

TEST(FrontierMission, StuckAbortBlocksTheSpotAheadAndPlansRouteAroundIt) {
  // The robot stands still in the 2 m corridor for a whole stuck window, then the
  // controller aborts: the plan's point 0.5 m ahead becomes a lethal disc; the next plans
  // keep clear of it, until it expires.
  MissionParams mp;
  FrontierPlannerParams core;
  core.selector.progress_timeout_s = 0.0;  // the planner's own no-progress blacklist: off
  FrontierMission m(core, mp, nf());
  const OccupancyGrid map = go2_frontier_test::corridorMap();
  MissionStep s;
  for (int t = 0; t <= 40; ++t) {
    s = m.step(at(map, t));
  }
  ASSERT_FALSE(s.plan.poses_m.empty());
  const Eigen::Vector2d west_goal = s.plan.goal_m;
  EXPECT_LT(west_goal.x(), 6.0);
  ASSERT_TRUE(m.onControllerStatus(ControllerState::kAborted, s.plan.stamp_ns));
  ASSERT_EQ(m.blockedSpots().size(), 1u);
  const BlockedSpot b = m.blockedSpots()[0];
  EXPECT_NEAR((b.centre_m - kRobot).norm(), mp.blocked_spot_ahead_m, 0.11);
  EXPECT_LT(b.centre_m.x(), kRobot.x());  // on the way west
  EXPECT_DOUBLE_EQ(b.until_s, 40.0 + mp.blocked_spot_s);
  // A frontier near the aborted goal is blacklisted; the next plan (east) and any plan
  // back west keep out of the disc.
  s = m.step(at(map, 41.0));
  ASSERT_TRUE(s.new_plan);
  for (const Eigen::Vector2d& p : s.plan.poses_m) {
    EXPECT_GT((p - b.centre_m).norm(), mp.blocked_spot_radius_m) << p.transpose();
  }
  std::vector<Eigen::Vector2d> west;
  double length_m = 0.0;
  ASSERT_TRUE(m.core().planTo(kRobot, west_goal, west, length_m));  // around the disc
  for (const Eigen::Vector2d& p : west) {
    EXPECT_GT((p - b.centre_m).norm(), mp.blocked_spot_radius_m) << p.transpose();
  }
  // Expired: gone.
  m.step(at(map, 40.0 + mp.blocked_spot_s + 1.0));
  EXPECT_TRUE(m.blockedSpots().empty());
}

TEST(FrontierMission, ProgressTimeoutWithTheRobotStuckBlocksTheSpotAhead) {
  // No controller abort (goal switches reset the controller's ladder): the selector's
  // progress timeout blacklists the goal while the robot stands still; the spot ahead on
  // the plan in force is blocked as after an abort and the next plan keeps clear of it.
  MissionParams mp;
  mp.blocked_spot_on_timeout = true;
  FrontierPlannerParams core;
  core.selector.progress_timeout_s = 35.0;
  FrontierMission m(core, mp, nf());
  const OccupancyGrid map = go2_frontier_test::corridorMap();
  MissionStep s = m.step(at(map, 0.0));
  const MissionStep first = s;
  ASSERT_FALSE(first.plan.poses_m.empty());
  for (int t = 1; t <= 36 && !s.cycle.goal_timed_out; ++t) {
    s = m.step(at(map, t));
    EXPECT_TRUE(t < 36 || s.cycle.goal_timed_out) << t;
  }
  ASSERT_TRUE(s.cycle.goal_timed_out);
  ASSERT_EQ(m.blockedSpots().size(), 1u);
  const BlockedSpot b = m.blockedSpots()[0];
  EXPECT_NEAR((b.centre_m - kRobot).norm(), mp.blocked_spot_ahead_m, 0.11);
  EXPECT_LT(b.centre_m.x(), kRobot.x());  // on the way to the first (west) goal
  s = m.step(at(map, 37.0));
  ASSERT_FALSE(s.plan.poses_m.empty());
  EXPECT_NE(s.plan.stamp_ns, first.plan.stamp_ns);
  for (const Eigen::Vector2d& p : s.plan.poses_m) {
    EXPECT_GT((p - b.centre_m).norm(), mp.blocked_spot_radius_m) << p.transpose();
  }
  // Moving, the same timeout blocks nothing.
  FrontierMission moving(core, mp, nf());
  bool timed_out = false;
  for (int t = 0; t <= 40; ++t) {
    const Eigen::Vector2d robot(7.5, 4.0 + (t % 2 ? 0.8 : 0.0));  // paces across the corridor
    timed_out = moving.step(at(map, t, robot)).cycle.goal_timed_out || timed_out;
  }
  EXPECT_TRUE(timed_out);
  EXPECT_TRUE(moving.blockedSpots().empty());
  // Off: the same stuck timeout blocks nothing.
  MissionParams off_params;
  off_params.blocked_spot_on_timeout = false;
  FrontierMission off(core, off_params, nf());
  timed_out = false;
  for (int t = 0; t <= 40; ++t) {
    timed_out = off.step(at(map, t)).cycle.goal_timed_out || timed_out;
  }
  EXPECT_TRUE(timed_out);
  EXPECT_TRUE(off.blockedSpots().empty());
}

TEST(FrontierMission, BlockedSpotsAreLiftedWhenEveryFrontierLeftIsBehindThem) {
  // A wall across the corridor at x = 6.4 with a 0.6 m door; the east end closed. The robot
  // stands stuck before the door on its way to the west frontier until the controller
  // aborts: the spot in the door is blocked, the goal blacklisted. The next map shows more
  // of the west (its frontier now 3 m beyond the blacklisted goal), reachable only through
  // the door: the spots are lifted and the next cycle plans through it. Without
  // blocked_spot_lift the mission stops (no reachable frontier) until the spot expires.
  auto corridorWithDoor = [](double west_end_x) {
    OccupancyGrid map(160, 80, 0.1, Eigen::Vector2d::Zero(), OccupancyGrid::kUnknown);
    map.fillBox({west_end_x, 3.0}, {11.0, 5.0}, 0);
    map.fillBox({west_end_x, 2.8}, {11.2, 3.0}, 100);
    map.fillBox({west_end_x, 5.0}, {11.2, 5.2}, 100);
    map.fillBox({11.0, 3.0}, {11.2, 5.0}, 100);  // the east end
    map.fillBox({6.3, 3.0}, {6.5, 3.7}, 100);    // the wall, door y in [3.7, 4.3]
    map.fillBox({6.3, 4.3}, {6.5, 5.0}, 100);
    return map;
  };
  const OccupancyGrid first_map = corridorWithDoor(5.0);
  const OccupancyGrid more_west = corridorWithDoor(2.0);
  const Eigen::Vector2d robot(7.0, 4.0);
  FrontierPlannerParams core;
  core.selector.progress_timeout_s = 0.0;
  for (const bool lift : {true, false}) {
    SCOPED_TRACE(lift ? "blocked_spot_lift" : "without blocked_spot_lift");
    MissionParams mp;
    mp.blocked_spot_lift = lift;
    FrontierMission m(core, mp, nf());
    MissionStep s;
    for (int t = 0; t <= 40; ++t) {
      s = m.step(at(first_map, t, robot));
    }
    ASSERT_FALSE(s.plan.poses_m.empty());
    ASSERT_LT(s.plan.goal_m.x(), 6.0);  // west, through the door
    ASSERT_TRUE(m.onControllerStatus(ControllerState::kAborted, s.plan.stamp_ns));
    ASSERT_EQ(m.blockedSpots().size(), 1u);
    const BlockedSpot b = m.blockedSpots()[0];
    ASSERT_NEAR(b.centre_m.x(), 6.5, 0.11);  // in the door
    s = m.step(at(more_west, 41.0, robot));
    EXPECT_GT(s.cycle.open_unreachable, 0);  // the frontier at x = 2 is beyond the door
    ASSERT_EQ(s.cycle.status, CycleResult::Status::kNoFrontier);
    if (!lift) {
      EXPECT_EQ(s.blocked_lifted, 0);
      for (int t = 42; t <= 45; ++t) {
        s = m.step(at(more_west, t, robot));
      }
      EXPECT_EQ(s.state, MissionState::kNoReachableFrontier);
      EXPECT_EQ(m.blockedSpots().size(), 1u);
      continue;
    }
    EXPECT_EQ(s.blocked_lifted, 1);
    EXPECT_TRUE(m.blockedSpots().empty());
    EXPECT_NE(s.state, MissionState::kNoReachableFrontier);
    s = m.step(at(more_west, 42.0, robot));
    ASSERT_EQ(s.cycle.status, CycleResult::Status::kGoalSelected);
    EXPECT_EQ(s.state, MissionState::kExploring);
    ASSERT_TRUE(s.new_plan);
    EXPECT_LT(s.plan.goal_m.x(), 3.0);
    EXPECT_TRUE(
        std::any_of(s.plan.poses_m.begin(), s.plan.poses_m.end(), [&](const Eigen::Vector2d& p) {
          return (p - b.centre_m).norm() < mp.blocked_spot_radius_m;
        }));  // through the door
  }
}

TEST(FrontierMission, AbortWhileMovingOrWatchedTooBrieflyBlocksNothing) {
  const OccupancyGrid map = go2_frontier_test::corridorMap();
  {  // moving: 1 m in the window (an abort for a goal seen inside an obstacle, say)
    FrontierMission m(FrontierPlannerParams{}, MissionParams{}, nf());
    MissionStep s;
    for (int t = 0; t <= 40; ++t) {
      s = m.step(at(map, t, Eigen::Vector2d(7.5 + (t >= 30 ? 1.0 : 0.0), 4.0)));
    }
    ASSERT_TRUE(m.onControllerStatus(ControllerState::kAborted, s.plan.stamp_ns));
    EXPECT_TRUE(m.blockedSpots().empty());
  }
  {  // watched for 10 s only
    FrontierMission m(FrontierPlannerParams{}, MissionParams{}, nf());
    MissionStep s;
    for (int t = 0; t <= 10; ++t) {
      s = m.step(at(map, t));
    }
    ASSERT_TRUE(m.onControllerStatus(ControllerState::kAborted, s.plan.stamp_ns));
    EXPECT_TRUE(m.blockedSpots().empty());
  }
  {  // off
    MissionParams mp;
    mp.blocked_spot_s = 0.0;
    FrontierMission m(FrontierPlannerParams{}, mp, nf());
    MissionStep s;
    for (int t = 0; t <= 40; ++t) {
      s = m.step(at(map, t));
    }
    ASSERT_TRUE(m.onControllerStatus(ControllerState::kAborted, s.plan.stamp_ns));
    EXPECT_TRUE(m.blockedSpots().empty());
  }
}

// The controller aborts a goal it sees inside an obstacle. When the next map shows the
// goal cell in or beside an obstacle too, the frontier only moved: the goal is dropped
// (goal_gone), not blacklisted, and the frontier stays a candidate (abandoned: not chosen
// right back while another exists). An abort the map does not explain is blacklisted as
// before, and so is every abort with blacklist_occupied_aborts.
TEST(FrontierMission, AnAbortedGoalTheMapShowsOccupiedIsDroppedNotBlacklisted) {
  const OccupancyGrid open = go2_frontier_test::corridorMap();
  auto abortAndStep = [&](bool blacklist_occupied, bool occupy) {
    FrontierPlannerParams p;
    p.selector.blacklist_occupied_aborts = blacklist_occupied;
    auto m = std::make_unique<FrontierMission>(p, MissionParams{}, nf());
    const MissionStep first = m->step(at(open, 1.0));
    EXPECT_TRUE(first.new_plan);
    const Eigen::Vector2d goal = first.plan.goal_m;
    EXPECT_TRUE(m->onControllerStatus(ControllerState::kAborted, first.plan.stamp_ns));
    OccupancyGrid next = open;
    if (occupy) {  // the box the lidar saw at the goal: 0.2 m, beside the goal cell
      next.fillBox(goal + Eigen::Vector2d(0.05, -0.1), goal + Eigen::Vector2d(0.25, 0.1), 100);
    }
    const MissionStep s = m->step(at(next, 2.0));
    return std::make_tuple(std::move(m), s, goal);
  };
  {
    auto [m, s, goal] = abortAndStep(false, true);
    EXPECT_TRUE(s.cycle.abort_withdrawn);
    EXPECT_TRUE(m->core().selector().blacklist().empty());
    EXPECT_EQ(s.switch_reason, GoalSwitchReason::kGoalGone);
    EXPECT_TRUE(s.new_plan);
    ASSERT_GE(s.cycle.selected, 0);
    // Its frontier stays a candidate (not blacklisted), abandoned: while the other end of
    // the corridor is there, that is the goal (no A-B-A at the same box).
    EXPECT_GT((s.plan.goal_m - goal).norm(), 1.0);
    bool kept = false;
    for (const FrontierCandidate& c : s.cycle.candidates) {
      if ((c.cluster.goal_m - goal).norm() < 1.0) {
        kept = true;
        EXPECT_FALSE(c.blacklisted);
        EXPECT_TRUE(c.suppressed);
      }
    }
    EXPECT_TRUE(kept);
  }
  {
    auto [m, s, goal] = abortAndStep(false, false);
    EXPECT_FALSE(s.cycle.abort_withdrawn);
    ASSERT_EQ(m->core().selector().blacklist().size(), 1u);
    EXPECT_LT((m->core().selector().blacklist()[0] - goal).norm(), 1e-9);
    EXPECT_EQ(s.switch_reason, GoalSwitchReason::kBlacklisted);
    EXPECT_GT((s.plan.goal_m - goal).norm(), 1.0);  // the other end of the corridor
  }
  {
    auto [m, s, goal] = abortAndStep(true, true);
    EXPECT_FALSE(s.cycle.abort_withdrawn);
    EXPECT_EQ(m->core().selector().blacklist().size(), 1u);
    EXPECT_EQ(s.switch_reason, GoalSwitchReason::kBlacklisted);
  }
}

TEST(FrontierMission, WhileTheControllerRecoversEachCycleSendsAFreshPathToTheSameGoal) {
  // The controller reports RECOVERING for the plan in force (its ladder backed the robot off
  // the path): with replan_while_recovering the next cycle sends a new plan to the same goal
  // that starts where the robot now stands; once it reports ACTIVE again, no more. Off, the
  // plan in force stays.
  const OccupancyGrid map = go2_frontier_test::corridorMap();
  const Eigen::Vector2d backed_off(7.9, 3.6);  // 0.4 m back and sideways of kRobot
  for (const bool on : {true, false}) {
    SCOPED_TRACE(on ? "replan_while_recovering" : "off");
    MissionParams mp;
    mp.replan_while_recovering = on;
    FrontierPlannerParams core;
    core.selector.progress_timeout_s = 0.0;
    FrontierMission m(core, mp, nf());
    const MissionStep first = m.step(at(map, 1.0));
    ASSERT_TRUE(first.new_plan);
    ASSERT_FALSE(first.plan.poses_m.empty());
    EXPECT_FALSE(m.onControllerStatus(ControllerState::kRecovering, first.plan.stamp_ns));
    MissionStep s = m.step(at(map, 2.0, backed_off));
    EXPECT_EQ(s.new_plan, on);
    EXPECT_EQ(s.switch_reason, GoalSwitchReason::kNone);  // not a goal switch
    EXPECT_LT((s.plan.goal_m - first.plan.goal_m).norm(), mp.recovery_replan_max_shift_m);
    if (on) {
      EXPECT_GT(s.plan.stamp_ns, first.plan.stamp_ns);
      EXPECT_LT((s.plan.poses_m.front() - backed_off).norm(), 0.1);  // from where it stands
      EXPECT_GT((first.plan.poses_m.front() - backed_off).norm(), 0.3);
    } else {
      EXPECT_EQ(s.plan.stamp_ns, first.plan.stamp_ns);
    }
    // A status of the plan before does not count; ACTIVE of the plan in force ends it.
    EXPECT_FALSE(m.onControllerStatus(ControllerState::kRecovering, first.plan.stamp_ns - 1));
    EXPECT_FALSE(m.onControllerStatus(ControllerState::kActive, s.plan.stamp_ns));
    const MissionStep after = m.step(at(map, 3.0, backed_off));
    EXPECT_FALSE(after.new_plan);
  }
  MissionParams bad;
  bad.recovery_replan_max_shift_m = -0.1;
  try {
    FrontierMission m(FrontierPlannerParams{}, bad, nf());
    ADD_FAILURE() << "a negative recovery_replan_max_shift_m was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("recovery_replan_max_shift_m"), std::string::npos)
        << e.what();
  }
}
