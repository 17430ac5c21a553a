#include <go2_sim_bullet/sensor_suite.h>

#include <go2_sim_bullet/sensor_validation.h>

#include <cmath>
#include <utility>

namespace go2_sim_bullet {

SensorSuite::SensorSuite(const World& world, const SensorSuiteConfig& config)
    : config_(config),
      caster_(makeRayCaster(world, config.ray)),
      lidar_(config.lidar),
      camera_(config.camera, world),
      imu_(config.imu),
      drift_(config.odom_drift),
      lidar_faults_(config.lidar_faults, "faults/lidar/"),
      camera_faults_(config.camera_faults, "faults/camera/"),
      imu_faults_(config.imu_faults, "faults/imu/") {
  requireInRange("camera/latency_s", config_.camera_latency_s, 0.0, 0.999 / config_.camera.rate_hz);
}

SensorSuite::~SensorSuite() {
  if (worker_.joinable())
    worker_.join();
}

void SensorSuite::finishPendingCamera(SensorOutputs& out) {
  if (worker_.joinable())
    worker_.join();
  std::swap(out.frame, camera_back_);
  out.camera_ready = true;
  out.camera_stamp_s = camera_pending_stamp_s_;
  camera_pending_ = false;
}

bool SensorSuite::due(double t_s, double rate_hz, std::uint64_t& next_index, double& stamp_s) {
  // Sample n (>= 1, sensor_suite.h) is due at n / rate (a small tolerance absorbs accumulated step
  // error). After a coarse step only the latest due sample is produced.
  const double n = std::floor(t_s * rate_hz + 1e-6);
  if (n < 0 || static_cast<std::uint64_t>(n) < next_index)
    return false;
  stamp_s = n / rate_hz;
  next_index = static_cast<std::uint64_t>(n) + 1;
  return true;
}

void SensorSuite::step(const SensorInputs& in, SensorOutputs& out) {
  out.lidar_ready = out.camera_ready = out.imu_ready = false;
  double stamp = 0;
  if (config_.lidar_enabled && due(in.sim_time_s, config_.lidar.rate_hz, lidar_next_, stamp)) {
    if (lidar_faults_.deliver(stamp)) {
      lidar_.scan(*caster_, in.T_map_lidar, out.scan);
      out.lidar_ready = true;
      out.lidar_stamp_s = stamp;
    }
  }
  if (camera_pending_ && in.sim_time_s + 1e-9 >= camera_publish_at_s_) {
    finishPendingCamera(out);
  }
  if (config_.camera_enabled && due(in.sim_time_s, config_.camera.rate_hz, camera_next_, stamp)) {
    if (camera_faults_.deliver(stamp)) {
      if (camera_pending_) {
        finishPendingCamera(out);  // only after a coarse step
      }
      camera_pending_ = true;
      camera_pending_stamp_s_ = stamp;
      camera_publish_at_s_ = stamp + config_.camera_latency_s;
      const Eigen::Isometry3d pose = in.T_map_camera_optical;
      if (config_.camera_async && caster_->threadSafe()) {
        worker_ = std::thread([this, pose] { camera_.render(*caster_, pose, camera_back_); });
      } else {
        camera_.render(*caster_, pose, camera_back_);
      }
      if (in.sim_time_s + 1e-9 >= camera_publish_at_s_) {
        finishPendingCamera(out);
      }
    }
  }
  if (config_.imu_enabled && due(in.sim_time_s, config_.imu.rate_hz, imu_next_, stamp)) {
    // The IMU model advances its bias for every sample, delivered or not.
    const double dt = imu_last_stamp_s_ < 0 ? 1.0 / config_.imu.rate_hz : stamp - imu_last_stamp_s_;
    imu_last_stamp_s_ = stamp;
    const ImuSample s = imu_.sample(ImuModel::specificForce(in.q_map_imu, in.imu_accel_map_mps2),
                                    in.imu_angular_velocity_radps, in.q_map_imu, dt);
    if (imu_faults_.deliver(stamp)) {
      out.imu = s;
      out.imu_ready = true;
      out.imu_stamp_s = stamp;
    }
  }
}

}  // namespace go2_sim_bullet
