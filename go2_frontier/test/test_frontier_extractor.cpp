// FrontierExtractor: frontier cells, clustering, size filter, splitting, goals.
#include <go2_frontier/frontier_extractor.h>
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include <random>

#include "synthetic_building.h"
#include "test_scenes.h"

using go2_frontier::FrontierCluster;
using go2_frontier::FrontierExtractor;
using go2_frontier::FrontierExtractorParams;
using go2_frontier::GridPlanner;
using go2_frontier::GridPlannerParams;
using go2_frontier::OccupancyGrid;

namespace {
OccupancyGrid halfKnown() {  // free for x < 2 m, unknown beyond; 4 x 2 m, no outside frontier
  OccupancyGrid map(40, 20, 0.1, Eigen::Vector2d::Zero(), OccupancyGrid::kUnknown);
  map.fillBox({0.0, 0.0}, {2.0, 2.0}, 0);
  return map;
}
// A planner with a 0.1 m robot radius on `map` (the goal tests' setting).
GridPlanner plannerOn(const OccupancyGrid& map) {
  GridPlannerParams gp;
  gp.robot_radius_m = 0.1;
  GridPlanner planner(gp);
  planner.setMap(map);
  return planner;
}
// A 5 x 2.5 m room, above it a wall band up to alcove_end_y with a 0.7 m wide alcove
// (x 2.0-2.7 m), unknown beyond; with row_y > 0, a 0.1 m row of boxes across x 0-4 m at
// row_y (the way round it at x > 4 m).
OccupancyGrid roomWithAlcove(double alcove_end_y, double row_y = 0.0) {
  OccupancyGrid map(50, 40, 0.1, Eigen::Vector2d::Zero(), OccupancyGrid::kUnknown);
  map.fillBox({0.0, 0.0}, {5.0, 2.5}, 0);
  map.fillBox({0.0, 2.5}, {5.0, alcove_end_y}, 100);
  map.fillBox({2.0, 2.5}, {2.7, alcove_end_y}, 0);
  if (row_y > 0.0) {
    map.fillBox({0.0, row_y}, {4.0, row_y + 0.1}, 100);
  }
  return map;
}
FrontierExtractorParams insideOnly() {
  FrontierExtractorParams p;
  p.outside_is_unknown = false;
  p.max_frontier_length_m = 10.0;
  return p;
}
}  // namespace

TEST(FrontierExtractor, FreeCellsWithUnknown4NeighbourFormOneCluster) {
  const OccupancyGrid map = halfKnown();
  FrontierExtractor ex(insideOnly());
  const auto clusters = ex.extract(map);
  ASSERT_EQ(clusters.size(), 1u);
  EXPECT_EQ(clusters[0].cells.size(), 20u);  // column x = 19, every row
  for (int c : clusters[0].cells) {
    EXPECT_EQ(map.cellX(c), 19);
    EXPECT_TRUE(ex.isFrontierCell(map, map.cellX(c), map.cellY(c)));
  }
  EXPECT_NEAR(clusters[0].centroid_m.x(), 1.95, 1e-9);
  EXPECT_NEAR(clusters[0].centroid_m.y(), 1.0, 1e-9);
}

TEST(FrontierExtractor, DiagonalOnlyNeighboursAreOneCluster8Connected) {
  OccupancyGrid map(20, 20, 0.1, Eigen::Vector2d::Zero(), 100);
  for (int i = 2; i < 12; ++i) {  // diagonal of free cells, each with unknown above
    map.at(i, i) = 0;
    map.at(i, i + 1) = OccupancyGrid::kUnknown;
  }
  FrontierExtractorParams p = insideOnly();
  p.min_frontier_size_m = 0.0;
  FrontierExtractor ex(p);
  const auto clusters = ex.extract(map);
  ASSERT_EQ(clusters.size(), 1u);
  EXPECT_EQ(clusters[0].cells.size(), 10u);
}

TEST(FrontierExtractor, MinFrontierSizeInMetresDropsSmallClusters) {
  OccupancyGrid map(40, 40, 0.1, Eigen::Vector2d::Zero(), 0);
  map.at(20, 20) = OccupancyGrid::kUnknown;  // one unknown cell: 4 frontier cells = 0.4 m
  FrontierExtractorParams p = insideOnly();
  p.min_frontier_size_m = 0.5;
  EXPECT_TRUE(FrontierExtractor(p).extract(map).empty());
  p.min_frontier_size_m = 0.4;
  const auto clusters = FrontierExtractor(p).extract(map);
  ASSERT_EQ(clusters.size(), 1u);
  EXPECT_EQ(clusters[0].cells.size(), 4u);
}

TEST(FrontierExtractor, OutsideOfTheGridCountsAsUnknown) {
  OccupancyGrid map(30, 30, 0.1, Eigen::Vector2d::Zero(), 0);
  FrontierExtractorParams p;
  p.max_frontier_length_m = 100.0;
  const auto clusters = FrontierExtractor(p).extract(map);
  ASSERT_EQ(clusters.size(), 1u);  // the border ring
  EXPECT_EQ(clusters[0].cells.size(), 4u * 29u);
  EXPECT_TRUE(FrontierExtractor(insideOnly()).extract(map).empty());
}

TEST(FrontierExtractor, LongClustersAreSplitIntoNearEqualDisjointPieces) {
  OccupancyGrid map(100, 20, 0.1, Eigen::Vector2d::Zero(), OccupancyGrid::kUnknown);
  map.fillBox({0.0, 0.0}, {10.0, 1.0}, 0);  // frontier along y = 1 m, 10 m long
  FrontierExtractorParams p;
  p.outside_is_unknown = false;
  p.max_frontier_length_m = 3.0;
  const auto clusters = FrontierExtractor(p).extract(map);
  ASSERT_EQ(clusters.size(), 4u);  // ceil(10 / 3)
  std::set<int> all;
  for (const FrontierCluster& c : clusters) {
    EXPECT_LE(c.cells.size() * 0.1, 3.0 + 1e-9);
    EXPECT_GE(c.cells.size() * 0.1, 2.0);
    for (int cell : c.cells) {
      EXPECT_TRUE(all.insert(cell).second) << "cell in two pieces";
    }
  }
  EXPECT_EQ(all.size(), 100u);
}

TEST(FrontierExtractor, GoalsAreReachableClearAndNotAtTheRobot) {
  const OccupancyGrid map = go2_frontier_test::behindWallMap();
  GridPlannerParams gp;
  gp.robot_radius_m = 0.2;
  GridPlanner planner(gp);
  planner.setMap(map);
  const Eigen::Vector2d robot(2.0, 5.0);
  ASSERT_TRUE(planner.computeDistancesFrom(robot));
  FrontierExtractor ex(FrontierExtractorParams{});
  auto clusters = ex.extract(map);
  ASSERT_FALSE(clusters.empty());
  const int removed = ex.assignGoals(planner, robot, clusters);
  EXPECT_EQ(removed, 0);
  for (const FrontierCluster& c : clusters) {
    ASSERT_GE(c.goal_cell, 0);
    EXPECT_GE(map[c.goal_cell], 0);
    EXPECT_LT(map[c.goal_cell], 50) << "goal in an obstacle";
    EXPECT_TRUE(planner.traversable(c.goal_cell));
    EXPECT_TRUE(std::isfinite(planner.distance_m(c.goal_cell)));
    EXPECT_GT(planner.distanceField().distance_m(c.goal_cell), 0.2f);
    EXPECT_GE((c.goal_m - robot).norm(), 0.5);
  }
}

TEST(FrontierExtractor, FrontierAtTheRobotOrUnreachableIsDropped) {
  // Free room around the robot; an unknown cell right next to the robot, and a
  // separate walled pocket with a frontier the robot cannot reach.
  OccupancyGrid map(60, 60, 0.1, Eigen::Vector2d::Zero(), 100);
  map.fillBox({0.5, 0.5}, {2.5, 2.5}, 0);
  map.fillBox({1.41, 1.41}, {1.79, 1.79}, OccupancyGrid::kUnknown);  // hole at the robot
  map.fillBox({4.0, 4.0}, {5.0, 5.0}, 0);
  map.fillBox({4.41, 4.41}, {4.59, 4.59}, OccupancyGrid::kUnknown);
  GridPlannerParams gp;
  gp.robot_radius_m = 0.1;
  GridPlanner planner(gp);
  planner.setMap(map);
  const Eigen::Vector2d robot(1.3, 1.3);
  ASSERT_TRUE(planner.computeDistancesFrom(robot));
  FrontierExtractorParams p;
  p.min_frontier_size_m = 0.0;
  p.min_goal_distance_m = 1.0;
  p.goal_search_radius_m = 0.0;  // goals only on the cluster itself
  FrontierExtractor ex(p);
  auto clusters = ex.extract(map);
  ASSERT_EQ(clusters.size(), 2u);
  EXPECT_EQ(ex.assignGoals(planner, robot, clusters), 2);
  EXPECT_TRUE(clusters.empty());
}

TEST(FrontierExtractor, TheGoalBeingFollowedStaysAGoalWhenTheRobotComesNear) {
  // hard:22 with nf: min_goal_distance_m (0.5) > the controller's goal tolerance (0.25),
  // so each time the robot came near its goal the goal moved to another cell of the
  // same frontier, and back when the robot turned to it: 3 flip-flops, never reached.
  const OccupancyGrid map = halfKnown();
  GridPlanner planner = plannerOn(map);
  FrontierExtractor ex(insideOnly());
  const Eigen::Vector2d far_robot(0.5, 1.0);
  ASSERT_TRUE(planner.computeDistancesFrom(far_robot));
  auto clusters = ex.extract(map);
  ASSERT_EQ(ex.assignGoals(planner, far_robot, clusters), 0);
  ASSERT_EQ(clusters.size(), 1u);
  const int goal = clusters[0].goal_cell;  // closest reachable cell to the centroid
  const Eigen::Vector2d goal_m = clusters[0].goal_m;

  const Eigen::Vector2d near_robot = goal_m - Eigen::Vector2d(0.3, 0.0);  // inside 0.5 m
  ASSERT_TRUE(planner.computeDistancesFrom(near_robot));
  auto moved = ex.extract(map);
  ASSERT_EQ(ex.assignGoals(planner, near_robot, moved), 0);
  ASSERT_EQ(moved.size(), 1u);
  EXPECT_NE(moved[0].goal_cell, goal) << "a new goal is never chosen within min_goal_distance_m";
  EXPECT_GE((moved[0].goal_m - near_robot).norm(), 0.5);

  auto kept = ex.extract(map);
  ASSERT_EQ(ex.assignGoals(planner, near_robot, kept, nullptr, goal), 0);
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_EQ(kept[0].goal_cell, goal) << "the goal being followed moved away from the robot";

  // A followed cell the frontier's search still reaches stays its goal, though 0.5 m
  // farther from the centroid; one beyond goal_search_radius_m (1.0) of the frontier's
  // cells does not: the nearest cell to the centroid again.
  ASSERT_TRUE(planner.computeDistancesFrom(far_robot));
  const int other = map.index(map.cellX(goal), map.cellY(goal) + 5);
  auto drift = ex.extract(map);
  ASSERT_EQ(ex.assignGoals(planner, far_robot, drift, nullptr, other), 0);
  ASSERT_EQ(drift.size(), 1u);
  EXPECT_EQ(drift[0].goal_cell, other);
  const int beyond = map.index(map.cellX(goal) - 12, map.cellY(goal));  // 1.2 m from column 19
  auto left = ex.extract(map);
  ASSERT_EQ(ex.assignGoals(planner, far_robot, left, nullptr, beyond), 0);
  EXPECT_EQ(left[0].goal_cell, goal);
}

TEST(FrontierExtractor, OnlyOneFrontierKeepsTheFollowedGoalsCell) {
  // Two frontiers (the free strip's north and south ends) both reach the followed cell;
  // the one whose own goal is nearer keeps it, the other keeps its own goal.
  OccupancyGrid map(10, 30, 0.1, Eigen::Vector2d::Zero(), OccupancyGrid::kUnknown);
  map.fillBox({0.0, 0.5}, {1.0, 2.5}, 0);  // rows 5..24 free
  GridPlanner planner = plannerOn(map);
  FrontierExtractorParams p = insideOnly();
  p.goal_search_radius_m = 2.0;
  FrontierExtractor ex(p);
  const Eigen::Vector2d robot(0.5, 1.5);
  ASSERT_TRUE(planner.computeDistancesFrom(robot));
  auto fresh = ex.extract(map);
  ASSERT_EQ(ex.assignGoals(planner, robot, fresh), 0);
  ASSERT_EQ(fresh.size(), 2u);
  const int followed = map.index(5, 11);  // 0.6 m from the south end, 1.3 m from the north
  auto kept = ex.extract(map);
  ASSERT_EQ(ex.assignGoals(planner, robot, kept, nullptr, followed), 0);
  ASSERT_EQ(kept.size(), 2u);
  int keeping = 0;
  for (size_t i = 0; i < kept.size(); ++i) {
    if (kept[i].goal_cell == followed) {
      ++keeping;
      EXPECT_LT(kept[i].centroid_m.y(), 1.5) << "the south frontier (its goal nearer)";
    } else {
      EXPECT_EQ(kept[i].goal_cell, fresh[i].goal_cell);
    }
  }
  EXPECT_EQ(keeping, 1);
}

TEST(FrontierExtractor, TheGoalBeingFollowedKeepsItsCellAgainstAnEquallyNearOne) {
  // hard:22 with blocked_spot_on_timeout: a rubble-pocket frontier had two goal cells
  // equally near its centroid; one flickered in reachability and the goal went A-B-A.
  // halfKnown's centroid (1.95, 1.0) lies on the edge between rows 9 and 10.
  const OccupancyGrid map = halfKnown();
  GridPlanner planner = plannerOn(map);
  FrontierExtractor ex(insideOnly());
  const Eigen::Vector2d robot(0.5, 1.0);
  ASSERT_TRUE(planner.computeDistancesFrom(robot));
  auto fresh = ex.extract(map);
  ASSERT_EQ(ex.assignGoals(planner, robot, fresh), 0);
  ASSERT_EQ(fresh.size(), 1u);
  const int a = fresh[0].goal_cell;  // row 9 or 10 (the centroid's rounding decides)
  ASSERT_EQ(map.cellX(a), 19);
  const int row_a = map.cellY(a);
  ASSERT_TRUE(row_a == 9 || row_a == 10);
  const int dir = row_a == 9 ? 1 : -1;  // toward the other, equally near row
  const int b = map.index(19, row_a + dir);

  auto kept = ex.extract(map);
  ASSERT_EQ(ex.assignGoals(planner, robot, kept, nullptr, b), 0);
  EXPECT_EQ(kept[0].goal_cell, b) << "the followed, equally near cell is kept";

  auto far = ex.extract(map);  // 0.25 m from the centroid vs 0.05: still its frontier's
  const int c = map.index(19, row_a + 3 * dir);
  ASSERT_EQ(ex.assignGoals(planner, robot, far, nullptr, c), 0);
  EXPECT_EQ(far[0].goal_cell, c);
}

namespace {
// The goal-memory scenes: one frontier along x = 2 (centroid (1.95, 2)); the boxed map puts
// a box beside it, so the cell at the centroid is unreachable.
OccupancyGrid flickerOpenMap() {
  OccupancyGrid map(40, 40, 0.1, Eigen::Vector2d::Zero(), OccupancyGrid::kUnknown);
  map.fillBox({0.0, 0.0}, {2.0, 4.0}, 0);
  return map;
}

OccupancyGrid flickerBoxedMap() {
  OccupancyGrid map = flickerOpenMap();
  map.fillBox({1.2, 0.9}, {1.9, 3.1}, 100);
  return map;
}

// Both maps with their planners, distances from the robot computed (ok: both succeeded).
struct FlickerScene {
  FlickerScene() : open_planner(plannerOn(open_map)), boxed_planner(plannerOn(boxed)) {
    ok = open_planner.computeDistancesFrom(robot) && boxed_planner.computeDistancesFrom(robot);
  }
  const OccupancyGrid open_map = flickerOpenMap(), boxed = flickerBoxedMap();
  const Eigen::Vector2d robot{0.5, 2.0};
  GridPlanner open_planner, boxed_planner;
  bool ok = false;
};
}  // namespace

TEST(FrontierExtractor, TheFollowedGoalDoesNotGoBackToACellItLeftAFewCyclesAgo) {
  // hard:22 nf: the frontier's nearest cell to its centroid lay in a 0.4 m gap between a box
  // and a wall, 0.20 m from both (lethal radius 0.18 m); its reachability flickered, the
  // goal went to a cell 1.1 m away (beyond goal_keep_radius_m) and back: 7 flip-flops in
  // 12 s. Here a box beside the frontier comes and goes: A (at the centroid) is unreachable
  // for one cycle, the goal moves to B 1.2 m away; when A is reachable again the goal stays B.
  FlickerScene scene;
  ASSERT_TRUE(scene.ok);
  const OccupancyGrid &open_map = scene.open_map, &boxed = scene.boxed;
  const GridPlanner &open_planner = scene.open_planner, &boxed_planner = scene.boxed_planner;
  const Eigen::Vector2d robot = scene.robot;
  for (const int memory : {10, 0}) {
    SCOPED_TRACE("goal_left_memory_cycles " + std::to_string(memory));
    FrontierExtractorParams p = insideOnly();
    p.goal_left_memory_cycles = memory;
    FrontierExtractor ex(p);
    auto first = ex.extract(open_map);
    ASSERT_EQ(ex.assignGoals(open_planner, robot, first), 0);
    ASSERT_EQ(first.size(), 1u);
    const int a = first[0].goal_cell;
    auto second = ex.extract(boxed);
    ASSERT_EQ(ex.assignGoals(boxed_planner, robot, second, nullptr, a), 0);
    ASSERT_EQ(second.size(), 1u);
    const int b = second[0].goal_cell;
    ASSERT_GT((second[0].goal_m - first[0].goal_m).norm(), p.goal_keep_radius_m);
    for (int cycle = 0; cycle < 15; ++cycle) {
      auto again = ex.extract(open_map);
      ASSERT_EQ(ex.assignGoals(open_planner, robot, again, nullptr, b), 0);
      if (memory > 0) {
        EXPECT_EQ(again[0].goal_cell, b) << "cycle " << cycle << ": back to the cell it left";
      } else {
        EXPECT_EQ(again[0].goal_cell, a) << "off: back to the nearest cell, as before";
      }
    }
  }
}

TEST(FrontierExtractor, OnlyACellTheFollowedGoalLostIsRemembered) {
  // goal_left_memory_lost_only: a cell the followed goal left while a frontier's search
  // still reached it (a reached goal, the selector's choice) is not remembered, so the
  // frontier's own goal takes over again; with the option off every cell left is.
  FlickerScene scene;
  ASSERT_TRUE(scene.ok);
  const OccupancyGrid &open_map = scene.open_map, &boxed = scene.boxed;
  const GridPlanner &open_planner = scene.open_planner, &boxed_planner = scene.boxed_planner;
  const Eigen::Vector2d robot = scene.robot;
  int a = -1, b = -1;
  {
    FrontierExtractor ex(insideOnly());
    auto first = ex.extract(open_map);
    ASSERT_EQ(ex.assignGoals(open_planner, robot, first), 0);
    a = first[0].goal_cell;
    auto second = ex.extract(boxed);
    ASSERT_EQ(ex.assignGoals(boxed_planner, robot, second, nullptr, a), 0);
    b = second[0].goal_cell;  // the cell the goal moves to when a is lost
  }
  ASSERT_NE(a, b);
  for (const bool lost_only : {true, false}) {
    SCOPED_TRACE(std::string("goal_left_memory_lost_only ") + (lost_only ? "true" : "false"));
    FrontierExtractorParams p = insideOnly();
    p.goal_left_memory_lost_only = lost_only;
    ASSERT_GT(p.goal_left_memory_cycles, 0);
    FrontierExtractor ex(p);
    auto first = ex.extract(open_map);
    ASSERT_EQ(ex.assignGoals(open_planner, robot, first), 0);
    ASSERT_EQ(first[0].goal_cell, a);
    auto second = ex.extract(open_map);  // a followed, and reached by the search
    ASSERT_EQ(ex.assignGoals(open_planner, robot, second, nullptr, a), 0);
    ASSERT_EQ(second[0].goal_cell, a);
    // The selector moved the goal to b while a was still reachable.
    auto third = ex.extract(open_map);
    ASSERT_EQ(ex.assignGoals(open_planner, robot, third, nullptr, b), 0);
    EXPECT_EQ(third[0].goal_cell, lost_only ? a : b);
  }
}

TEST(FrontierExtractor, TheGoalSearchDoesNotLeakThroughAHoleInAWall) {
  // medium:12 nf: a ray grazing a wall left a one-cell hole in it; the goal search went
  // from a frontier behind the wall through the hole to a goal cell on the robot's side,
  // which came and went with the hole (35 s between two goal cells of one frontier).
  // South room (the robot), a two-row wall with a one-cell hole at x = 1.05, and behind
  // it a free band 0.2 m deep under unknown space that no way for the robot reaches.
  OccupancyGrid map(40, 30, 0.1, Eigen::Vector2d::Zero(), OccupancyGrid::kUnknown);
  map.fillBox({0.0, 0.0}, {4.0, 1.5}, 0);
  map.fillBox({0.0, 1.5}, {4.0, 1.7}, 100);
  map.fillBox({1.0, 1.5}, {1.1, 1.7}, 0);  // the hole
  map.fillBox({0.5, 1.7}, {1.6, 1.9}, 0);
  GridPlanner planner = plannerOn(map);
  const Eigen::Vector2d robot(2.0, 0.5);
  ASSERT_TRUE(planner.computeDistancesFrom(robot));
  FrontierExtractorParams leaky = insideOnly();
  leaky.goal_search_min_clearance_m = 0.0;  // any free cell: the former search
  FrontierExtractor old_ex(leaky);
  auto clusters = old_ex.extract(map);
  ASSERT_EQ(clusters.size(), 1u);
  EXPECT_GT(clusters[0].centroid_m.y(), 1.7);
  ASSERT_EQ(old_ex.assignGoals(planner, robot, clusters), 0);
  EXPECT_LT(clusters[0].goal_m.y(), 1.5) << "the leak: a goal on the robot's side of the wall";

  FrontierExtractor ex(insideOnly());  // goal_search_min_clearance_m 0.15
  auto fixed = ex.extract(map);
  ASSERT_EQ(fixed.size(), 1u);
  EXPECT_EQ(ex.assignGoals(planner, robot, fixed), 1) << "behind the wall, no way there";
  EXPECT_TRUE(fixed.empty());

  map.fillBox({1.6, 1.7}, {4.0, 1.9}, 0);  // the band reaches a door at x = 3.2-3.8
  map.fillBox({3.2, 1.5}, {3.8, 1.7}, 0);
  map.fillBox({1.6, 1.9}, {4.0, 2.5}, 0);
  GridPlanner with_door = plannerOn(map);
  ASSERT_TRUE(with_door.computeDistancesFrom(robot));
  auto through_door = ex.extract(map);
  ASSERT_FALSE(through_door.empty());
  ASSERT_EQ(ex.assignGoals(with_door, robot, through_door), 0);
  for (const FrontierCluster& c : through_door) {
    EXPECT_GT(c.goal_m.y(), 1.7) << "goals behind the wall, reached through the door";
  }
}

TEST(FrontierExtractor, TheGoalIsACellWhereTheRobotCanTurnWhenTheSearchReachesOne) {
  // hard:21 nf: a frontier goal in a pocket between two boxes and a wall, 0.45 m from each;
  // the robot reached it and could neither turn nor back out (530 s, 0 of 3 victims). A
  // room (y < 2.5 m), a wall band above it with a 0.7 m wide alcove, unknown beyond the
  // alcove's end: the frontier is the alcove's end, no alcove cell is 0.45 m from a wall.
  const Eigen::Vector2d robot(2.35, 0.5);
  const OccupancyGrid shallow = roomWithAlcove(2.9);
  GridPlanner planner = plannerOn(shallow);
  ASSERT_TRUE(planner.computeDistancesFrom(robot));
  FrontierExtractorParams off = insideOnly();
  off.goal_turn_clearance_m = 0.0;  // the former rule: the reachable cell nearest the centroid
  FrontierExtractor old_ex(off);
  auto old_goal = old_ex.extract(shallow);
  ASSERT_EQ(old_goal.size(), 1u);
  ASSERT_EQ(old_ex.assignGoals(planner, robot, old_goal), 0);
  EXPECT_GT(old_goal[0].goal_m.y(), 2.5) << "the former goal: inside the alcove";

  FrontierExtractor ex(insideOnly());  // goal_turn_clearance_m 0.45
  auto goal = ex.extract(shallow);
  ASSERT_EQ(goal.size(), 1u);
  ASSERT_EQ(ex.assignGoals(planner, robot, goal), 0);
  EXPECT_LT(goal[0].goal_m.y(), 2.5) << "in the room, in front of the alcove";
  EXPECT_GE(planner.distanceField().distance_m(goal[0].goal_cell), 0.45f);
  EXPECT_LT((goal[0].goal_m - old_goal[0].goal_m).norm(), 1.0 + 1e-9);

  // A deeper alcove: the search (1 m) reaches no such cell; the goal stays the nearest one.
  const OccupancyGrid deep = roomWithAlcove(3.6);
  GridPlanner deep_planner = plannerOn(deep);
  ASSERT_TRUE(deep_planner.computeDistancesFrom(robot));
  auto deep_goal = ex.extract(deep);
  ASSERT_EQ(deep_goal.size(), 1u);
  ASSERT_EQ(ex.assignGoals(deep_planner, robot, deep_goal), 0) << "not removed";
  auto deep_old = old_ex.extract(deep);
  ASSERT_EQ(old_ex.assignGoals(deep_planner, robot, deep_old), 0);
  EXPECT_EQ(deep_goal[0].goal_cell, deep_old[0].goal_cell);
}

TEST(FrontierExtractor, TheFollowedGoalKeepsItsRoomToTurnWithOneCellLess) {
  // hard:21 ra: a wall's face voxel at a cell boundary moved the turnable goal's clearance
  // across 0.45 m and back, and the goal between it and the nearest cell 1.9 m away (28
  // flip-flops). The alcove of the test above, 0.8 m deep: the search reaches the room's
  // cells with 0.45 m only at its 1 m limit (y = 2.25 m, in front of the alcove); the
  // nearest cell is the alcove's end, 1 m away (beyond the keep radius).
  auto scene = [](double row_y) { return roomWithAlcove(3.3, row_y); };
  const Eigen::Vector2d robot(2.35, 0.5);
  FrontierExtractor ex(insideOnly());  // goal_turn_clearance_m 0.45, keep radius 0.9
  auto goalOf = [&](const OccupancyGrid& map, int current) {
    GridPlanner planner = plannerOn(map);
    EXPECT_TRUE(planner.computeDistancesFrom(robot));
    auto clusters = ex.extract(map);
    EXPECT_EQ(clusters.size(), 1u);
    EXPECT_EQ(ex.assignGoals(planner, robot, clusters, nullptr, current), 0);
    return clusters.empty() ? -1 : clusters[0].goal_cell;
  };
  const OccupancyGrid open = scene(0.0);
  const int g = goalOf(open, -1);
  ASSERT_GE(g, 0);
  EXPECT_NEAR(open.cellCenter(g).y(), 2.25, 1e-9) << "a room cell at the search's limit";

  // The row 0.4 m in front of g: no cell the search reaches has 0.45 m any more.
  const OccupancyGrid near_row = scene(1.8);
  const int fresh = goalOf(near_row, -1);
  EXPECT_NE(fresh, g);
  EXPECT_GT(near_row.cellCenter(fresh).y(), 2.5) << "the nearest cell, in the alcove";
  EXPECT_EQ(goalOf(near_row, g), g) << "followed, g keeps its place with 0.4 m";

  // 0.3 m: below the hysteresis; the followed goal lets go (farther than the keep radius).
  const OccupancyGrid nearer_row = scene(1.9);
  EXPECT_EQ(goalOf(nearer_row, g), goalOf(nearer_row, -1));
  EXPECT_NE(goalOf(nearer_row, g), g);
}

TEST(FrontierExtractor, RejectsBadParameters) {
  // The message names the parameter.
  auto expectRejected = [](const FrontierExtractorParams& p, const char* name) {
    try {
      FrontierExtractor ex(p);
      ADD_FAILURE() << name << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  };
  FrontierExtractorParams p;
  p.min_frontier_size_m = -1.0;
  expectRejected(p, "min_frontier_size");
  p = FrontierExtractorParams{};
  p.max_frontier_length_m = 0.0;
  EXPECT_THROW(FrontierExtractor{p}, std::invalid_argument);
  p = FrontierExtractorParams{};
  p.goal_search_min_clearance_m = -0.1;
  EXPECT_THROW(FrontierExtractor{p}, std::invalid_argument);
  p = FrontierExtractorParams{};
  p.goal_turn_clearance_m = -0.1;
  expectRejected(p, "goal_turn_clearance_m");
  p = FrontierExtractorParams{};
  p.goal_left_memory_cycles = -1;
  expectRejected(p, "goal_left_memory_cycles");
}

TEST(FrontierExtractor, IncrementalEqualsFullRebuildOverASequenceOfUpdates) {
  go2_frontier::SyntheticScene scene =
      go2_frontier::makeSyntheticBuilding(40.0, 30.0, 0.1, 9u, 0.2);
  OccupancyGrid map = scene.map;
  FrontierExtractor full(FrontierExtractorParams{});
  FrontierExtractor inc(FrontierExtractorParams{});
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> ux(1.0, 39.0), uy(1.0, 29.0);
  int compared = 0;
  for (int step = 0; step < 40; ++step) {
    const auto a = full.extract(map);
    const auto b = inc.extractIncremental(map);
    ASSERT_EQ(a.size(), b.size()) << "step " << step;
    for (size_t i = 0; i < a.size(); ++i) {
      ASSERT_EQ(a[i].cells, b[i].cells) << "step " << step << " cluster " << i;
      EXPECT_NEAR((a[i].centroid_m - b[i].centroid_m).norm(), 0.0, 1e-12);
    }
    compared += static_cast<int>(a.size());
    if (step == 0) {
      EXPECT_EQ(inc.lastUpdatedCells(), map.size());  // first call: full rebuild
    }
    // Next map: reveal from a random free place, sometimes forget a patch
    // (unknown again) or add an obstacle, to exercise removal and regrowth.
    const Eigen::Vector2d p(ux(rng), uy(rng));
    if (step % 5 == 3) {
      map.fillBox(p, p + Eigen::Vector2d(1.5, 1.0), OccupancyGrid::kUnknown);
    } else if (step % 5 == 4) {
      map.fillBox(p, p + Eigen::Vector2d(0.3, 2.0), 100);
    } else if (scene.truth.valueAtWorld(p) == 0) {
      go2_frontier::revealFrom(scene.truth, p, 3.0, map);
    }
  }
  EXPECT_GT(compared, 200);
  // An unchanged map re-extracts nothing (the loop changed it once more).
  inc.extractIncremental(map);
  EXPECT_GT(inc.lastUpdatedCells(), 0);
  EXPECT_LT(inc.lastUpdatedCells(), map.size() / 4);
  inc.extractIncremental(map);
  EXPECT_EQ(inc.lastUpdatedCells(), 0);
  // A different geometry is a full rebuild.
  OccupancyGrid other(100, 100, 0.1, Eigen::Vector2d::Zero(), 0);
  other.fillBox({2.0, 2.0}, {3.0, 3.0}, OccupancyGrid::kUnknown);
  const auto c = inc.extractIncremental(other);
  EXPECT_EQ(inc.lastUpdatedCells(), other.size());
  EXPECT_EQ(c.size(), full.extract(other).size());
}
