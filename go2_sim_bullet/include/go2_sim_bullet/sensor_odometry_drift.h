// Odometry drift: turns the ground-truth base pose into a drifting odom pose by
// corrupting each planar increment (scale error, yaw drift per metre, random
// walks per sqrt(metre)); z, roll and pitch stay exact. Off by default (the odom
// pose is then exactly the ground truth). ROS-free, seeded.
#pragma once

#include <Eigen/Geometry>

#include <cstdint>
#include <random>
#include <string>

namespace go2_sim_bullet {

struct OdometryDriftConfig {
  bool enabled = false;
  double scale_error = 0.0;                 // travelled distance reads (1 + scale_error) x
  double yaw_drift_rad_per_m = 0.0;         // systematic heading drift per metre travelled
  double position_walk_m_per_sqrt_m = 0.0;  // random walk of x and y per sqrt(metre)
  double yaw_walk_rad_per_sqrt_m = 0.0;     // random walk of yaw per sqrt(metre)
  std::uint32_t seed = 3;

  // Throws std::invalid_argument naming the first bad parameter ("odom_drift/...").
  void validate(const std::string& ns = "odom_drift/") const;
};

class OdometryDriftModel {
 public:
  explicit OdometryDriftModel(const OdometryDriftConfig& config);

  // Feeds the true pose of `base` in map; returns the pose of `base` in odom.
  // The first call makes odom coincide with map.
  const Eigen::Isometry3d& update(const Eigen::Isometry3d& T_map_base_true);

  const Eigen::Isometry3d& odomPose() const { return T_odom_base_; }
  // map -> odom that keeps map -> base exact (perfect localisation of the drift).
  Eigen::Isometry3d correctingMapToOdom(const Eigen::Isometry3d& T_map_base_true) const {
    return T_map_base_true * T_odom_base_.inverse();
  }
  double travelledM() const { return travelled_m_; }

 private:
  OdometryDriftConfig config_;
  std::mt19937 rng_;
  std::normal_distribution<double> unit_{0.0, 1.0};
  bool initialised_ = false;
  Eigen::Isometry3d last_true_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_odom_base_ = Eigen::Isometry3d::Identity();
  double x_ = 0, y_ = 0, yaw_ = 0;  // drifted planar pose in odom
  double travelled_m_ = 0;
};

}  // namespace go2_sim_bullet
