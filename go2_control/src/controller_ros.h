// The controller's ROS layer (built from (nh, pnh), used by the nodelet and the node):
// converts plan / odom + tf / points / projected_map / terrain_map into the ROS-free
// Controller's inputs, runs one Controller::update per odom (the control step, sim
// time), publishes controller/status (stamped with the odom stamp, a PREEMPTED status
// of a replaced plan first) and then the command: cmd_vel, or in lockstep one
// sim/lockstep_cmd_vel TwistStamped (stamp = the odom's, frame_id = consumer name) per
// odom answered. Scans and maps are used from the first odom stamped after them, plans
// from the first odom stamped at or after theirs, so a lockstep run does not depend on
// message arrival order. Bad input is counted on ~stats.
#pragma once

#include <go2_control/controller.h>
#include <go2_lockstep_ros/lockstep_client.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <Eigen/Core>

#include <deque>
#include <memory>
#include <mutex>
#include <string>

namespace go2_control {

struct NodeCounters {
  std::uint64_t odom_received = 0, odom_no_tf = 0, odom_tf_latest = 0;
  std::uint64_t scans_received = 0, scans_used = 0, scans_bad_encoding = 0, scans_no_tf = 0;
  std::uint64_t scans_no_pose = 0, grids_received = 0, grids_bad = 0, plans_received = 0;
  std::uint64_t plan_orientations_invalid = 0, scan_wait_timeouts = 0, odoms_deferred = 0;
};

class ControllerRos {
 public:
  // Reads and validates every parameter (throws std::invalid_argument naming it) before
  // creating any publisher or subscriber.
  ControllerRos(ros::NodeHandle nh, ros::NodeHandle pnh);

 private:
  void onOdom(const nav_msgs::Odometry::ConstPtr& msg);
  // Lockstep watermark (go2_sim_bullet/README.md): step k is answered once every input the
  // watermark of k announces has arrived, with exactly those inputs.
  bool lockstepReady(const go2_lockstep::Watermark& w) const;
  void lockstepStep(const go2_lockstep::Watermark& w);
  // The control step for one odom (under mutex_).
  void answer(const nav_msgs::Odometry::ConstPtr& msg);
  // Lockstep: true while a scan stamped before `stamp` is due but has not arrived.
  bool scanOverdue(const ros::Time& stamp) const;
  void onScanWaitTimeout(const ros::WallTimerEvent&);
  void onPlan(const nav_msgs::Path::ConstPtr& msg);
  void onPoints(const sensor_msgs::PointCloud2::ConstPtr& msg);
  void onGrid(const nav_msgs::OccupancyGrid::ConstPtr& msg, bool terrain);
  void startWhenConnected(const ros::WallTimerEvent&);
  // Converts the scans stamped before `stamp` (the current odom's) into the core's input.
  void takeScans(const ros::Time& stamp);
  std::shared_ptr<const Grid2D> takeGrid(bool terrain, const ros::Time& stamp);
  void publishStats(const ros::Time& stamp);

  ros::NodeHandle nh_, pnh_;
  ControllerConfig config_;
  bool lockstep_ = false;
  std::string base_frame_ = "base", consumer_name_ = "controller";
  double stats_period_s_ = 1.0;
  // Lockstep: the lidar's period (its scans are stamped at multiples of it); an odom is
  // answered only once every scan stamped before it has arrived (or after
  // lockstep_scan_wait_s of wall clock, counted), so a run does not depend on whether the
  // large points message beat the odom. 0 = do not wait.
  double lockstep_scan_period_s_ = 0.1, lockstep_scan_wait_s_ = 1.0;
  double lockstep_input_timeout_s_ = 10.0;
  std::unique_ptr<Controller> ctl_;

  tf2_ros::Buffer tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  ros::Subscriber odom_sub_, plan_sub_, points_sub_, projected_sub_, terrain_sub_;
  ros::Publisher cmd_pub_, lockstep_pub_, status_pub_, stats_pub_;
  ros::WallTimer connect_timer_, scan_wait_timer_;
  nav_msgs::Odometry::ConstPtr deferred_odom_;
  bool scans_inclusive_ = false;  // lockstep: the scan stamped at the odom's time is used too
  std::unique_ptr<go2_lockstep::LockstepClient> ls_client_;
  std::unique_ptr<go2_lockstep::WatermarkQueue> ls_queue_;
  std::mutex gate_mutex_;  // the inboxes and the queue (lockstep)
  go2_lockstep::StampedInbox<nav_msgs::Odometry::ConstPtr> odom_in_;
  go2_lockstep::StampedInbox<nav_msgs::Path::ConstPtr> plan_in_;
  go2_lockstep::StampedInbox<sensor_msgs::PointCloud2::ConstPtr> points_in_;
  go2_lockstep::StampedInbox<nav_msgs::OccupancyGrid::ConstPtr> map_in_, terrain_in_;
  bool have_received_scan_ = false;
  ros::Time received_scan_upto_;  // newest scan stamp received (or assumed dropped)

  std::mutex mutex_;
  std::deque<sensor_msgs::PointCloud2::ConstPtr> pending_scans_;
  std::deque<std::pair<ros::Time, Pose2D>> pose_history_;  // map pose of the recent odoms
  // Roll and pitch of the base at those odoms (map rotation with the yaw taken out): scans
  // are levelled with it, so a pitching trunk does not see the floor as an obstacle.
  std::deque<std::pair<ros::Time, Eigen::Matrix3d>> tilt_history_;
  std::shared_ptr<const ObstacleScan> scan_;
  // The plan in use, and the newest one received: used from the first odom stamped at
  // or after its stamp (deterministic in lockstep; immediate for plans of the past).
  std::shared_ptr<const Plan> plan_, plan_pending_;
  // Per grid kind: the grid in use and the newest one (used once an odom is newer).
  std::shared_ptr<const Grid2D> grid_active_[2], grid_pending_[2];
  NodeCounters counters_;
  ros::Time last_stats_;
};

}  // namespace go2_control
