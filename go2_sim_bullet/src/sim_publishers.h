// The simulator's own outputs as ROS messages: /clock, joint_states, odom + odom->base
// tf (through the odometry drift model), map->odom, sim/status and
// sim/ground_truth/victims. Each publish*() only converts the Simulator's state and
// sends it; when is the SimStepScheduler's decision. ROS side (src/), library go2_sim_ros.
#pragma once

#include <go2_sim_bullet/scenario.h>
#include <go2_sim_bullet/sensor_odometry_drift.h>
#include <go2_sim_bullet/sim_node_config.h>
#include <go2_sim_bullet/simulator.h>
#include <ros/ros.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>

#include <memory>
#include <string>

namespace go2_sim_bullet {

class SimPublishers {
 public:
  // Advertises every topic; in lockstep /clock and odom are latched (a consumer that
  // connects late still gets the boundary it must answer). Sends the static map->odom
  // unless odom_drift/correct_map_to_odom makes it dynamic.
  SimPublishers(ros::NodeHandle& nh, const SimNodeConfig& config);

  void publishClock(double t_s);  // once per distinct t
  // joint_states, odom and odom->base (drifted by `drift`), and map->odom when dynamic;
  // once per distinct t.
  void publishState(const Simulator& sim, OdometryDriftModel& drift);
  // `rtf`: measured sim s per wall s; `message` replaces the state name (errors).
  void publishStatus(const Simulator& sim, double rtf, const std::string& message = "");
  void publishGroundTruth(double t_s, const Scenario& scenario);
  // Every fixed joint of the URDF (the sensor frames base -> lidar_link, camera_link ->
  // camera_optical_frame, imu_link, and the feet) as static tf, so the stack needs no
  // robot_state_publisher (which runs only with rviz, for the moving legs). The simulator is
  // the only source of static frames: a robot_state_publisher next to it must have its
  // /tf_static remapped away, or the two publishers' roundings of the same transforms would
  // race in every tf buffer (whichever arrives last wins) and lockstep runs would differ.
  void publishFixedFrames(const RobotModel& model);

 private:
  const SimNodeConfig& config_;
  bool dynamic_map_odom_ = false;
  double last_clock_t_ = -1.0, last_state_t_ = -1.0;
  ros::Publisher clock_pub_, joint_pub_, odom_pub_, status_pub_, victims_pub_;
  std::unique_ptr<tf2_ros::TransformBroadcaster> tf_;
  std::unique_ptr<tf2_ros::StaticTransformBroadcaster> static_tf_;
};

}  // namespace go2_sim_bullet
