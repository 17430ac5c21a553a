// The victim node's ROS side: colour + depth frames (exact stamps) and camera_info ->
// VictimDetector -> VictimTracker; publishes victims/cues (TENTATIVE tracks, s_v),
// victims/tracks (all), victims/markers, ~stats; in lockstep acks every processed frame
// on sim/lockstep_ack after publishing its outputs. Built from (nh, pnh) by the nodelet
// and by victim_node. Sim time from the image stamps only.
#pragma once

#include <diagnostic_msgs/DiagnosticStatus.h>
#include <go2_victims/victim_config.h>
#include <go2_victims/victim_detector.h>
#include <go2_victims/victim_tracker.h>
#include <message_filters/subscriber.h>
#include <message_filters/sync_policies/exact_time.h>
#include <message_filters/synchronizer.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <map>
#include <memory>
#include <mutex>
#include <string>

namespace go2_victims {

struct VictimNodeParams {
  std::string map_frame = "map";
  bool lockstep = false;
  std::string lockstep_name = "victims";
  int sync_queue_size = 10;
  double lockstep_tf_wait_s = 5.0;  // lockstep: wall time a frame may wait for its transform
  VictimConfig core;
};

class VictimNode {
 public:
  // Reads and validates every parameter (throws std::invalid_argument naming it) before
  // anything is advertised or subscribed.
  VictimNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);

  static VictimNodeParams readParams(const ros::NodeHandle& pnh);

 private:
  // Colour, depth and the colour camera_info of one frame, by exact stamp (the sim stamps
  // all three with the frame's sample time), so no frame depends on arrival order.
  using SyncPolicy =
      message_filters::sync_policies::ExactTime<sensor_msgs::Image, sensor_msgs::Image,
                                                sensor_msgs::CameraInfo>;
  void subscribe();
  void onAckConnect(const ros::SingleSubscriberPublisher&);
  void onFrame(const sensor_msgs::ImageConstPtr& rgb, const sensor_msgs::ImageConstPtr& depth,
               const sensor_msgs::CameraInfoConstPtr& info);
  // A colour or depth image whose partners (same stamp) never came: counted, not processed.
  void onDropped(const sensor_msgs::ImageConstPtr& rgb, const sensor_msgs::ImageConstPtr& depth,
                 const sensor_msgs::CameraInfoConstPtr& info);
  // Returns the reason a frame is skipped, or an empty string after processing it.
  std::string process(const sensor_msgs::Image& rgb, const sensor_msgs::Image& depth,
                      const sensor_msgs::CameraInfo& info);
  void publish(const ros::Time& stamp);
  void publishStats(const ros::Time& stamp);
  void count(const std::string& key, long n = 1) { stats_[key] += n; }

  ros::NodeHandle nh_, pnh_;
  VictimNodeParams params_;
  VictimDetector detector_;
  VictimTracker tracker_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  ros::Publisher cues_pub_, tracks_pub_, markers_pub_, stats_pub_, ack_pub_;
  std::unique_ptr<message_filters::Subscriber<sensor_msgs::Image>> rgb_sub_, depth_sub_;
  std::unique_ptr<message_filters::Subscriber<sensor_msgs::CameraInfo>> info_sub_;
  std::unique_ptr<message_filters::Synchronizer<SyncPolicy>> sync_;
  std::mutex mutex_;  // one frame at a time, in arrival order
  bool subscribed_ = false;
  ros::Time last_stamp_;
  std::vector<Cue> cues_;
  std::map<std::string, long> stats_;
};

}  // namespace go2_victims
