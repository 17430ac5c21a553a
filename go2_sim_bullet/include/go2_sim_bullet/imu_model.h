// IMU model: true specific force and angular rate in the body (imu_link) frame
// plus white noise and a random-walk bias per axis, seeded. ROS-free.
#pragma once

#include <Eigen/Geometry>

#include <cstdint>
#include <random>
#include <string>

namespace go2_sim_bullet {

struct ImuConfig {
  double rate_hz = 200.0;
  double accel_noise_stddev_mps2 = 0.02;      // white noise per sample
  double gyro_noise_stddev_radps = 0.002;     // white noise per sample
  double accel_bias_walk_mps2_sqrt_s = 1e-4;  // bias random walk, stddev after 1 s
  double gyro_bias_walk_radps_sqrt_s = 1e-5;
  std::uint32_t seed = 2;

  // Throws std::invalid_argument naming the first bad parameter ("imu/rate_hz").
  void validate(const std::string& ns = "imu/") const;
};

struct ImuSample {
  Eigen::Vector3d linear_acceleration_mps2 = Eigen::Vector3d::Zero();  // specific force
  Eigen::Vector3d angular_velocity_radps = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // map -> imu, exact
};

class ImuModel {
 public:
  explicit ImuModel(const ImuConfig& config);

  // Specific force measured by an IMU with orientation R_map_imu whose origin
  // accelerates with accel_map (gravity 9.81 m/s^2 along -z of the map).
  static Eigen::Vector3d specificForce(const Eigen::Quaterniond& q_map_imu,
                                       const Eigen::Vector3d& accel_map_mps2);

  // One measurement `dt_s` after the previous one (bias walks by sqrt(dt)).
  ImuSample sample(const Eigen::Vector3d& specific_force_mps2,
                   const Eigen::Vector3d& angular_velocity_radps,
                   const Eigen::Quaterniond& q_map_imu, double dt_s);

  const ImuConfig& config() const { return config_; }
  const Eigen::Vector3d& accelBias() const { return accel_bias_; }
  const Eigen::Vector3d& gyroBias() const { return gyro_bias_; }

 private:
  Eigen::Vector3d gaussian(double stddev);

  ImuConfig config_;
  std::mt19937 rng_;
  std::normal_distribution<double> unit_{0.0, 1.0};
  Eigen::Vector3d accel_bias_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_bias_ = Eigen::Vector3d::Zero();
};

}  // namespace go2_sim_bullet
