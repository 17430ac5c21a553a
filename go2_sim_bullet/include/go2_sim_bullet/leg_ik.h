// Kinematics of one Go2 leg: hip roll (about x), thigh and calf pitch (about y),
// lateral hip-to-thigh offset, foot at the end of the calf. Positions in the base frame.
// Joint sign convention as in the URDF: positive thigh angle swings the foot backward,
// calf angles are negative (knee bent backward).
#pragma once

#include <Eigen/Core>

namespace go2_sim_bullet {

struct LegGeometry {
  Eigen::Vector3d hip_m = Eigen::Vector3d::Zero();  // hip joint in the base frame
  double lateral_m = 0.0955;                        // signed: + left legs, - right legs
  double thigh_m = 0.213;
  double calf_m = 0.213;
};

class LegIk {
 public:
  explicit LegIk(const LegGeometry& g = LegGeometry()) : g_(g) {}
  const LegGeometry& geometry() const { return g_; }

  // Foot centre in the base frame for joint angles q = (hip, thigh, calf).
  Eigen::Vector3d forward(const Eigen::Vector3d& q) const;
  // Joint angles putting the foot at p (base frame). Unreachable targets are clamped to
  // the workspace (returns false then); the knee always bends backward (calf < 0).
  bool inverse(const Eigen::Vector3d& p_m, Eigen::Vector3d* q) const;
  // d forward / d q (3x3, base frame).
  Eigen::Matrix3d jacobian(const Eigen::Vector3d& q) const;

 private:
  LegGeometry g_;
};

}  // namespace go2_sim_bullet
