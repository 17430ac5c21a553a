// SimStepHook that runs the SensorSuite after every physics step and publishes
// what is due: `points` (PointCloud2 in lidar_link), `camera/color/image_raw`,
// `camera/color/camera_info`, `camera/depth/image_raw`, `camera/depth/camera_info`,
// `imu`, all stamped with sim time. Built from the already validated sensor config
// (readSimNodeConfig / readSensorSuiteConfig). ROS side (src/), library go2_sim_ros.
#pragma once

#include <go2_sim_bullet/sensor_sim_inputs.h>
#include <go2_sim_bullet/sensor_suite.h>
#include <go2_sim_bullet/sim_step_hooks.h>
#include <ros/ros.h>

#include <memory>
#include <string>

namespace go2_sim_bullet {

class SensorPublisherHook : public SimStepHook {
 public:
  // `latch`: points and the camera topics latched (lockstep: a consumer that connects
  // late still gets the message the simulation waits for it to acknowledge).
  SensorPublisherHook(ros::NodeHandle& nh, const World& world, const SensorSuiteConfig& config,
                      const SensorLinkNames& frames, bool latch);
  void afterStep(const Simulator& sim) override;

  const SensorSuite& suite() const { return *suite_; }
  SensorSuite& suite() { return *suite_; }
  // What the last afterStep() produced and published (*_ready, stamps).
  const SensorOutputs& lastOutputs() const { return outputs_; }

 private:
  std::unique_ptr<SensorSuite> suite_;
  SimSensorInputs inputs_;
  SensorOutputs outputs_;
  SensorLinkNames frames_;
  ros::Publisher points_pub_, color_pub_, color_info_pub_, depth_pub_, depth_info_pub_, imu_pub_;
};

}  // namespace go2_sim_bullet
