// ROS layer of the frontier planner: subscriptions, tf, parameters, pluginlib
// scorer, publications. All planning logic is in FrontierPlannerCore. Used by
// the nodelet and the node alike; throws std::runtime_error naming the
// parameter on bad configuration.
#pragma once

#include <go2_frontier/frontier_planner_core.h>
#include <go2_frontier/frontier_scorer.h>
#include <go2_msgs/ControllerStatus.h>
#include <go2_msgs/FrontierArray.h>
#include <go2_msgs/VictimCueArray.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include <memory>
#include <pluginlib/class_loader.hpp>
#include <string>
#include <vector>

namespace go2_frontier {

class FrontierPlannerRos {
 public:
  FrontierPlannerRos(ros::NodeHandle nh, ros::NodeHandle pnh);

 private:
  void readParams();
  void loadScorer();
  void onMap(const nav_msgs::OccupancyGrid::ConstPtr& msg);
  void onCoverage(const nav_msgs::OccupancyGrid::ConstPtr& msg);
  void onTerrain(const nav_msgs::OccupancyGrid::ConstPtr& msg);
  void onCues(const go2_msgs::VictimCueArray::ConstPtr& msg);
  void onStatus(const go2_msgs::ControllerStatus::ConstPtr& msg);
  void onTimer(const ros::TimerEvent&);
  void planCycle(const char* reason);
  bool lookupRobot(Eigen::Vector2d& robot_m);
  bool toGrid(const nav_msgs::OccupancyGrid& msg, const char* topic, OccupancyGrid& out);
  void publishPlan(const std::vector<Eigen::Vector2d>& plan_m, const Eigen::Vector2d& look_at_m);
  void publishFrontiers(const CycleResult& result, bool finished);
  void publishMarkers(const CycleResult& result);

  ros::NodeHandle nh_;
  ros::NodeHandle pnh_;

  // parameters (README: "Parameters")
  double planner_frequency_ = 1.0;
  double progress_timeout_ = 30.0;
  std::string robot_base_frame_ = "base";
  std::string global_frame_ = "map";
  bool visualize_ = true;
  std::string scorer_name_ = "go2_frontier/SituationAwareScorer";
  bool return_to_start_ = false;
  int finished_after_cycles_ = 3;
  int label_top_n_ = 3;
  double tf_timeout_s_ = 0.2;
  double goal_replan_shift_m_ = 0.5;
  FrontierPlannerParams core_params_;

  pluginlib::ClassLoader<FrontierScorer> loader_;  // must outlive scorer_
  std::shared_ptr<FrontierScorer> scorer_;
  std::unique_ptr<FrontierPlannerCore> core_;

  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;

  ros::Subscriber map_sub_, coverage_sub_, terrain_sub_, cues_sub_, status_sub_;
  ros::Publisher frontiers_pub_, plan_pub_, markers_pub_;
  ros::Timer timer_;

  OccupancyGrid map_, coverage_, terrain_;
  bool have_map_ = false, have_coverage_ = false, have_terrain_ = false;
  std::vector<VictimCuePoint> cues_;

  // header.seq of the plans: 0, 1, 2, ... -- the same numbers roscpp's publisher
  // writes into the serialized header, so intra- and inter-process subscribers
  // (and their ControllerStatus.plan_seq) agree.
  uint32_t plan_count_ = 0;
  bool has_plan_ = false;
  uint32_t plan_seq_ = 0;  // of the last published plan
  bool handled_status_ = false;
  uint32_t handled_status_seq_ = 0;  // plan_seq of the last terminal status handled
  bool force_plan_ = true;
  bool has_published_goal_ = false;
  Eigen::Vector2d published_goal_m_ = Eigen::Vector2d::Zero();
  int no_frontier_cycles_ = 0;
  bool finished_ = false;
  bool returned_to_start_ = false;
  bool have_start_ = false;
  Eigen::Vector2d start_m_ = Eigen::Vector2d::Zero();

  // counters for bad input (logged throttled)
  uint64_t tf_failures_ = 0;
  uint64_t bad_maps_ = 0;
  uint64_t bad_cues_ = 0;
  uint64_t cycles_ = 0;
};

}  // namespace go2_frontier
