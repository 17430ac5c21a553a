#pragma once
// ROS shell around go2_mapping::OccupancyMapper, named and parameterised like
// octomap_server where they overlap. Constructed by the nodelet and by the
// node with the handles they own; throws std::runtime_error naming the
// parameter when a parameter has the wrong type or is out of range
// (readMapperNodeConfig over the private handle).
#include <memory>
#include <mutex>
#include <string>

#include <diagnostic_msgs/DiagnosticStatus.h>
#include <go2_msgs/SaveMap.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_srvs/Empty.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include "go2_mapping/occupancy_mapper.h"

#include <go2_lockstep_ros/lockstep_client.h>

#include <deque>

namespace go2_mapping {

struct ServerCounters {
  uint64_t clouds_received = 0, clouds_inserted = 0, clouds_dropped_tf = 0, clouds_dropped_bad = 0;
  uint64_t depth_received = 0, depth_used = 0, depth_dropped_tf = 0, depth_dropped_no_info = 0,
           depth_dropped_bad = 0;
  double last_insert_ms = 0, last_layers_ms = 0;
};

class OctomapServer {
 public:
  OctomapServer(ros::NodeHandle nh, ros::NodeHandle pnh);

 private:
  void onPoints(const sensor_msgs::PointCloud2ConstPtr& msg);
  void onDepth(const sensor_msgs::ImageConstPtr& msg);
  void onCameraInfo(const sensor_msgs::CameraInfoConstPtr& msg);
  bool onReset(std_srvs::Empty::Request& req, std_srvs::Empty::Response& res);
  bool onSaveMap(go2_msgs::SaveMap::Request& req, go2_msgs::SaveMap::Response& res);
  bool lookup(const std::string& target, const std::string& source, const ros::Time& stamp,
              Eigen::Isometry3d* out);
  void publishMaps(const ros::Time& stamp, bool projection_and_terrain, bool coverage);
  void publishCleared(const ros::Time& stamp);
  void publishMarkers(const ros::Time& stamp);
  void publishStats();
  void processDepth(const sensor_msgs::ImageConstPtr& msg);
  void acknowledge(const std::string& consumer, const ros::Time& stamp);
  // Lockstep: the boundary's publication and acknowledgements (see octomap_server.cpp).
  void onWatermark(const go2_lockstep::Watermark& w);
  void tryBoundary();
  // Lockstep: a scan (or depth frame) is handled, however its callback returns.
  void markHandled(bool scan, const ros::Time& stamp);
  struct HandledOnExit {
    OctomapServer* self;
    ros::Time stamp;
    bool scan;
    ~HandledOnExit() { self->markHandled(scan, stamp); }
  };

  ros::NodeHandle nh_, pnh_;
  MapperNodeConfig params_;  // readMapperNodeConfig over pnh, once
  std::unique_ptr<OccupancyMapper> mapper_;
  tf2_ros::Buffer tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  ros::Subscriber points_sub_, depth_sub_, info_sub_;
  ros::Publisher projected_pub_, coverage_pub_, terrain_pub_, markers_pub_, stats_pub_;
  ros::ServiceServer reset_srv_, save_srv_;
  std::mutex mutex_;
  sensor_msgs::CameraInfoConstPtr camera_info_;
  ServerCounters counters_;
  CellBox published_box_;  // geometry of the last published grids
  nav_msgs::OccupancyGrid projected_msg_, coverage_msg_, terrain_msg_;
  ros::WallTime last_markers_, last_coverage_;
  std::vector<octomap::point3d> points_;
  std::vector<uint8_t> ground_;
  std::unique_ptr<go2_lockstep::LockstepClient> lockstep_;
  // Lockstep: depth frames whose camera_info (same stamp, another connection) has not
  // arrived yet; processed in stamp order when it does.
  std::deque<sensor_msgs::ImageConstPtr> pending_depth_;
  // Lockstep: watermarks not yet answered, and what was handled since the last boundary.
  std::deque<go2_lockstep::Watermark> pending_boundaries_;
  std::string points_topic_, depth_topic_;
  std::int64_t scan_done_ns_ = -1, depth_done_ns_ = -1;  // newest handled input stamps
  bool scan_unacked_ = false, depth_unacked_ = false;
  bool maps_changed_ = false, coverage_changed_ = false;
};

}  // namespace go2_mapping
