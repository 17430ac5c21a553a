// Collision counting of the simulator core: contacts of non-foot robot links with world
// objects are counted as events; the ground, rubble and feet are not.
#include "go2_sim_bullet/simulator.h"

#include <gtest/gtest.h>

using namespace go2_sim_bullet;

namespace {

const RobotModel& go2() {
  static const RobotModel m = RobotModel::fromUrdfFile(GO2_URDF_PATH);
  return m;
}

WorldObject box(ObjectKind kind, double x, double y, double z, double sx, double sy, double sz) {
  WorldObject o;
  o.kind = kind;
  o.shape = Shape::Box;
  o.centre_m = Eigen::Vector3d(x, y, z);
  o.size_m = Eigen::Vector3d(sx, sy, sz);
  return o;
}

// A wall across the x axis whose near face is at x = face_x.
World wallAhead(double face_x) {
  World w;
  w.min_x_m = -5;
  w.min_y_m = -5;
  w.max_x_m = 5;
  w.max_y_m = 5;
  w.objects.push_back(box(ObjectKind::Wall, face_x + 0.1, 0.0, 1.0, 0.2, 4.0, 2.0));
  w.objects.back().name = "wall_ahead";
  return w;
}

}  // namespace

TEST(Collisions, NoneWhenStandingOrWalkingInTheOpen) {
  Simulator sim(go2(), wallAhead(8.0), SimulatorConfig());
  sim.stepFor(1.0);
  sim.setCmdVel(0.5, 0.0, 0.3);
  sim.stepFor(4.0);
  EXPECT_EQ(sim.collisionCount(), 0u);
  EXPECT_EQ(sim.fallCount(), 0u);
}

TEST(Collisions, WalkingIntoAWallCounts) {
  Simulator sim(go2(), wallAhead(1.0), SimulatorConfig());
  sim.stepFor(0.5);
  EXPECT_EQ(sim.collisionCount(), 0u);
  sim.setCmdVel(0.5, 0.0, 0.0);
  sim.stepFor(4.0);
  EXPECT_GE(sim.collisionCount(), 1u);
  // Each counted event says when, what and where: the wall's face, ahead of the start.
  const auto& events = sim.collisionEvents();
  ASSERT_EQ(events.size(), sim.collisionCount());
  EXPECT_EQ(events[0].object, "wall_ahead");
  EXPECT_FALSE(events[0].robot_part.empty());
  EXPECT_GT(events[0].t_s, 0.5);
  EXPECT_NEAR(events[0].point_world.x(), 1.0, 0.05);
}

TEST(Collisions, StandingNextToAWallWithoutTouchingDoesNotCount) {
  // The nose of the trunk (0.188 m ahead of base) stays 5 cm short of the wall.
  Simulator sim(go2(), wallAhead(0.30), SimulatorConfig());
  sim.stepFor(2.0);
  EXPECT_EQ(sim.collisionCount(), 0u);
}

TEST(Collisions, RubbleIsNotACollision) {
  World w;
  w.min_x_m = -5;
  w.min_y_m = -5;
  w.max_x_m = 5;
  w.max_y_m = 5;
  for (int i = 0; i < 12; ++i) {
    for (int j = -2; j <= 2; ++j) {
      w.objects.push_back(box(ObjectKind::Rubble, 0.6 + 0.25 * i, 0.2 * j + 0.05 * (i % 2), 0.015,
                              0.12, 0.10, 0.03));
    }
  }
  Simulator sim(go2(), w, SimulatorConfig());
  sim.stepFor(0.5);
  sim.setCmdVel(0.4, 0.0, 0.0);
  sim.stepFor(6.0);
  EXPECT_GT(sim.basePose().translation().x(), 1.5);  // it walked over the blocks
  EXPECT_EQ(sim.collisionCount(), 0u);
}

TEST(Collisions, FeetOnALowBoxAreNotACollision) {
  // A 2 cm plate (a box, not rubble) across the path: the feet step onto it.
  World w;
  w.min_x_m = -5;
  w.min_y_m = -5;
  w.max_x_m = 5;
  w.max_y_m = 5;
  w.objects.push_back(box(ObjectKind::Box, 1.5, 0.0, 0.01, 1.6, 1.0, 0.02));
  Simulator sim(go2(), w, SimulatorConfig());
  sim.stepFor(0.5);
  sim.setCmdVel(0.4, 0.0, 0.0);
  sim.stepFor(7.0);
  EXPECT_GT(sim.basePose().translation().x(), 2.3);  // walked onto and off the plate
  EXPECT_EQ(sim.fallCount(), 0u);
  EXPECT_EQ(sim.collisionCount(), 0u);
}

TEST(Collisions, RigidBaseSlidingAlongAWallCountsOnce) {
  SimulatorConfig c;
  c.rigid_base = true;
  Simulator sim(go2(), wallAhead(1.0), c);
  sim.setCmdVel(0.4, 0.0, 0.0);
  sim.stepFor(3.0);  // reaches the wall (rigid footprint 0.30 m ahead of base) and pushes
  EXPECT_EQ(sim.collisionCount(), 1u);
  sim.stepFor(2.0);  // keeps pressing: the same contact, no new event
  EXPECT_EQ(sim.collisionCount(), 1u);
  sim.setCmdVel(-0.4, 0.0, 0.0);
  sim.stepFor(1.0);
  sim.setCmdVel(0.4, 0.0, 0.0);
  sim.stepFor(2.0);  // a second approach is a second event
  EXPECT_EQ(sim.collisionCount(), 2u);
}
