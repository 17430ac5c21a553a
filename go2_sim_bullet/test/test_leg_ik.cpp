// Leg inverse kinematics: round trip, Jacobian, workspace clamping, and the model geometry.
#include "go2_sim_bullet/leg_ik.h"
#include "go2_sim_bullet/robot_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace go2_sim_bullet;

TEST(LegIk, RoundTripOverTheWorkspace) {
  for (double side : {1.0, -1.0}) {
    LegGeometry g;
    g.hip_m = Eigen::Vector3d(0.1934, side * 0.0465, 0.0);
    g.lateral_m = side * 0.0955;
    const LegIk ik(g);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> hip(-0.6, 0.6), thigh(-0.5, 1.8), calf(-2.6, -0.9);
    for (int i = 0; i < 2000; ++i) {
      const Eigen::Vector3d q(hip(rng), thigh(rng), calf(rng));
      // The IK keeps the foot below the hip (the walking workspace).
      if (-0.213 * (std::cos(q[1]) + std::cos(q[1] + q[2])) > -0.05) {
        continue;
      }
      const Eigen::Vector3d p = ik.forward(q);
      Eigen::Vector3d q2;
      ASSERT_TRUE(ik.inverse(p, &q2));
      EXPECT_NEAR((ik.forward(q2) - p).norm(), 0.0, 1e-9);
      EXPECT_NEAR((q2 - q).norm(), 0.0, 1e-6) << q.transpose();
    }
  }
}

TEST(LegIk, ForwardMatchesUrdfKinematics) {
  const RobotModel m = RobotModel::fromUrdfFile(GO2_URDF_PATH);
  LegGeometry g;
  g.hip_m = Eigen::Vector3d(-0.1934, -0.0465, 0.0);  // RR
  g.lateral_m = -0.0955;
  const LegIk ik(g);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(12);
  const Eigen::Vector3d ql(0.2, 0.9, -1.6);
  const char* names[3] = {"RR_hip_joint", "RR_thigh_joint", "RR_calf_joint"};
  for (int k = 0; k < 3; ++k) {
    q[m.joints()[m.jointIndex(names[k])].actuated_index] = ql[k];
  }
  const Eigen::Vector3d foot = m.linkPoseInRoot(m.linkIndex("RR_foot"), q).translation();
  EXPECT_NEAR((ik.forward(ql) - foot).norm(), 0.0, 1e-9);
}

TEST(LegIk, JacobianMatchesFiniteDifferences) {
  LegGeometry g;
  g.hip_m = Eigen::Vector3d(0.1934, 0.0465, 0.0);
  const LegIk ik(g);
  const Eigen::Vector3d q(0.3, 0.7, -1.4);
  const Eigen::Matrix3d J = ik.jacobian(q);
  for (int k = 0; k < 3; ++k) {
    Eigen::Vector3d dq = Eigen::Vector3d::Zero();
    dq[k] = 1e-6;
    const Eigen::Vector3d col = (ik.forward(q + dq) - ik.forward(q - dq)) / 2e-6;
    EXPECT_NEAR((J.col(k) - col).norm(), 0.0, 1e-6);
  }
}

TEST(LegIk, UnreachableTargetIsClampedAndReported) {
  const LegIk ik{LegGeometry()};
  Eigen::Vector3d q;
  EXPECT_FALSE(ik.inverse(Eigen::Vector3d(0.0, 0.0955, -0.6), &q));  // longer than the leg
  EXPECT_NEAR(q[2], 0.0, 1e-9);                                      // fully stretched
  EXPECT_TRUE(std::isfinite(q[0]) && std::isfinite(q[1]));
}
