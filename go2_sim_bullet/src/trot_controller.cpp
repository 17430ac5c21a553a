#include "go2_sim_bullet/trot_controller.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace go2_sim_bullet {
namespace {

constexpr double kGravity = 9.81;
const char* const kLegNames[TrotController::kLegs] = {"FL", "FR", "RL", "RR"};

double rateLimit(double current, double target, double max_step) {
  return current + std::clamp(target - current, -max_step, max_step);
}

double wrap01(double x) {
  return x - std::floor(x);
}

}  // namespace

TrotController::TrotController(const RobotModel& model, const TrotParams& params)
    : params_(params), mass_kg_(model.totalMassKg()) {
  const int n = model.numActuated();
  effort_nm_ = Eigen::VectorXd::Zero(n);
  for (int a = 0; a < n; ++a) {
    effort_nm_[a] = model.joints()[model.actuatedJoints()[a]].effort_nm;
  }
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  for (int leg = 0; leg < kLegs; ++leg) {
    const std::string p = kLegNames[leg];
    const char* const suffix[3] = {"_hip_joint", "_thigh_joint", "_calf_joint"};
    for (int k = 0; k < 3; ++k) {
      const int j = model.jointIndex(p + suffix[k]);
      if (j < 0 || model.joints()[j].actuated_index < 0) {
        throw std::runtime_error("robot model: missing revolute joint " + p + suffix[k]);
      }
      joint_index_[leg][k] = model.joints()[j].actuated_index;
    }
    const int foot = model.linkIndex(p + "_foot");
    const int thigh = model.linkIndex(p + "_thigh");
    const int calf = model.linkIndex(p + "_calf");
    const int hip = model.linkIndex(p + "_hip");
    if (foot < 0 || thigh < 0 || calf < 0 || hip < 0) {
      throw std::runtime_error("robot model: missing links of leg " + p);
    }
    LegGeometry g;
    g.hip_m = model.linkPoseInRoot(hip, zero).translation();
    g.lateral_m = model.joints()[model.links()[thigh].parent_joint].origin.translation().y();
    g.thigh_m = -model.joints()[model.links()[calf].parent_joint].origin.translation().z();
    g.calf_m = -model.joints()[model.links()[foot].parent_joint].origin.translation().z();
    legs_[leg] = LegIk(g);
  }
  q_des_ = qd_des_ = tau_ff_ = kp_ = kd_ = zero;
  std::array<Eigen::Vector3d, kLegs> p;
  computeNeutral(params_.body_height_m, &p);
  standing_q_ = zero;
  for (int leg = 0; leg < kLegs; ++leg) {
    Eigen::Vector3d q;
    legs_[leg].inverse(p[leg], &q);
    for (int k = 0; k < 3; ++k) {
      standing_q_[joint_index_[leg][k]] = q[k];
    }
  }
  reset(params_.body_height_m);
}

void TrotController::computeNeutral(double height_m, std::array<Eigen::Vector3d, kLegs>* p) const {
  for (int leg = 0; leg < kLegs; ++leg) {
    const LegGeometry& g = legs_[leg].geometry();
    (*p)[leg] = Eigen::Vector3d(g.hip_m.x() + params_.foot_x_offset_m, g.hip_m.y() + g.lateral_m,
                                -height_m);
  }
}

Eigen::VectorXd TrotController::sittingPose() const {
  std::array<Eigen::Vector3d, kLegs> p;
  computeNeutral(params_.sit_height_m, &p);
  Eigen::VectorXd q = standing_q_;
  for (int leg = 0; leg < kLegs; ++leg) {
    Eigen::Vector3d ql;
    legs_[leg].inverse(p[leg], &ql);
    for (int k = 0; k < 3; ++k) {
      q[joint_index_[leg][k]] = ql[k];
    }
  }
  return q;
}

void TrotController::setCommand(double vx, double vy, double wz) {
  auto finite = [](double v) { return std::isfinite(v) ? v : 0.0; };
  cmd_ = Eigen::Vector3d(std::clamp(finite(vx), -params_.max_vx_mps, params_.max_vx_mps),
                         std::clamp(finite(vy), -params_.max_vy_mps, params_.max_vy_mps),
                         std::clamp(finite(wz), -params_.max_wz_radps, params_.max_wz_radps));
}

void TrotController::requestSit(bool sit) {
  sit_requested_ = sit;
}

void TrotController::reset(double height_m) {
  mode_ = sit_requested_ ? Mode::Sit : Mode::Stand;
  cmd_smooth_.setZero();
  cmd_limited_.setZero();
  rough_time_s_ = 0.0;
  zero_cmd_time_s_ = 0.0;
  phase_ = 0.0;
  height_m_ = height_m;
  computeNeutral(height_m, &foot_h_);
  liftoff_h_ = foot_h_;
  stance_.fill(true);
  ground_m_.fill(0.0);
}

void TrotController::update(const RobotStateView& s, double dt) {
  const TrotParams& P = params_;
  // Turn limiter: |v| |wz| <= a_max, v and wz scaled together (curvature kept).
  bool rough_now = false;
  for (int leg = 0; leg < kLegs; ++leg) {
    rough_now = rough_now || (stance_[leg] && ground_m_[leg] >= P.rough_height_m);
  }
  rough_time_s_ = rough_now ? P.rough_hold_s : std::max(0.0, rough_time_s_ - dt);
  cmd_limited_ = cmd_;
  const double a_max = onRoughGround() ? P.max_turn_accel_rough_mps2 : P.max_turn_accel_flat_mps2;
  const double a_cmd = cmd_.head<2>().norm() * std::abs(cmd_[2]);
  if (a_max > 0.0 && a_cmd > a_max) {
    cmd_limited_ *= std::sqrt(a_max / a_cmd);
  }
  // Command smoothing and mode logic.
  cmd_smooth_[0] = rateLimit(cmd_smooth_[0], cmd_limited_[0], P.max_lin_accel_mps2 * dt);
  cmd_smooth_[1] = rateLimit(cmd_smooth_[1], cmd_limited_[1], P.max_lin_accel_mps2 * dt);
  cmd_smooth_[2] = rateLimit(cmd_smooth_[2], cmd_limited_[2], P.max_yaw_accel_radps2 * dt);
  const bool cmd_zero = cmd_.cwiseAbs().maxCoeff() < 1e-3;
  zero_cmd_time_s_ = cmd_zero ? zero_cmd_time_s_ + dt : 0.0;
  const double target_h = mode_ == Mode::Sit ? P.sit_height_m : P.body_height_m;
  height_m_ = rateLimit(height_m_, target_h, P.height_rate_mps * dt);
  const bool settled = std::abs(height_m_ - P.body_height_m) < 1e-3;
  if (mode_ == Mode::Stand && sit_requested_) {
    mode_ = Mode::Sit;
  } else if (mode_ == Mode::Sit && !sit_requested_) {
    mode_ = Mode::Stand;
  } else if (mode_ == Mode::Stand && !cmd_zero && settled) {
    mode_ = Mode::Walk;
    phase_ = 0.0;
  }

  // Horizontal frame: base position, base yaw, z up.
  const Eigen::Matrix3d R = s.base_pose.linear();
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  const Eigen::Matrix3d R_yaw = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  // Feet are planned in the base frame (level trunk assumed, no roll/pitch correction):
  // legs of equal length keep the trunk parallel to the ground. R_rp stays the identity;
  // a roll/pitch attitude feedback would rotate the foot targets here.
  const Eigen::Matrix3d R_rp = Eigen::Matrix3d::Identity();
  const Eigen::Vector3d v_h = R_yaw.transpose() * s.lin_vel_world;
  const double wz_meas = s.ang_vel_world.z();

  std::array<Eigen::Vector3d, kLegs> neutral;
  computeNeutral(height_m_, &neutral);
  const Eigen::Vector3d v_cmd(cmd_smooth_[0], cmd_smooth_[1], 0.0);
  const double wz_cmd = cmd_smooth_[2];
  const double t_stance = P.period_s * P.duty;
  const double t_swing = P.period_s * (1.0 - P.duty);
  std::array<Eigen::Vector3d, kLegs> vel_h;

  if (mode_ == Mode::Walk) {
    const double old_phase = phase_;
    phase_ = wrap01(phase_ + dt / P.period_s);
    // Stop at a pair switch (all four feet down) once the command has been zero a while.
    const bool crossed = (old_phase < P.duty && phase_ >= P.duty) || phase_ < old_phase;
    if (crossed && zero_cmd_time_s_ > P.stop_delay_s) {
      mode_ = Mode::Stand;
    }
  }
  // Ground height under each foot (world z at its last touchdown; the floor is z = 0).
  // Stance legs stand on what they touched instead of pushing through it, and the trunk
  // keeps body_height_m above the mean of the four.
  double mean_ground = 0.0;
  for (int leg = 0; leg < kLegs; ++leg) {
    mean_ground += ground_m_[leg] / kLegs;
  }
  for (int leg = 0; leg < kLegs; ++leg) {
    Eigen::Vector3d& p = foot_h_[leg];
    const int calf = joint_index_[leg][2];
    const bool touching = !s.link_contact.empty() && s.link_contact[calf];
    if (P.terrain_following && !s.link_contact.empty() && stance_[leg]) {
      if (touching) {  // the foot is on something: that is the ground under it
        const Eigen::Vector3d ql(s.q[joint_index_[leg][0]], s.q[joint_index_[leg][1]], s.q[calf]);
        const double z = (s.base_pose * legs_[leg].forward(ql)).z() - P.foot_radius_m;
        ground_m_[leg] += 0.5 * (std::clamp(z, 0.0, P.max_ground_height_m) - ground_m_[leg]);
      } else {  // a stance foot in the air: reach down for the ground
        ground_m_[leg] = std::max(0.0, ground_m_[leg] - P.ground_search_mps * dt);
      }
    }
    const double stance_z = -height_m_ + ground_m_[leg] - mean_ground;
    const Eigen::Vector3d hip_vel_cmd =
        v_cmd + Eigen::Vector3d(-wz_cmd * neutral[leg].y(), wz_cmd * neutral[leg].x(), 0);
    if (mode_ != Mode::Walk) {
      stance_[leg] = true;
      // Feet stay where they are on the ground; height follows the target.
      vel_h[leg] = Eigen::Vector3d(0, 0, (stance_z - p.z()) / dt);
      p.z() = stance_z;
      continue;
    }
    const double lp = wrap01(phase_ + phase_offset_[leg]);
    const bool stance = lp < P.duty;
    if (!stance && stance_[leg]) {
      liftoff_h_[leg] = p;
    }

    stance_[leg] = stance;
    if (stance) {
      // The foot stays on the ground while the body moves: dp/dt = -v - w x p.
      const Eigen::Vector3d v = -v_cmd - Eigen::Vector3d(-wz_cmd * p.y(), wz_cmd * p.x(), 0.0);
      p += v * dt;
      vel_h[leg] = Eigen::Vector3d(v.x(), v.y(), (stance_z - p.z()) / dt);
      p.z() = stance_z;
    } else {
      const double sw = (lp - P.duty) / (1.0 - P.duty);  // 0..1 through the swing
      const Eigen::Vector3d hip_vel_meas =
          v_h + Eigen::Vector3d(-wz_meas * neutral[leg].y(), wz_meas * neutral[leg].x(), 0);
      Eigen::Vector3d shift =
          hip_vel_cmd * (0.5 * t_stance) + P.raibert_gain_s * (hip_vel_meas - hip_vel_cmd);
      shift.z() = 0.0;
      const double n = shift.norm();
      if (n > P.max_foot_offset_m) {
        shift *= P.max_foot_offset_m / n;
      }
      // Touchdown in the frame at touchdown time: the body keeps moving for the rest of
      // the swing, so place it relative to where the hip will be.
      const Eigen::Vector3d td = neutral[leg] + shift;
      // Lift first, then move: the foot rises during the first 30% of the swing, travels
      // in the middle, and comes down in the last 30% (clears rubble edges).
      auto smooth = [](double x) {
        x = std::clamp(x, 0.0, 1.0);
        return x * x * (3.0 - 2.0 * x);
      };
      auto dsmooth = [](double x) { return x <= 0.0 || x >= 1.0 ? 0.0 : 6.0 * x * (1.0 - x); };
      const double xs = (sw - P.swing_xy_start) / (1.0 - 2.0 * P.swing_xy_start);
      const double a = smooth(xs);
      const double da = dsmooth(xs) / ((1.0 - 2.0 * P.swing_xy_start) * t_swing);
      const double lift = sw < 0.5 ? smooth(sw / P.swing_lift_fraction)
                                   : smooth((1.0 - sw) / P.swing_lift_fraction);
      const Eigen::Vector3d old = p;
      Eigen::Vector3d np = liftoff_h_[leg] + (td - liftoff_h_[leg]) * a;
      const double z_td = -height_m_ - mean_ground;  // aim at the floor, stop on what is hit
      // Higher steps on rough ground (blocks up to 5 cm under a 2.2 cm foot).
      const double swing_h = onRoughGround() ? P.swing_height_rough_m : P.swing_height_m;
      np.z() = liftoff_h_[leg].z() + (z_td - liftoff_h_[leg].z()) * a + swing_h * lift;
      const Eigen::Vector3d v_traj = (td - liftoff_h_[leg]) * da;
      p = np;
      vel_h[leg] = Eigen::Vector3d(v_traj.x(), v_traj.y(), (np.z() - old.z()) / dt);
    }
  }

  // IK in the base frame, joint velocity targets, feed-forward.
  int n_stance = 0;
  for (int leg = 0; leg < kLegs; ++leg) {
    n_stance += stance_[leg] ? 1 : 0;
  }
  const Eigen::Vector3d f_world(0.0, 0.0, -mass_kg_ * kGravity / std::max(1, n_stance));
  const Eigen::Vector3d f_base = R.transpose() * f_world;
  for (int leg = 0; leg < kLegs; ++leg) {
    const Eigen::Vector3d p_b = R_rp.transpose() * foot_h_[leg];
    Eigen::Vector3d q;
    legs_[leg].inverse(p_b, &q);
    const Eigen::Matrix3d J = legs_[leg].jacobian(q);
    const Eigen::Matrix3d JJt = J * J.transpose() + 1e-4 * Eigen::Matrix3d::Identity();
    const Eigen::Vector3d qd = J.transpose() * JJt.ldlt().solve(R_rp.transpose() * vel_h[leg]);
    const Eigen::Vector3d ff =
        stance_[leg] ? Eigen::Vector3d(J.transpose() * f_base) : Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) {
      const int i = joint_index_[leg][k];
      q_des_[i] = q[k];
      qd_des_[i] = qd[k];
      tau_ff_[i] = ff[k];
      kp_[i] = stance_[leg] ? P.kp_stance : P.kp_swing;
      kd_[i] = stance_[leg] ? P.kd_stance : P.kd_swing;
    }
  }
}

Eigen::VectorXd TrotController::torques(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const {
  Eigen::VectorXd tau(q.size());
  torques(q, qd, &tau);
  return tau;
}

void TrotController::torques(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                             Eigen::VectorXd* tau) const {
  *tau = (kp_.cwiseProduct(q_des_ - q) + kd_.cwiseProduct(qd_des_ - qd) + tau_ff_)
             .cwiseMax(-effort_nm_)
             .cwiseMin(effort_nm_);
}

}  // namespace go2_sim_bullet
