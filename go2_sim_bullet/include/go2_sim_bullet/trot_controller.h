// Sport-mode style locomotion for the Go2: a velocity command (vx, vy, wz) drives a trot
// (diagonal pairs, gait clock, Raibert foot placement, swing trajectories) planned in the
// yaw-aligned horizontal frame, leg IK, and joint PD with gravity feed-forward (J^T f) for
// stance legs. Feet are planned in the base frame as if the trunk were level (no
// roll/pitch correction: R_rp is the identity), so legs of equal length keep the trunk
// parallel to the ground under it and at the target height; there is no attitude
// feedback beyond that (roll and pitch disturbances are only damped by the joint PD).
// update() runs at the control rate, torques() at the physics rate.
#pragma once

#include "go2_sim_bullet/leg_ik.h"
#include "go2_sim_bullet/robot_model.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <vector>

namespace go2_sim_bullet {

struct TrotParams {
  double body_height_m = 0.30;   // base origin above the feet, standing and walking
  double sit_height_m = 0.15;    // base origin above the feet when sitting
  double height_rate_mps = 0.2;  // stand up / sit down speed
  double period_s = 0.40;        // full trot cycle
  double duty = 0.5;             // stance fraction of the cycle
  double swing_height_m = 0.08;
  double swing_height_rough_m = 0.10;  // on rough ground (see rough_height_m)
  double swing_lift_fraction = 0.4;    // share of the swing spent rising (and descending)
  double swing_xy_start = 0.1;         // the foot starts moving forward after this share
  double raibert_gain_s = 0.17;        // touchdown shift per m/s of velocity error (~sqrt(h/g))
  double max_foot_offset_m = 0.15;     // clamp of the touchdown shift from the neutral point
  double foot_x_offset_m = 0.0;        // neutral feet relative to the hips, forward
  double kp_stance = 80.0, kd_stance = 6.0;  // N m/rad, N m s/rad
  double kp_swing = 60.0, kd_swing = 1.5;
  double max_vx_mps = 0.8, max_vy_mps = 0.4, max_wz_radps = 1.5;
  double max_lin_accel_mps2 = 1.5, max_yaw_accel_radps2 = 4.0;
  // Turn limiter (sport-mode-like command shaping): the centripetal acceleration
  // |v_xy| * |wz| of the command is kept <= this by scaling v and wz by the same factor
  // (the path curvature wz/|v| is kept, the robot only goes slower). Applied on rough
  // ground (a stance foot stood >= rough_height_m above the floor within rough_hold_s);
  // max_turn_accel_flat_mps2 on flat ground. 0 = no limit.
  double max_turn_accel_rough_mps2 = 0.45;
  double max_turn_accel_flat_mps2 = 0.0;
  double rough_height_m = 0.01;
  double rough_hold_s = 3.0;
  bool terrain_following = true;  // stance legs keep the ground height they touched
  double foot_radius_m = 0.022;
  double max_ground_height_m = 0.10;  // clamp of the ground estimate above the floor
  double ground_search_mps = 0.3;     // a stance foot without contact reaches down this fast
  double stop_delay_s = 0.3;          // zero command for this long -> stop stepping
};

struct RobotStateView {
  Eigen::Isometry3d base_pose = Eigen::Isometry3d::Identity();  // root link in the world
  Eigen::Vector3d lin_vel_world = Eigen::Vector3d::Zero();
  Eigen::Vector3d ang_vel_world = Eigen::Vector3d::Zero();
  Eigen::VectorXd q, qd;  // actuated joints, model order
  // Per actuated joint: the body it moves (e.g. calf + foot) touches something. Empty: unknown.
  std::vector<char> link_contact;
};

class TrotController {
 public:
  enum class Mode { Sit, Stand, Walk };
  static constexpr int kLegs = 4;

  // Finds the legs FL, FR, RL, RR (joints <leg>_hip_joint, _thigh_joint, _calf_joint and
  // link <leg>_foot) in the model; throws std::runtime_error if one is missing.
  TrotController(const RobotModel& model, const TrotParams& params);

  const TrotParams& params() const { return params_; }
  // Clamped to the parameter limits; the gait follows it with the acceleration limits.
  void setCommand(double vx_mps, double vy_mps, double wz_radps);
  Eigen::Vector3d command() const { return cmd_; }
  Eigen::Vector3d smoothedCommand() const { return cmd_smooth_; }
  // The command after the turn limiter (what the gait follows, before rate limiting).
  Eigen::Vector3d limitedCommand() const { return cmd_limited_; }
  // True while the ground is considered rough (see TrotParams::rough_height_m).
  bool onRoughGround() const { return rough_time_s_ > 0.0; }
  // Sit or Stand request; Walk is entered by a non-zero command while standing.
  void requestSit(bool sit);
  Mode mode() const { return mode_; }
  // Back to standing in place with the given (current) height.
  void reset(double height_m);

  // Default standing joint angles (IK of the neutral feet at body_height_m).
  Eigen::VectorXd standingPose() const { return standing_q_; }
  Eigen::VectorXd sittingPose() const;

  // Control-rate update: gait clock, foot targets, IK, feed-forward.
  void update(const RobotStateView& state, double dt_s);
  // Physics-rate joint torques (PD + feed-forward), clamped to the URDF effort limits.
  Eigen::VectorXd torques(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const;
  // The same into a caller-owned vector of the right size (no allocation).
  void torques(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, Eigen::VectorXd* tau) const;

  bool inStance(int leg) const { return stance_[leg]; }
  const Eigen::VectorXd& targetPositions() const { return q_des_; }

 private:
  void computeNeutral(double height_m, std::array<Eigen::Vector3d, kLegs>* p) const;

  TrotParams params_;
  double mass_kg_ = 0.0;
  std::array<LegIk, kLegs> legs_;
  std::array<std::array<int, 3>, kLegs> joint_index_{};           // actuated indices per leg
  std::array<double, kLegs> phase_offset_{{0.0, 0.5, 0.5, 0.0}};  // FL, FR, RL, RR
  Eigen::VectorXd effort_nm_, standing_q_;
  Eigen::VectorXd q_des_, qd_des_, tau_ff_, kp_, kd_;

  Mode mode_ = Mode::Stand;
  bool sit_requested_ = false;
  Eigen::Vector3d cmd_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d cmd_smooth_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d cmd_limited_ = Eigen::Vector3d::Zero();
  double rough_time_s_ = 0.0;  // > 0: rough ground seen within the last rough_hold_s
  double zero_cmd_time_s_ = 0.0;
  double phase_ = 0.0;  // gait clock in [0, 1)
  double height_m_ = 0.30;
  std::array<bool, kLegs> stance_{{true, true, true, true}};
  std::array<Eigen::Vector3d, kLegs> foot_h_;     // foot targets, horizontal frame [m]
  std::array<Eigen::Vector3d, kLegs> liftoff_h_;  // swing start
  std::array<double, kLegs> ground_m_{};          // ground height under each foot [m]
};

}  // namespace go2_sim_bullet
