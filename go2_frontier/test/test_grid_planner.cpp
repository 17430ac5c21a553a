// GridPlanner and DistanceField on small grids with known distances.
#include <go2_frontier/distance_field.h>
#include <go2_frontier/grid_planner.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "synthetic_building.h"

using go2_frontier::DistanceField;
using go2_frontier::GridPlanner;
using go2_frontier::GridPlannerParams;
using go2_frontier::OccupancyGrid;

TEST(DistanceField, ExactEuclideanToSingleObstacle) {
  OccupancyGrid map(20, 20, 0.1, Eigen::Vector2d::Zero(), 0);
  map.at(5, 5) = 100;
  DistanceField df;
  df.compute(map, 50);
  EXPECT_FLOAT_EQ(df.distance_m(map.index(5, 5)), 0.0f);
  EXPECT_NEAR(df.distance_m(map.index(8, 9)), 0.5, 1e-6);  // 3-4-5 triangle
  EXPECT_NEAR(df.distance_m(map.index(5, 15)), 1.0, 1e-6);
}

TEST(DistanceField, NoObstacleIsInfinite) {
  OccupancyGrid map(10, 10, 0.1, Eigen::Vector2d::Zero(), OccupancyGrid::kUnknown);
  DistanceField df;
  df.compute(map, 50);
  EXPECT_TRUE(std::isinf(df.distance_m(0)));
}

TEST(GridPlanner, DijkstraMatchesOctileDistanceOnOpenGrid) {
  OccupancyGrid map(50, 50, 0.1, Eigen::Vector2d::Zero(), 0);
  GridPlanner planner(GridPlannerParams{});
  planner.setMap(map);
  ASSERT_TRUE(planner.computeDistancesFrom(map.cellCenter(10, 10)));
  EXPECT_NEAR(planner.distance_m(map.index(40, 10)), 3.0, 1e-9);
  EXPECT_NEAR(planner.distance_m(map.index(30, 30)), 20 * std::sqrt(2.0) * 0.1, 1e-9);
}

TEST(GridPlanner, AStarGoesAroundTheWallAndMatchesDijkstra) {
  OccupancyGrid map(60, 60, 0.1, Eigen::Vector2d::Zero(), 0);
  map.fillBox({3.0, 0.0}, {3.2, 4.5}, 100);  // wall with a gap above y = 4.5
  GridPlannerParams p;
  p.robot_radius_m = 0.2;
  p.path_inflation_cost_weight = p.inflation_cost_weight;  // A* on the scoring's cost
  GridPlanner planner(p);
  planner.setMap(map);
  ASSERT_TRUE(planner.computeDistancesFrom({1.05, 1.05}));  // a cell centre: no start offset
  int gx = 0, gy = 0;
  ASSERT_TRUE(map.worldToCell({5.0, 1.0}, gx, gy));
  const int goal = map.index(gx, gy);
  double length = 0.0;
  const auto path = planner.planAStar(planner.startCell(), goal, &length);
  ASSERT_FALSE(path.empty());
  EXPECT_GT(length, 7.0);  // straight line is 4 m; the detour over y = 4.7 is ~ 8 m
  EXPECT_NEAR(length, planner.distance_m(goal), 1e-6);
  EXPECT_NEAR(planner.pathLength_m(path), length, 1e-6);
  for (int c : path) {
    EXPECT_TRUE(planner.traversable(c));
    EXPECT_GT(planner.distanceField().distance_m(c), 0.2f);
  }
  const auto tree = planner.treePath(goal);
  EXPECT_NEAR(planner.pathLength_m(tree), length, 1e-6);
}

TEST(GridPlanner, InflationBlocksCellsWithinRobotRadius) {
  OccupancyGrid map(40, 40, 0.1, Eigen::Vector2d::Zero(), 0);
  map.fillBox({2.0, 0.0}, {2.1, 4.0}, 100);
  GridPlannerParams p;
  p.robot_radius_m = 0.3;
  GridPlanner planner(p);
  planner.setMap(map);
  int x = 0, y = 0;
  ASSERT_TRUE(map.worldToCell({1.85, 2.0}, x, y));  // 0.15 m from the wall
  EXPECT_FALSE(planner.traversable(map.index(x, y)));
  ASSERT_TRUE(map.worldToCell({1.55, 2.0}, x, y));  // 0.45 m
  EXPECT_TRUE(planner.traversable(map.index(x, y)));
  // Unknown cells are not traversable unless allowed.
  map.at(5, 5) = OccupancyGrid::kUnknown;
  planner.setMap(map);
  EXPECT_FALSE(planner.traversable(map.index(5, 5)));
}

TEST(GridPlanner, RobotInsideInflationStartsFromNearestFreeCell) {
  OccupancyGrid map(40, 40, 0.1, Eigen::Vector2d::Zero(), 0);
  map.fillBox({2.0, 0.0}, {2.1, 4.0}, 100);
  GridPlannerParams p;
  p.robot_radius_m = 0.3;
  GridPlanner planner(p);
  planner.setMap(map);
  ASSERT_TRUE(planner.computeDistancesFrom({1.85, 2.0}));
  EXPECT_TRUE(planner.traversable(planner.startCell()));
  EXPECT_NEAR(planner.distance_m(planner.startCell()), 0.2, 0.06);  // offset to the free cell
}

TEST(GridPlanner, EnclosedRobotAndUnreachableGoal) {
  OccupancyGrid map(40, 40, 0.1, Eigen::Vector2d::Zero(), 100);
  map.fillBox({0.5, 0.5}, {1.5, 1.5}, 0);
  map.fillBox({2.5, 2.5}, {3.5, 3.5}, 0);
  GridPlannerParams p;
  p.robot_radius_m = 0.1;
  GridPlanner planner(p);
  planner.setMap(map);
  ASSERT_TRUE(planner.computeDistancesFrom({1.0, 1.0}));
  int gx = 0, gy = 0;
  ASSERT_TRUE(map.worldToCell({3.0, 3.0}, gx, gy));
  EXPECT_TRUE(std::isinf(planner.distance_m(map.index(gx, gy))));
  EXPECT_TRUE(planner.planAStar(planner.startCell(), map.index(gx, gy), nullptr).empty());
  EXPECT_FALSE(planner.computeDistancesFrom({0.1, 3.9}));  // inside the rock, nothing near
}

TEST(GridPlanner, RejectsBadParameters) {
  GridPlannerParams p;
  p.robot_radius_m = -0.1;
  try {
    GridPlanner planner(p);
    FAIL() << "negative radius accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("robot_radius_m"), std::string::npos);
  }
  p.robot_radius_m = std::nan("");
  EXPECT_THROW(GridPlanner{p}, std::invalid_argument);
}

TEST(GridPlanner, ThePlansWeightKeepsItOffTheCornerAndLeavesDAlone) {
  // Around the end of a wall: the plan with path_inflation_cost_weight 3 passes the
  // corner farther out than the cheapest path of the scoring (weight 1); D is the same.
  OccupancyGrid map(60, 50, 0.1, Eigen::Vector2d::Zero(), 0);
  map.fillBox({3.0, 0.0}, {3.2, 2.0}, 100);
  auto plan = [&](double path_weight, double* min_clearance, double* d) {
    GridPlannerParams p;
    p.path_inflation_cost_weight = path_weight;
    GridPlanner planner(p);
    planner.setMap(map);
    EXPECT_TRUE(planner.computeDistancesFrom({1.05, 1.05}));
    const int goal = map.index(50, 10);
    double length = 0.0;
    const auto path = planner.planAStar(planner.startCell(), goal, &length);
    EXPECT_FALSE(path.empty());
    *min_clearance = 1e9;
    for (int c : path)
      *min_clearance = std::min(*min_clearance, double(planner.distanceField().distance_m(c)));
    *d = planner.distance_m(goal);
    return length;
  };
  double clear1 = 0.0, clear3 = 0.0, d1 = 0.0, d3 = 0.0;
  const double len1 = plan(1.0, &clear1, &d1);
  const double len3 = plan(3.0, &clear3, &d3);
  EXPECT_GT(clear3, clear1 + 0.05);
  EXPECT_GE(len3, len1 - 1e-9);
  EXPECT_NEAR(len1, d1, 1e-9);  // weight 1: the plan is the scoring's cheapest path
  EXPECT_DOUBLE_EQ(d1, d3);
  GridPlannerParams bad;
  bad.path_inflation_cost_weight = -1.0;
  EXPECT_THROW(GridPlanner{bad}, std::invalid_argument);
}

TEST(GridPlanner, BucketDijkstraIsExactAgainstAStarOnTheBuilding) {
  const auto scene = go2_frontier::makeSyntheticBuilding(40.0, 30.0, 0.1, 3u, 0.6);
  GridPlannerParams same;
  same.path_inflation_cost_weight = same.inflation_cost_weight;  // A* on the scoring's cost
  GridPlanner planner(same);
  planner.setMap(scene.map);
  const Eigen::Vector2d robot = scene.map.cellCenter(scene.map.index(
      static_cast<int>(scene.robot_m.x() / 0.1), static_cast<int>(scene.robot_m.y() / 0.1)));
  ASSERT_TRUE(planner.computeDistancesFrom(robot));
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> cell(0, scene.map.size() - 1);
  int checked = 0;
  for (int i = 0; i < 20000 && checked < 60; ++i) {
    const int c = cell(rng);
    if (!std::isfinite(planner.distance_m(c))) {
      continue;
    }
    double length = 0.0;
    ASSERT_FALSE(planner.planAStar(planner.startCell(), c, &length).empty());
    EXPECT_NEAR(planner.distance_m(c), length, 1e-9);
    ++checked;
  }
  EXPECT_EQ(checked, 60);
}
