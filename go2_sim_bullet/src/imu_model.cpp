#include <go2_sim_bullet/imu_model.h>
#include <go2_sim_bullet/sensor_validation.h>

#include <cmath>

namespace go2_sim_bullet {

void ImuConfig::validate(const std::string& ns) const {
  requireInRange(ns + "rate_hz", rate_hz, 0.1, 10000);
  requireInRange(ns + "accel_noise_stddev_mps2", accel_noise_stddev_mps2, 0, 10);
  requireInRange(ns + "gyro_noise_stddev_radps", gyro_noise_stddev_radps, 0, 10);
  requireInRange(ns + "accel_bias_walk_mps2_sqrt_s", accel_bias_walk_mps2_sqrt_s, 0, 1);
  requireInRange(ns + "gyro_bias_walk_radps_sqrt_s", gyro_bias_walk_radps_sqrt_s, 0, 1);
}

ImuModel::ImuModel(const ImuConfig& config) : config_(config), rng_(config.seed) {
  config_.validate();
}

Eigen::Vector3d ImuModel::specificForce(const Eigen::Quaterniond& q_map_imu,
                                        const Eigen::Vector3d& accel_map_mps2) {
  const Eigen::Vector3d gravity(0, 0, -9.81);
  return q_map_imu.conjugate() * (accel_map_mps2 - gravity);
}

Eigen::Vector3d ImuModel::gaussian(double stddev) {
  // Always draw three numbers so the stream does not depend on which are zero.
  const double x = unit_(rng_), y = unit_(rng_), z = unit_(rng_);
  return stddev * Eigen::Vector3d(x, y, z);
}

ImuSample ImuModel::sample(const Eigen::Vector3d& specific_force_mps2,
                           const Eigen::Vector3d& angular_velocity_radps,
                           const Eigen::Quaterniond& q_map_imu, double dt_s) {
  const double sqrt_dt = std::sqrt(std::max(0.0, dt_s));
  accel_bias_ += gaussian(config_.accel_bias_walk_mps2_sqrt_s * sqrt_dt);
  gyro_bias_ += gaussian(config_.gyro_bias_walk_radps_sqrt_s * sqrt_dt);
  ImuSample s;
  s.linear_acceleration_mps2 =
      specific_force_mps2 + accel_bias_ + gaussian(config_.accel_noise_stddev_mps2);
  s.angular_velocity_radps =
      angular_velocity_radps + gyro_bias_ + gaussian(config_.gyro_noise_stddev_radps);
  s.orientation = q_map_imu;
  return s;
}

}  // namespace go2_sim_bullet
