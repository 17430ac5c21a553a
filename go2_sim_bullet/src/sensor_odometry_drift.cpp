#include <go2_sim_bullet/sensor_odometry_drift.h>
#include <go2_sim_bullet/sensor_validation.h>

#include <cmath>

namespace go2_sim_bullet {
namespace {

double yawOf(const Eigen::Matrix3d& r) {
  return std::atan2(r(1, 0), r(0, 0));
}

// Roll/pitch part of a rotation: R = Rz(yaw) * tilt.
Eigen::Matrix3d tiltOf(const Eigen::Matrix3d& r) {
  return Eigen::AngleAxisd(-yawOf(r), Eigen::Vector3d::UnitZ()).matrix() * r;
}

}  // namespace

void OdometryDriftConfig::validate(const std::string& ns) const {
  requireInRange(ns + "scale_error", scale_error, -0.5, 0.5);
  requireInRange(ns + "yaw_drift_rad_per_m", yaw_drift_rad_per_m, -1, 1);
  requireInRange(ns + "position_walk_m_per_sqrt_m", position_walk_m_per_sqrt_m, 0, 1);
  requireInRange(ns + "yaw_walk_rad_per_sqrt_m", yaw_walk_rad_per_sqrt_m, 0, 1);
}

OdometryDriftModel::OdometryDriftModel(const OdometryDriftConfig& config)
    : config_(config), rng_(config.seed) {
  config_.validate();
}

const Eigen::Isometry3d& OdometryDriftModel::update(const Eigen::Isometry3d& T_map_base_true) {
  if (!initialised_) {
    initialised_ = true;
    last_true_ = T_map_base_true;
    x_ = T_map_base_true.translation().x();
    y_ = T_map_base_true.translation().y();
    yaw_ = yawOf(T_map_base_true.linear());
    T_odom_base_ = T_map_base_true;
    return T_odom_base_;
  }
  // Planar increment in the previous (true) heading frame.
  const double yaw0 = yawOf(last_true_.linear()), yaw1 = yawOf(T_map_base_true.linear());
  const Eigen::Vector2d dp_map =
      (T_map_base_true.translation() - last_true_.translation()).head<2>();
  const Eigen::Vector2d dp_body = Eigen::Rotation2Dd(-yaw0) * dp_map;
  const double dyaw = std::remainder(yaw1 - yaw0, 2 * M_PI);
  const double dist = dp_body.norm();
  travelled_m_ += dist;
  last_true_ = T_map_base_true;
  if (!config_.enabled) {
    T_odom_base_ = T_map_base_true;
    x_ = T_map_base_true.translation().x();
    y_ = T_map_base_true.translation().y();
    yaw_ = yaw1;
    return T_odom_base_;
  }
  const double sq = std::sqrt(dist);
  const double nx = unit_(rng_), ny = unit_(rng_), nyaw = unit_(rng_);
  Eigen::Vector2d dp = dp_body * (1.0 + config_.scale_error) +
                       config_.position_walk_m_per_sqrt_m * sq * Eigen::Vector2d(nx, ny);
  const double dyaw_drifted =
      dyaw + config_.yaw_drift_rad_per_m * dist + config_.yaw_walk_rad_per_sqrt_m * sq * nyaw;
  const Eigen::Vector2d step = Eigen::Rotation2Dd(yaw_) * dp;
  x_ += step.x();
  y_ += step.y();
  yaw_ = std::remainder(yaw_ + dyaw_drifted, 2 * M_PI);
  T_odom_base_.translation() = Eigen::Vector3d(x_, y_, T_map_base_true.translation().z());
  T_odom_base_.linear() =
      Eigen::AngleAxisd(yaw_, Eigen::Vector3d::UnitZ()).matrix() * tiltOf(T_map_base_true.linear());
  return T_odom_base_;
}

}  // namespace go2_sim_bullet
