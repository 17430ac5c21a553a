// ObstacleField: filtering of lidar points, the swept footprint, clearance, open directions.
#include "go2_control/obstacle_field.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace go2_control;

namespace {

ObstacleScan scanOf(const std::vector<Eigen::Vector3f>& pts, const Pose2D& pose = Pose2D()) {
  ObstacleScan s;
  s.base_pose = pose;
  for (const auto& p : pts) {
    s.points.push_back({p.x(), p.y(), p.z(), 0.5f});
  }
  return s;
}

}  // namespace

TEST(ObstacleField, DropsMissesNonFiniteAndPointsOutsideTheHeightBand) {
  ControllerConfig c;
  ObstacleField f(c);
  ObstacleScan s = scanOf({{1.0f, 0.0f, 0.0f},    // obstacle at base height
                           {1.0f, 0.5f, -0.30f},  // ground (2 cm above it)
                           {1.0f, -0.5f, 1.2f},   // above the band
                           {5.0f, 0.0f, 0.0f}});  // beyond obstacle_max_range_m
  s.points.push_back({2.0f, 0.0f, 0.0f, 0.0f});   // a miss
  s.points.push_back({NAN, 0.0f, 0.0f, 1.0f});    // bad
  ControllerStats st;
  f.addScan(s, &st);
  f.setRobotPose(Pose2D());
  ASSERT_EQ(f.localPoints().size(), 1u);
  EXPECT_NEAR(f.localPoints()[0].x(), 1.0, 1e-6);
  EXPECT_EQ(st.misses_dropped, 1u);
  EXPECT_EQ(st.non_finite_points, 1u);
}

TEST(ObstacleField, PointsStayFixedInMapWhileTheRobotMoves) {
  ControllerConfig c;
  ObstacleField f(c);
  f.addScan(scanOf({{1.0f, 0.0f, 0.0f}}, Pose2D{2.0, 1.0, M_PI / 2}), nullptr);  // at (2, 2)
  EXPECT_EQ(f.countNear(2.0, 2.0, 0.05), 1);
  f.setRobotPose(Pose2D{2.0, 0.0, 0.0});
  ASSERT_EQ(f.localPoints().size(), 1u);
  EXPECT_NEAR(f.localPoints()[0].x(), 0.0, 1e-9);
  EXPECT_NEAR(f.localPoints()[0].y(), 2.0, 1e-9);
}

TEST(ObstacleField, MemoryKeepsTheLastScans) {
  ControllerConfig c;
  c.obstacle_memory_scans = 2;
  c.obstacle_near_memory_m = 0.0;  // the scans alone (NearMemoryKeeps... below)
  ObstacleField f(c);
  for (int i = 0; i < 4; ++i) {
    f.addScan(scanOf({{1.0f + 0.5f * i, 0.0f, 0.0f}}), nullptr);
  }
  EXPECT_EQ(f.mapPointCount(), 2u);
  EXPECT_EQ(f.countNear(1.0, 0.0, 0.1), 0);
  EXPECT_EQ(f.countNear(2.5, 0.0, 0.1), 1);
}

TEST(ObstacleField, NearMemoryKeepsALowObstacleThatLeftTheLidarsView) {
  // medium:12: a lying victim (0.25 m high) beside the robot is below the lidar's lowest
  // ray; after obstacle_memory_scans scans without it the robot walked into it (102
  // contact events in one mission). With the near memory it stays until the robot is away.
  ControllerConfig c;
  c.obstacle_memory_scans = 2;
  c.obstacle_near_memory_m = 1.0;
  ObstacleField f(c);
  f.addScan(scanOf({{0.5f, 0.3f, 0.0f}, {2.0f, 0.0f, 0.0f}}), nullptr);
  for (int i = 0; i < 3; ++i) {
    f.addScan(scanOf({}), nullptr);  // out of view
  }
  f.setRobotPose(Pose2D());
  ASSERT_EQ(f.localPoints().size(), 1u) << "the near point stays, the far one (2 m) is gone";
  EXPECT_NEAR(f.localPoints()[0].x(), 0.5, 1e-6);
  EXPECT_NEAR(f.localPoints()[0].y(), 0.3, 1e-6);
  f.addScan(scanOf({{0.5f, 0.3f, 0.0f}}), nullptr);  // seen again: one point per cell
  for (int i = 0; i < 3; ++i) {
    f.addScan(scanOf({}), nullptr);
  }
  f.setRobotPose(Pose2D());
  EXPECT_EQ(f.localPoints().size(), 1u);
  f.setRobotPose(Pose2D{2.0, 0.0, 0.0});  // walked away: back in view, forgotten
  EXPECT_TRUE(f.localPoints().empty());
  f.setRobotPose(Pose2D());
  EXPECT_TRUE(f.localPoints().empty());

  c.obstacle_near_memory_m = 0.0;  // off: only the last scans
  ObstacleField g(c);
  g.addScan(scanOf({{0.5f, 0.3f, 0.0f}}), nullptr);
  for (int i = 0; i < 2; ++i) {
    g.addScan(scanOf({}), nullptr);
  }
  g.setRobotPose(Pose2D());
  EXPECT_TRUE(g.localPoints().empty());
}

TEST(ObstacleField, NearMemoryBeyondTheRangeObeysTheRange) {
  // obstacle_near_memory_m may exceed obstacle_max_range_m: a remembered point is a local
  // point only while within the range, as a scan point is.
  ControllerConfig c;
  c.obstacle_memory_scans = 1;
  c.obstacle_max_range_m = 1.0;
  c.obstacle_near_memory_m = 2.0;
  ObstacleField f(c);
  f.addScan(scanOf({{0.8f, 0.0f, 0.0f}}), nullptr);
  f.addScan(scanOf({}), nullptr);  // out of view: remembered
  f.setRobotPose(Pose2D());
  ASSERT_EQ(f.localPoints().size(), 1u);
  f.setRobotPose(Pose2D{-0.5, 0.0, 0.0});  // 1.3 m away: beyond the range
  EXPECT_TRUE(f.localPoints().empty());
}

TEST(ObstacleField, SweptFootprintFindsTheFirstContact) {
  ControllerConfig c;  // footprint 0.70 x 0.36, front face at x = 0.35
  ObstacleField f(c);
  f.addScan(scanOf({{1.0f, 0.0f, 0.0f}}), nullptr);
  f.setRobotPose(Pose2D());
  // The padded front face (0.40) reaches x = 1.0 after 0.6 m: not within 0.5 m.
  EXPECT_TRUE(std::isinf(f.firstContactDistance({0.5, 0, 0}, 0.5, 0.03, 0.05)));
  EXPECT_NEAR(f.firstContactDistance({0.5, 0, 0}, 2.0, 0.03, 0.05), 0.6, 0.031);
  EXPECT_NEAR(f.firstContactDistance({0.1, 0, 0}, 2.0, 0.03, 0.05), 0.6, 0.031);  // speed-free
  // Moving away or sideways past it: no contact.
  EXPECT_TRUE(std::isinf(f.firstContactDistance({-0.5, 0, 0}, 2.0, 0.03, 0.05)));
  EXPECT_TRUE(std::isinf(f.firstContactDistance({0.0, 0.4, 0}, 2.0, 0.03, 0.05)));
  // A point beside the trunk blocks turning in place only if the corner sweeps it.
  ObstacleField g(c);
  g.addScan(scanOf({{0.30f, 0.26f, 0.0f}}), nullptr);
  g.setRobotPose(Pose2D());
  EXPECT_TRUE(std::isfinite(g.firstContactDistance({0, 0, 1.0}, 1.0, 0.03, 0.05)));
  EXPECT_TRUE(std::isinf(g.firstContactDistance({0.5, 0, 0}, 1.0, 0.03, 0.05)));
}

TEST(ObstacleField, APointAlreadyInsideOnlyBlocksMotionDeeperIntoIt) {
  ControllerConfig c;
  ObstacleField f(c);
  f.addScan(scanOf({{0.38f, 0.0f, 0.0f}}), nullptr);  // inside the padded front
  f.setRobotPose(Pose2D());
  EXPECT_NEAR(f.firstContactDistance({0.3, 0, 0}, 1.0, 0.03, 0.05), 0.03, 1e-9);
  EXPECT_TRUE(std::isinf(f.firstContactDistance({-0.3, 0, 0}, 1.0, 0.03, 0.05)));
}

TEST(ObstacleField, ClearanceAheadAndFreeRanges) {
  ControllerConfig c;
  ObstacleField f(c);
  f.addScan(scanOf({{1.35f, 0.1f, 0.0f}, {0.0f, 0.8f, 0.0f}, {-1.0f, 0.0f, 0.0f}}), nullptr);
  f.setRobotPose(Pose2D());
  EXPECT_NEAR(f.clearanceAhead(0.1), 1.0, 1e-6);  // 1.35 - front face 0.35
  EXPECT_NEAR(f.clearanceAhead(0.1, true), 0.65, 1e-6);
  const auto free = f.freeRanges(4, 2.0, 0.05);  // -pi, -pi/2, 0, pi/2
  ASSERT_EQ(free.size(), 4u);
  EXPECT_LT(free[0], 1.0);         // behind: the point at x = -1
  EXPECT_DOUBLE_EQ(free[1], 2.0);  // right: open
  EXPECT_LT(free[2], 1.35);        // ahead
  EXPECT_LT(free[3], 0.8);         // left
}
