// ROS wrapper of the Simulator: loads the scenario and robot_description, runs the
// simulation loop on its own thread (paced to ~real_time_factor, 0 = as fast as possible)
// and publishes /clock, joint_states, odom + odom->base tf, map->odom tf, sim/status and
// sim/ground_truth/victims; subscribes cmd_vel; serves sim/reset.
#pragma once

#include "go2_sim_bullet/scenario.h"
#include "go2_sim_bullet/sim_step_hooks.h"
#include "go2_sim_bullet/simulator.h"

#include <geometry_msgs/Twist.h>
#include <go2_msgs/Reset.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>

#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace go2_sim_bullet {

struct SimNodeParams {
  std::string scenario_path;
  double physics_rate_hz = 1000.0;
  double control_rate_hz = 500.0;
  int solver_iterations = 10;
  double real_time_factor = 1.0;  // 0: as fast as possible
  double clock_rate_hz = 200.0;   // sim-time rate of /clock messages
  double state_rate_hz = 50.0;    // joint_states, odom, odom->base tf
  double status_rate_hz = 2.0;
  double cmd_timeout_s = 0.5;  // sim time without cmd_vel -> zero command
  bool auto_recover = true;
  double recover_delay_s = 2.0;
  double fall_tilt_deg = 40.0;
  double max_vx_mps = 0.8, max_vy_mps = 0.4, max_wz_radps = 1.5;
  int spawn_seed = -1;  // -1: the scenario's seed
  bool rigid_base = false;
  std::string map_frame = "map", odom_frame = "odom", base_frame = "base";
};

class SimNodelet : public nodelet::Nodelet {
 public:
  ~SimNodelet() override;
  // Hooks run after every physics step (see sim_step_hooks.h); add before the loop starts
  // or from onInit() of a derived/wrapping class.
  void addHook(std::shared_ptr<SimStepHook> hook);

 private:
  void onInit() override;
  SimNodeParams readParams(ros::NodeHandle& pnh) const;
  void loop();
  void publishState(double t);
  void publishStatus(double t, double rtf);
  void publishGroundTruth(double t);
  void onCmdVel(const geometry_msgs::Twist::ConstPtr& msg);
  bool onReset(go2_msgs::Reset::Request& req, go2_msgs::Reset::Response& res);

  SimNodeParams params_;
  Scenario scenario_;
  std::unique_ptr<Simulator> sim_;
  std::vector<std::shared_ptr<SimStepHook>> hooks_;

  ros::Publisher clock_pub_, joint_pub_, odom_pub_, status_pub_, victims_pub_;
  ros::Subscriber cmd_sub_;
  ros::ServiceServer reset_srv_;
  std::unique_ptr<tf2_ros::TransformBroadcaster> tf_;
  std::unique_ptr<tf2_ros::StaticTransformBroadcaster> static_tf_;

  std::mutex mutex_;  // guards sim_ and the command against the ROS callbacks
  geometry_msgs::Twist cmd_;
  double cmd_stamp_s_ = -1e9;
  std::atomic<bool> running_{false};
  std::thread thread_;
};

}  // namespace go2_sim_bullet
