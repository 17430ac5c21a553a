// All simulated sensors of the Go2 over one World: lidar, RGB-D camera and IMU,
// each at its own rate in sim time, each behind its fault injector, plus the
// odometry drift model. The SimNodelet (or a SimStepHook) calls step() after every
// physics step and publishes whatever is due. ROS-free, deterministic.
#pragma once

#include <go2_sim_bullet/camera_model.h>
#include <go2_sim_bullet/imu_model.h>
#include <go2_sim_bullet/lidar_model.h>
#include <go2_sim_bullet/ray_caster.h>
#include <go2_sim_bullet/sensor_fault_injector.h>
#include <go2_sim_bullet/sensor_odometry_drift.h>

#include <Eigen/Geometry>

#include <memory>
#include <string>
#include <thread>

namespace go2_sim_bullet {

struct SensorSuiteConfig {
  RayCasterOptions ray;  // ray_backend, embree_mode, ...
  bool lidar_enabled = true, camera_enabled = true, imu_enabled = true;
  LidarConfig lidar;
  CameraConfig camera;
  ImuConfig imu;
  OdometryDriftConfig odom_drift;
  SensorFaultConfig lidar_faults, camera_faults, imu_faults;
  // Camera frames are delivered camera_latency_s of sim time after their stamp
  // ([0, 1/camera.rate_hz)), as a real camera's pipeline does. With camera_async
  // (and a thread-safe ray caster) the frame renders on a second thread meanwhile,
  // overlapping the physics; the result and the step it is delivered at are the
  // same either way (deterministic).
  // Default: synchronous, 0.08 s latency. Async moves the render to a second core
  // but costs 33-49 % more CPU in total (docs/sim_sensors.md); the study runs one
  // mission per core, so total CPU per simulated second is what counts.
  double camera_latency_s = 0.08;
  bool camera_async = false;
};

// What the simulator knows at a step (all in map unless said).
struct SensorInputs {
  double sim_time_s = 0.0;
  Eigen::Isometry3d T_map_lidar = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_map_camera_optical = Eigen::Isometry3d::Identity();
  Eigen::Quaterniond q_map_imu = Eigen::Quaterniond::Identity();
  Eigen::Vector3d imu_accel_map_mps2 = Eigen::Vector3d::Zero();          // of the IMU origin
  Eigen::Vector3d imu_angular_velocity_radps = Eigen::Vector3d::Zero();  // in imu_link
};

struct SensorOutputs {
  // *_ready: produced this step and delivered (not dropped or stalled).
  bool lidar_ready = false, camera_ready = false, imu_ready = false;
  double lidar_stamp_s = 0, camera_stamp_s = 0, imu_stamp_s = 0;
  LidarScan scan;
  CameraFrame frame;
  ImuSample imu;
};

class SensorSuite {
 public:
  // Validates every config (errors name the parameter, e.g. 'lidar/rings') and
  // builds the ray caster over `world`.
  SensorSuite(const World& world, const SensorSuiteConfig& config);
  ~SensorSuite();
  SensorSuite(const SensorSuite&) = delete;
  SensorSuite& operator=(const SensorSuite&) = delete;

  // Renders every sensor whose next sample time (multiples of 1/rate_hz from 1/rate_hz)
  // has been reached, at most one sample per sensor per call (after a coarse step
  // the latest due sample; older ones are skipped); stamps are the nominal
  // sample times. `out` keeps buffers between calls (no reallocation).
  void step(const SensorInputs& in, SensorOutputs& out);

  OdometryDriftModel& odometryDrift() { return drift_; }
  const RayCaster& rayCaster() const { return *caster_; }
  const LidarModel& lidar() const { return lidar_; }
  const CameraModel& camera() const { return camera_; }
  const SensorSuiteConfig& config() const { return config_; }
  const SensorFaultInjector& lidarFaults() const { return lidar_faults_; }
  const SensorFaultInjector& cameraFaults() const { return camera_faults_; }
  const SensorFaultInjector& imuFaults() const { return imu_faults_; }

 private:
  // True once per period when sim time reaches the next sample; sets `stamp_s`.
  static bool due(double t_s, double rate_hz, std::uint64_t& next_index, double& stamp_s);
  void finishPendingCamera(SensorOutputs& out);

  SensorSuiteConfig config_;
  std::unique_ptr<RayCaster> caster_;
  LidarModel lidar_;
  CameraModel camera_;
  ImuModel imu_;
  OdometryDriftModel drift_;
  SensorFaultInjector lidar_faults_, camera_faults_, imu_faults_;
  // Sample n >= 1 is due at n / rate: none is stamped 0, which tf2 reads as "the latest
  // transform" (a consumer looking the sensor pose up at stamp 0 would get whatever pose
  // had arrived by then, and lockstep runs would differ).
  std::uint64_t lidar_next_ = 1, camera_next_ = 1, imu_next_ = 1;
  double imu_last_stamp_s_ = -1.0;
  // A camera frame rendered (or rendering on worker_) but not yet delivered.
  bool camera_pending_ = false;
  double camera_pending_stamp_s_ = 0.0, camera_publish_at_s_ = 0.0;
  CameraFrame camera_back_;
  std::thread worker_;
};

}  // namespace go2_sim_bullet
