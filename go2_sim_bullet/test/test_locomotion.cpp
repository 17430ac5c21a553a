// Locomotion ladder on the full multibody: stand, walk, turn, sit, rubble, fall + recovery.
#include "go2_sim_bullet/simulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace go2_sim_bullet;

namespace {

const RobotModel& go2() {
  static const RobotModel m = RobotModel::fromUrdfFile(GO2_URDF_PATH);
  return m;
}

double tiltRad(const Eigen::Isometry3d& p) {
  return std::acos(std::clamp(p.linear()(2, 2), -1.0, 1.0));
}

double yawOf(const Eigen::Isometry3d& p) {
  return std::atan2(p.linear()(1, 0), p.linear()(0, 0));
}

}  // namespace

TEST(Locomotion, StandsStill) {
  Simulator sim(go2(), World(), SimulatorConfig());
  sim.stepFor(3.0);
  const Eigen::Isometry3d p = sim.basePose();
  EXPECT_LT(tiltRad(p), 1.0 * M_PI / 180.0);
  EXPECT_NEAR(p.translation().z(), 0.30 + 0.022, 0.015);
  EXPECT_LT(p.translation().head<2>().norm(), 0.01);
  EXPECT_EQ(sim.state(), LocomotionState::Standing);
  EXPECT_EQ(sim.fallCount(), 0u);
}

TEST(Locomotion, WalksForwardTrackingTheCommand) {
  Simulator sim(go2(), World(), SimulatorConfig());
  sim.stepFor(0.5);
  sim.setCmdVel(0.5, 0.0, 0.0);
  sim.stepFor(2.0);
  EXPECT_EQ(sim.state(), LocomotionState::Walking);
  const double x0 = sim.basePose().translation().x();
  sim.stepFor(4.0);
  const Eigen::Isometry3d p = sim.basePose();
  EXPECT_NEAR((p.translation().x() - x0) / 4.0, 0.5, 0.05);
  EXPECT_LT(std::abs(p.translation().y()), 0.3);
  EXPECT_LT(tiltRad(p), 5.0 * M_PI / 180.0);
  EXPECT_EQ(sim.fallCount(), 0u);
  // Stops stepping after the command goes to zero.
  sim.setCmdVel(0.0, 0.0, 0.0);
  sim.stepFor(2.0);
  EXPECT_EQ(sim.state(), LocomotionState::Standing);
  EXPECT_LT(sim.baseLinearVelocity().norm(), 0.05);
}

TEST(Locomotion, WalksSidewaysAndTurns) {
  Simulator sim(go2(), World(), SimulatorConfig());
  sim.setCmdVel(0.0, 0.3, 0.0);
  sim.stepFor(2.0);
  const double y0 = sim.basePose().translation().y();
  sim.stepFor(3.0);
  EXPECT_NEAR((sim.basePose().translation().y() - y0) / 3.0, 0.3, 0.06);
  sim.setCmdVel(0.0, 0.0, 1.0);
  sim.stepFor(2.0);
  double yaw = yawOf(sim.basePose()), turned = 0.0;
  for (int i = 0; i < 300; ++i) {  // 3 s
    sim.stepFor(0.01);
    const double y = yawOf(sim.basePose());
    turned += std::remainder(y - yaw, 2.0 * M_PI);
    yaw = y;
  }
  EXPECT_NEAR(turned / 3.0, 1.0, 0.15);
  EXPECT_EQ(sim.fallCount(), 0u);
}

TEST(Locomotion, SitsAndStandsUp) {
  Simulator sim(go2(), World(), SimulatorConfig());
  sim.requestSit(true);
  sim.stepFor(2.0);
  EXPECT_EQ(sim.state(), LocomotionState::Sitting);
  EXPECT_LT(sim.basePose().translation().z(), 0.2);
  sim.requestSit(false);
  sim.stepFor(2.0);
  EXPECT_EQ(sim.state(), LocomotionState::Standing);
  EXPECT_NEAR(sim.basePose().translation().z(), 0.322, 0.015);
}

TEST(Locomotion, WalksOverLowRubble) {
  World w;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> ux(0.5, 4.0), uy(-0.6, 0.6), us(0.06, 0.2), uh(0.01, 0.04);
  for (int i = 0; i < 25; ++i) {
    WorldObject o;
    o.kind = ObjectKind::Rubble;
    const double h = uh(rng);
    o.size_m = Eigen::Vector3d(us(rng), us(rng), h);
    o.centre_m = Eigen::Vector3d(ux(rng), uy(rng), 0.5 * h);
    w.objects.push_back(o);
  }
  Simulator sim(go2(), w, SimulatorConfig());
  sim.setCmdVel(0.3, 0.0, 0.0);
  sim.stepFor(16.0);
  EXPECT_EQ(sim.fallCount(), 0u);
  EXPECT_GT(sim.basePose().translation().x(), 4.0);
}

TEST(Locomotion, DetectsAFallAndRecovers) {
  SimulatorConfig c;
  c.recover_delay_s = 1.0;
  Simulator sim(go2(), World(), c);
  sim.stepFor(0.5);
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.translation() = Eigen::Vector3d(1.0, 0.0, 0.25);
  p.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  sim.setBasePose(p);  // on its side
  sim.stepFor(0.1);
  EXPECT_EQ(sim.state(), LocomotionState::Fallen);
  EXPECT_EQ(sim.fallCount(), 1u);
  sim.stepFor(1.5);
  EXPECT_NE(sim.state(), LocomotionState::Fallen);
  sim.stepFor(3.0);
  EXPECT_EQ(sim.state(), LocomotionState::Standing);
  EXPECT_LT(tiltRad(sim.basePose()), 3.0 * M_PI / 180.0);
  EXPECT_EQ(sim.fallCount(), 1u);
}

// The other fall branch: the trunk touching the ground or a rubble block is a fall even
// with a level trunk. The tilt threshold is switched off (pi), so only trunkOnGround()
// can report these falls.
TEST(Locomotion, TrunkOnGroundIsAFallWithoutTilt) {
  SimulatorConfig c;
  c.fall_tilt_rad = M_PI;  // never by tilt
  c.auto_recover = false;
  {
    Simulator sim(go2(), World(), c);
    sim.stepFor(1.0);  // standing on flat ground: the trunk is clear
    EXPECT_EQ(sim.fallCount(), 0u);
    Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
    p.translation() = Eigen::Vector3d(1.0, 0.0, 0.25);
    p.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
    sim.setBasePose(p);  // on its side: drops onto the ground
    sim.stepFor(0.5);
    EXPECT_EQ(sim.state(), LocomotionState::Fallen);
    EXPECT_EQ(sim.fallCount(), 1u);
  }
  // A tall block right under the standing trunk (between the legs): a rubble block is
  // a fall although the trunk stays level; the same block as a box is not.
  for (const ObjectKind kind : {ObjectKind::Rubble, ObjectKind::Box}) {
    World w;
    WorldObject o;
    o.kind = kind;
    o.size_m = Eigen::Vector3d(0.2, 0.08, 0.27);
    o.centre_m = Eigen::Vector3d(5.0, 5.0, 0.5 * o.size_m.z());
    o.name = "block";
    w.objects.push_back(o);
    Simulator sim(go2(), w, c);
    sim.resetRobot(5.0, 5.0, 0.0);
    sim.stepFor(0.5);
    EXPECT_LT(tiltRad(sim.basePose()), 20.0 * M_PI / 180.0);
    EXPECT_EQ(sim.fallCount(), kind == ObjectKind::Rubble ? 1u : 0u)
        << (kind == ObjectKind::Rubble ? "rubble" : "box");
  }
}

TEST(Locomotion, LinkPosesFollowTheBase) {
  Simulator sim(go2(), World(), SimulatorConfig());
  sim.resetRobot(2.0, 3.0, 1.0);
  const Eigen::Isometry3d cam = sim.linkPose("camera_link");
  const Eigen::Isometry3d base = sim.basePose();
  EXPECT_TRUE(
      (base.inverse() * cam).translation().isApprox(Eigen::Vector3d(0.326, 0, 0.043), 1e-9));
  const int foot = go2().linkIndex("FL_foot");
  const Eigen::Isometry3d fk = base * go2().linkPoseInRoot(foot, sim.jointPositions());
  EXPECT_TRUE(sim.linkPose("FL_foot").isApprox(fk, 1e-9));
  EXPECT_LT(sim.linkPose("FL_foot").translation().z(), 0.05);  // standing: the foot is down
  EXPECT_THROW(sim.linkPose("no_such_link"), std::out_of_range);
  EXPECT_EQ(sim.jointNames().size(), 12u);
}

TEST(Locomotion, DeterministicForTheSameInputs) {
  Simulator a(go2(), World(), SimulatorConfig()), b(go2(), World(), SimulatorConfig());
  for (Simulator* s : {&a, &b}) {
    s->setCmdVel(0.4, 0.1, 0.3);
    s->stepFor(3.0);
  }
  EXPECT_TRUE(a.basePose().isApprox(b.basePose(), 1e-12));
}
