// URDF -> btMultiBody builder: joints, masses, limits, sensor links, link kinematics.
#include "go2_sim_bullet/robot_model.h"
#include "go2_sim_bullet/urdf_builder.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <memory>

using namespace go2_sim_bullet;

namespace {

struct BulletWorld {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
};

RobotModel go2() {
  return RobotModel::fromUrdfFile(GO2_URDF_PATH);
}

}  // namespace

TEST(UrdfBuilder, TwelveActuatedJointsAndMassEqualsUrdf) {
  const RobotModel m = go2();
  EXPECT_EQ(m.numActuated(), 12);
  EXPECT_NEAR(m.totalMassKg(), 6.921 + 4 * (0.678 + 1.152 + 0.154 + 0.04), 1e-9);
  BulletWorld w;
  auto robot = buildMultiBody(m, w.world, MultibodyBuildOptions());
  EXPECT_EQ(robot->numJoints(), 12);
  EXPECT_EQ(robot->numMultibodyLinks(), 12);            // feet and sensor links merged
  EXPECT_NEAR(robot->massKg(), m.totalMassKg(), 1e-5);  // Bullet is single precision
  for (int i = 0; i < 12; ++i) {
    EXPECT_EQ(robot->multibody()->getLink(robot->multibodyLinkOfJoint(i)).m_jointType,
              btMultibodyLink::eRevolute);
  }
}

TEST(UrdfBuilder, LimitsAndEffortsFromUrdf) {
  const RobotModel m = go2();
  const auto& j = m.joints()[m.jointIndex("FL_thigh_joint")];
  EXPECT_DOUBLE_EQ(j.lower_rad, -1.5708);
  EXPECT_DOUBLE_EQ(j.upper_rad, 3.4907);
  const auto& r = m.joints()[m.jointIndex("RR_thigh_joint")];
  EXPECT_DOUBLE_EQ(r.lower_rad, -0.5236);
  EXPECT_DOUBLE_EQ(r.upper_rad, 4.5379);
  EXPECT_DOUBLE_EQ(m.joints()[m.jointIndex("FR_calf_joint")].effort_nm, 45.43);
  EXPECT_DOUBLE_EQ(m.joints()[m.jointIndex("RL_hip_joint")].effort_nm, 23.7);
  // Limits are enforced: a huge torque on a calf stops at its limit.
  BulletWorld w;
  w.world.setGravity(btVector3(0, 0, 0));
  auto robot = buildMultiBody(m, w.world, MultibodyBuildOptions());
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation().z() = 1.0;  // in the air, nothing to hit
  Eigen::VectorXd q = Eigen::VectorXd::Zero(12);
  const int calf = m.joints()[m.jointIndex("FL_calf_joint")].actuated_index;
  q[calf] = -1.5;
  robot->resetState(pose, q);
  for (int i = 0; i < 500; ++i) {
    Eigen::VectorXd tau = Eigen::VectorXd::Zero(12);
    tau[calf] = 3.0;  // drives the calf towards +, its upper limit is -0.83776
    robot->addJointTorques(tau);
    w.world.stepSimulation(0.001, 0, 0.001);
  }
  EXPECT_LT(robot->jointPositions()[calf], -0.83776 + 0.03);
  EXPECT_GT(robot->jointPositions()[calf], -1.2);
}

TEST(UrdfBuilder, MultibodyKinematicsMatchUrdfKinematics) {
  const RobotModel m = go2();
  BulletWorld w;
  auto robot = buildMultiBody(m, w.world, MultibodyBuildOptions());
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(1.0, 2.0, 0.5);
  pose.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Eigen::VectorXd q(12);
  for (int i = 0; i < 12; ++i) {
    q[i] = 0.1 * i - (i % 3 == 2 ? 2.0 : 0.0);
  }
  robot->resetState(pose, q);
  EXPECT_TRUE(robot->basePose().isApprox(pose, 1e-6));
  EXPECT_TRUE(robot->jointPositions().isApprox(q, 1e-6));
  // The calf collider (COM frame) agrees with the URDF FK of the calf + its COM.
  const int fl_calf = m.linkIndex("FL_calf");
  const int j = m.joints()[m.jointIndex("FL_calf_joint")].actuated_index;
  const btMultiBody* mb = robot->multibody();
  const btVector3 c =
      mb->getLink(robot->multibodyLinkOfJoint(j)).m_collider->getWorldTransform().getOrigin();
  const Eigen::Isometry3d calf = pose * m.linkPoseInRoot(fl_calf, q);
  // Merged COM of calf + foot, in the calf frame.
  const Eigen::Vector3d com =
      (0.154 * Eigen::Vector3d(0.00548, 0, -0.115) + 0.04 * Eigen::Vector3d(0, 0, -0.213)) / 0.194;
  EXPECT_NEAR((Eigen::Vector3d(c.x(), c.y(), c.z()) - calf * com).norm(), 0.0, 1e-6);
}

TEST(UrdfBuilder, SensorLinksExistOnTheHead) {
  const RobotModel m = go2();
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(12);
  for (const char* name : {"lidar_link", "camera_link", "camera_optical_frame", "imu_link"}) {
    ASSERT_GE(m.linkIndex(name), 0) << name;
  }
  EXPECT_GT(m.linkPoseInRoot(m.linkIndex("camera_link"), q).translation().x(), 0.3);
  EXPECT_GT(m.linkPoseInRoot(m.linkIndex("lidar_link"), q).translation().z(), 0.057);
  // Optical frame: z forward (base x), x right (base -y).
  const Eigen::Matrix3d r = m.linkPoseInRoot(m.linkIndex("camera_optical_frame"), q).linear();
  EXPECT_TRUE(r.col(2).isApprox(Eigen::Vector3d::UnitX(), 1e-6));
  EXPECT_TRUE(r.col(0).isApprox(-Eigen::Vector3d::UnitY(), 1e-6));
}

TEST(UrdfBuilder, RejectsBadUrdf) {
  EXPECT_THROW(RobotModel::fromUrdfString("<robot name='x'><link", "bad.urdf"), std::runtime_error);
  const std::string prismatic =
      "<robot name='r'><link name='a'><inertial><mass value='1'/><inertia ixx='1' ixy='0' "
      "ixz='0' iyy='1' iyz='0' izz='1'/></inertial></link><link name='b'/>"
      "<joint name='j' type='prismatic'><parent link='a'/><child link='b'/>"
      "<limit lower='0' upper='1' effort='1' velocity='1'/></joint></robot>";
  try {
    RobotModel::fromUrdfString(prismatic, "p.urdf");
    FAIL() << "prismatic joint accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("p.urdf"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("'j'"), std::string::npos);
  }
}
