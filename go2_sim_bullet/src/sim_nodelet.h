// ROS shell of the simulator: reads the SimNodeConfig once (readSimNodeConfig over the
// private NodeHandle), loads the scenario and robot_description, and runs the simulation
// loop on its own thread: the SimStepScheduler says how many physics steps to run, what
// is due and how long to pace; SimPublishers and the SensorPublisherHook publish.
// Subscribes cmd_vel (lockstep: sim/lockstep_cmd_vel, acks on sim/lockstep_ack), serves
// sim/reset. Protocol and parameters: the package README. ROS side (src/), library
// go2_sim_nodelet.
#pragma once

#include "lockstep_ros.h"
#include "sensor_publisher_hook.h"
#include "sim_publishers.h"

#include <go2_sim_bullet/scenario.h>
#include <go2_sim_bullet/sensor_odometry_drift.h>
#include <go2_sim_bullet/sim_node_config.h>
#include <go2_sim_bullet/sim_step_hooks.h>
#include <go2_sim_bullet/sim_step_scheduler.h>
#include <go2_sim_bullet/simulator.h>

#include <geometry_msgs/Twist.h>
#include <geometry_msgs/TwistStamped.h>
#include <go2_msgs/Reset.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>

#include <atomic>
#include <chrono>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace go2_sim_bullet {

class SimNodelet : public nodelet::Nodelet {
 public:
  ~SimNodelet() override;
  // Hooks run after every physics step (see sim_step_hooks.h); add before the loop starts
  // or from onInit() of a derived/wrapping class.
  void addHook(std::shared_ptr<SimStepHook> hook);

 private:
  void onInit() override;
  void init();
  void loop();
  void runLoop();
  // Lockstep: publish the boundary's /clock and state, then wait for the consumers.
  // False when the loop must stop.
  bool lockstepBoundary();
  // One physics step with the command, the hooks and the due publishers; mutex_ held.
  void physicsStepLocked();
  void reportLockstepFailure(const std::string& what);
  void onLockstepCmd(const geometry_msgs::TwistStamped::ConstPtr& msg);
  void onCmdVel(const geometry_msgs::Twist::ConstPtr& msg);
  bool onReset(go2_msgs::Reset::Request& req, go2_msgs::Reset::Response& res);

  SimNodeConfig config_;
  Scenario scenario_;
  std::unique_ptr<Simulator> sim_;
  std::unique_ptr<SimStepScheduler> scheduler_;
  std::unique_ptr<SimPublishers> pub_;
  std::vector<std::shared_ptr<SimStepHook>> hooks_;
  std::shared_ptr<SensorPublisherHook> sensors_;  // also in hooks_; null if sensors/enabled false
  OdometryDriftModel drift_{OdometryDriftConfig()};
  std::unique_ptr<LockstepAckListener> ack_listener_;

  ros::Subscriber cmd_sub_, lockstep_cmd_sub_;
  ros::ServiceServer reset_srv_;

  std::mutex mutex_;  // guards sim_ and the command against the ROS callbacks
  geometry_msgs::Twist cmd_;
  double cmd_stamp_s_ = -1e9;
  double status_sim_ = 0;
  std::chrono::steady_clock::time_point status_wall_;
  std::atomic<std::uint64_t> ignored_cmd_vel_{0};
  std::atomic<bool> running_{false};
  // Lockstep watermark: resolved names of our own topics -> newest published stamp, and the
  // outputs each commanding consumer's TwistStamped announces.
  std::map<std::string, ros::Time> own_stamps_;
  std::map<std::string, std::vector<std::string>> consumer_outputs_;
  std::string points_topic_, odom_topic_, status_topic_;
  std::vector<std::string> camera_topics_;
  std::thread thread_;
};

}  // namespace go2_sim_bullet
