// ROS layer of the frontier planner: parameters (go2_params::RosParamSource ->
// readFrontierPlannerConfig), the pluginlib scorer, subscriptions, tf,
// publications, the timer or the lockstep schedule. The planning and the
// mission logic are in FrontierMission / FrontierPlannerCore (ROS-free). Used by
// the nodelet and the node alike; throws std::runtime_error naming the
// parameter on bad configuration.
#pragma once

#include <go2_frontier/frontier_mission.h>
#include <go2_frontier/frontier_planner_config.h>
#include <go2_frontier/frontier_scorer.h>
#include <go2_lockstep_ros/lockstep_client.h>
#include <go2_msgs/ControllerStatus.h>
#include <go2_msgs/FrontierArray.h>
#include <go2_msgs/VictimCueArray.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include <memory>
#include <mutex>
#include <pluginlib/class_loader.hpp>
#include <string>
#include <vector>

namespace go2_frontier {

class FrontierPlannerRos {
 public:
  FrontierPlannerRos(ros::NodeHandle nh, ros::NodeHandle pnh);

 private:
  void loadScorer();
  void onMap(const nav_msgs::OccupancyGrid::ConstPtr& msg);
  void onCoverage(const nav_msgs::OccupancyGrid::ConstPtr& msg);
  void onTerrain(const nav_msgs::OccupancyGrid::ConstPtr& msg);
  void onCues(const go2_msgs::VictimCueArray::ConstPtr& msg);
  void onStatus(const go2_msgs::ControllerStatus::ConstPtr& msg);
  void onTimer(const ros::TimerEvent&);
  // One cycle at sim time `now`; `lockstep`: wait for the pose at `now`,
  // publish plan and frontiers whatever happens, then acknowledge `now`.
  void planCycle(const char* reason, const ros::Time& now, bool lockstep);
  bool lookupRobot(const ros::Time& stamp, bool wait_for_stamp, Eigen::Vector2d& robot_m);
  bool toGrid(const nav_msgs::OccupancyGrid& msg, const char* topic, OccupancyGrid& out);
  void publishPlan(const Plan& plan);
  void publishFrontiers(const ros::Time& now, const MissionStep* step);
  void publishMarkers(const CycleResult& result);

  ros::NodeHandle nh_;
  ros::NodeHandle pnh_;
  FrontierPlannerConfig config_;

  pluginlib::ClassLoader<FrontierScorer> loader_;  // must outlive scorer_
  std::shared_ptr<FrontierScorer> scorer_;
  std::unique_ptr<FrontierMission> mission_;

  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;

  std::mutex mutex_;  // nodelet callbacks may run on several threads
  ros::Subscriber map_sub_, coverage_sub_, terrain_sub_, cues_sub_, status_sub_;
  ros::Publisher frontiers_pub_, plan_pub_, markers_pub_;
  ros::Timer timer_;

  OccupancyGrid map_, coverage_, terrain_;
  bool have_map_ = false, have_coverage_ = false, have_terrain_ = false;
  std::vector<VictimCuePoint> cues_;

  int64_t period_ns_ = 1000000000;  // planning period in sim time
  int64_t last_cycle_index_ = -1;   // lockstep: last multiple of the period handled
  // Lockstep watermark (go2_sim_bullet/README.md): a cycle at a multiple of the period uses
  // exactly the inputs the watermark of that step admits.
  std::unique_ptr<go2_lockstep::LockstepClient> ls_client_;
  ros::Time plan_stamp_sent_;  // stamp (id) of the last plan published
  std::unique_ptr<go2_lockstep::WatermarkQueue> ls_queue_;
  std::mutex gate_mutex_;
  go2_lockstep::StampedInbox<nav_msgs::OccupancyGrid::ConstPtr> map_in_, coverage_in_, terrain_in_;
  go2_lockstep::StampedInbox<go2_msgs::VictimCueArray::ConstPtr> cues_in_;
  go2_lockstep::StampedInbox<go2_msgs::ControllerStatus::ConstPtr> status_in_;
  bool lockstepReady(const go2_lockstep::Watermark& w) const;
  void lockstepStep(const go2_lockstep::Watermark& w);

  // counters for bad input (logged throttled)
  uint64_t tf_failures_ = 0;
  uint64_t bad_maps_ = 0;
  uint64_t bad_cues_ = 0;
  uint64_t cycles_ = 0;
};

}  // namespace go2_frontier
