// The mission supervisor's ROS shell: feeds go2_rescue::MissionSupervisor (the ROS-free
// core the in-process runner drives too) from the mission's topics, publishes
// mission/status (1 Hz of sim time and on change), writes the result file atomically when
// the mission ends and then shuts the mission down. In lockstep it follows the simulator's
// watermark (go2_sim_bullet/README.md, "Lockstep protocol"): step k is evaluated on exactly
// the messages that sim time fixes, so two runs give the same result file. It is the
// periodic lockstep consumer `supervisor` (every step): the simulator waits for it.
// A mission that does not end COMPLETED (or any, with ~bundle/keep_evidence) first has its
// failure bundle written (issue 14): the supervisor calls ~bundle/service (the
// mission_evidence node, std_srvs/Trigger) while the simulator still waits for its
// acknowledgement, so the bundle shows the world as it was at the end; the result file then
// lists the bundle's files.
#pragma once

#include <go2_lockstep_ros/lockstep_client.h>
#include <go2_msgs/ControllerStatus.h>
#include <go2_msgs/FrontierArray.h>
#include <go2_msgs/MissionStatus.h>
#include <go2_msgs/SimStatus.h>
#include <go2_msgs/VictimArray.h>
#include <go2_rescue/mission_supervisor.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <visualization_msgs/MarkerArray.h>

#include <deque>
#include <memory>
#include <string>

namespace go2_rescue {

class SupervisorRos {
 public:
  // Throws std::runtime_error naming the parameter or file on bad input.
  SupervisorRos(ros::NodeHandle nh, ros::NodeHandle pnh);

 private:
  void onWatermark(const go2_lockstep::Watermark& w);
  void onGroundTruth(const go2_msgs::VictimArray::ConstPtr& msg);
  void onSimStatus(const go2_msgs::SimStatus::ConstPtr& msg);
  void tryProcess();
  bool ready(const go2_lockstep::Watermark& w) const;
  void process(std::int64_t t_ns, const go2_lockstep::Watermark* w);
  void feedUpTo(std::int64_t limit_frontiers, std::int64_t limit_status, std::int64_t limit_tracks,
                std::int64_t limit_maps, std::int64_t limit_cov, std::int64_t limit_sim);
  void publishStatus(double t_s, bool force);
  void finish();
  // Issue 14: asks the evidence node for the bundle (at most bundle_timeout_s_ wall s) and
  // lists what it wrote into info_.bundle_dir / bundle_files.
  void writeBundle(Outcome outcome);
  // Issue 14: once, before the first step: waits (at most bundle_wait_s_ wall s) until the
  // evidence node is up, so its bag holds the mission from the start.
  void waitForEvidence();

  ros::NodeHandle nh_, pnh_;
  bool lockstep_ = false;
  std::string output_dir_;
  MissionInfo info_;
  SupervisorConfig config_;
  std::unique_ptr<MissionSupervisor> core_;
  std::unique_ptr<go2_lockstep::LockstepClient> lockstep_client_;
  ros::Subscriber odom_sub_, frontiers_sub_, status_sub_, tracks_sub_, map_sub_, coverage_sub_,
      sim_status_sub_, gt_sub_;
  ros::Publisher mission_pub_, markers_pub_;
  double last_x_m_ = 0.0, last_y_m_ = 0.0;
  std::string odom_topic_, frontiers_topic_, status_topic_, tracks_topic_, map_topic_,
      coverage_topic_, sim_status_topic_;

  go2_lockstep::StampedInbox<nav_msgs::Odometry::ConstPtr> odom_;
  go2_lockstep::StampedInbox<go2_msgs::FrontierArray::ConstPtr> frontiers_;
  go2_lockstep::StampedInbox<go2_msgs::ControllerStatus::ConstPtr> status_;
  go2_lockstep::StampedInbox<go2_msgs::VictimArray::ConstPtr> tracks_;
  go2_lockstep::StampedInbox<nav_msgs::OccupancyGrid::ConstPtr> map_, coverage_;
  go2_lockstep::StampedInbox<go2_msgs::SimStatus::ConstPtr> sim_status_;
  std::deque<go2_lockstep::Watermark> pending_;

  bool have_ground_truth_ = false;
  bool finished_ = false;
  double explored_m2_ = 0.0, covered_m2_ = 0.0;
  double input_timeout_s_ = 10.0;  // ~lockstep/input_timeout_s
  double last_status_pub_s_ = -1.0;
  Outcome last_outcome_ = Outcome::Running;
  int last_victims_ = 0;
  double last_t_s_ = 0.0;
  ros::WallTime wall_start_;
  std::string bundle_service_;      // ~bundle/service; empty: no bundle
  bool keep_evidence_ = false;      // ~bundle/keep_evidence: a bundle for COMPLETED too
  double bundle_timeout_s_ = 60.0;  // ~bundle/timeout_s (wall s)
  double bundle_wait_s_ = 15.0;     // ~bundle/wait_s (wall s)
  bool bundle_waited_ = false;
};

}  // namespace go2_rescue
