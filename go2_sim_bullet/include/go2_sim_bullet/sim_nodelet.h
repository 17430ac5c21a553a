// ROS wrapper of the Simulator: loads the scenario and robot_description, runs the
// simulation loop on its own thread (paced to ~real_time_factor, 0 = as fast as possible)
// and publishes /clock, joint_states, odom + odom->base tf, map->odom tf, sim/status and
// sim/ground_truth/victims; subscribes cmd_vel; serves sim/reset. Sensors (points, camera,
// imu) come from a SensorPublisherHook; odometry drift and sensor faults are parameters.
// Lockstep mode (~lockstep): the simulation advances one ~lockstep/period_s only after every
// required consumer has acknowledged the current step (protocol in the package README).
#pragma once

#include "go2_sim_bullet/lockstep_barrier.h"
#include "go2_sim_bullet/lockstep_ros.h"
#include "go2_sim_bullet/scenario.h"
#include "go2_sim_bullet/sensor_publisher_hook.h"
#include "go2_sim_bullet/sim_step_hooks.h"
#include "go2_sim_bullet/simulator.h"

#include <geometry_msgs/Twist.h>
#include <geometry_msgs/TwistStamped.h>
#include <go2_msgs/Reset.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace go2_sim_bullet {

// A consumer the lockstep simulation waits for: every period_s of sim time (from 0), or
// (trigger "points" / "camera") after each message of that sensor was published.
struct LockstepConsumerSpec {
  std::string name;
  double period_s = 0.0;  // > 0 for periodic consumers
  std::string trigger;    // "points" or "camera" for triggered consumers
};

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
  bool sensors_enabled = true;  // SensorPublisherHook (lidar/camera/imu each switchable)
  bool odom_drift_correct_map_to_odom = false;  // map->odom cancels the drift (else identity)
  bool lockstep = false;
  double lockstep_period_s = 0.02;           // one lockstep step (multiple of the physics step)
  double lockstep_timeout_s = 10.0;          // wall clock per step
  double lockstep_startup_timeout_s = 60.0;  // wall clock for step 0 (consumers starting)
  bool lockstep_exit_on_timeout = true;      // ros::shutdown() after reporting a timeout
  std::vector<LockstepConsumerSpec> lockstep_consumers;  // default: controller every period
};

class SimNodelet : public nodelet::Nodelet {
 public:
  ~SimNodelet() override;
  // Hooks run after every physics step (see sim_step_hooks.h); add before the loop starts
  // or from onInit() of a derived/wrapping class.
  void addHook(std::shared_ptr<SimStepHook> hook);

 private:
  void onInit() override;
  void init();
  SimNodeParams readParams(ros::NodeHandle& pnh) const;
  void loop();
  void runLoop();
  // One physics step with the command, the hooks and the due publishers; mutex_ held.
  void physicsStepLocked();
  void publishClock(double t);
  void reportLockstepFailure(const std::string& what);
  void onLockstepCmd(const geometry_msgs::TwistStamped::ConstPtr& msg);
  void publishState(double t);
  void publishStatus(double t, double rtf, const std::string& message = std::string());
  void publishGroundTruth(double t);
  void onCmdVel(const geometry_msgs::Twist::ConstPtr& msg);
  bool onReset(go2_msgs::Reset::Request& req, go2_msgs::Reset::Response& res);

  SimNodeParams params_;
  Scenario scenario_;
  std::unique_ptr<Simulator> sim_;
  std::vector<std::shared_ptr<SimStepHook>> hooks_;
  std::shared_ptr<SensorPublisherHook> sensors_;  // also in hooks_; null if ~sensors/enabled false
  OdometryDriftModel drift_{OdometryDriftConfig()};
  bool drift_on_ = false;
  std::unique_ptr<LockstepBarrier> barrier_;
  std::unique_ptr<LockstepAckListener> ack_listener_;
  std::vector<std::string> points_consumers_, camera_consumers_;  // triggered consumers

  ros::Publisher clock_pub_, joint_pub_, odom_pub_, status_pub_, victims_pub_;
  ros::Subscriber cmd_sub_, lockstep_cmd_sub_;
  ros::ServiceServer reset_srv_;
  std::unique_ptr<tf2_ros::TransformBroadcaster> tf_;
  std::unique_ptr<tf2_ros::StaticTransformBroadcaster> static_tf_;

  std::mutex mutex_;  // guards sim_ and the command against the ROS callbacks
  geometry_msgs::Twist cmd_;
  double cmd_stamp_s_ = -1e9;
  double next_clock_ = 0, next_state_ = 0, next_status_ = 0, next_gt_ = 1.0;
  double last_clock_t_ = -1.0, last_state_t_ = -1.0;
  double status_sim_ = 0;
  std::chrono::steady_clock::time_point status_wall_;
  std::atomic<std::uint64_t> ignored_cmd_vel_{0};
  std::atomic<bool> running_{false};
  std::thread thread_;
};

}  // namespace go2_sim_bullet
