// Bridge from the physics Simulator to the SensorSuite: link poses of
// lidar_link, camera_optical_frame and imu_link, and the IMU's acceleration by
// differencing the base velocity between steps. ROS-free (library go2_sim_core,
// which links go2_sim_physics and go2_sim_sensors; neither links the other).
#pragma once

#include <go2_sim_bullet/sensor_suite.h>

#include <string>

namespace go2_sim_bullet {

class Simulator;

struct SensorLinkNames {
  std::string lidar = "lidar_link";
  std::string camera_optical = "camera_optical_frame";
  std::string imu = "imu_link";
};

class SimSensorInputs {
 public:
  explicit SimSensorInputs(SensorLinkNames links = SensorLinkNames()) : links_(std::move(links)) {}

  // Reads the simulator after a step. The IMU acceleration is the change of the
  // base's map-frame velocity since the previous call over the elapsed sim time
  // (zero on the first call); the lever arm imu_link - base is neglected.
  // Throws std::out_of_range naming an unknown link.
  SensorInputs update(const Simulator& sim);

 private:
  SensorLinkNames links_;
  bool have_last_ = false;
  double last_t_s_ = 0.0;
  Eigen::Vector3d last_v_map_ = Eigen::Vector3d::Zero();
};

}  // namespace go2_sim_bullet
