#include "victim_node.h"

#include <go2_msgs/LockstepAck.h>

#include <go2_msgs/VictimArray.h>
#include <go2_msgs/VictimCueArray.h>
#include <go2_params_ros/ros_param_source.h>
#include <std_msgs/Header.h>
#include <visualization_msgs/MarkerArray.h>

#include <Eigen/Geometry>
#include <boost/bind/bind.hpp>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace go2_victims {

namespace {

Eigen::Isometry3d toEigen(const geometry_msgs::Transform& t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(t.translation.x, t.translation.y, t.translation.z);
  T.linear() =
      Eigen::Quaterniond(t.rotation.w, t.rotation.x, t.rotation.y, t.rotation.z).toRotationMatrix();
  return T;
}

geometry_msgs::Point toPoint(const Eigen::Vector3d& p) {
  geometry_msgs::Point m;
  m.x = p.x();
  m.y = p.y();
  m.z = p.z();
  return m;
}

std_msgs::ColorRGBA colour(TrackState s) {
  std_msgs::ColorRGBA c;
  c.a = 0.9f;
  switch (s) {
    case TrackState::Tentative:  // yellow
      c.r = 1.0f;
      c.g = 0.85f;
      break;
    case TrackState::Confirmed:  // green
      c.g = 0.9f;
      c.b = 0.2f;
      break;
    case TrackState::Rejected:  // grey
      c.r = c.g = c.b = 0.5f;
      break;
  }
  return c;
}

std::uint8_t toMsgState(TrackState s) {
  switch (s) {
    case TrackState::Tentative:
      return go2_msgs::Victim::TENTATIVE;
    case TrackState::Confirmed:
      return go2_msgs::Victim::CONFIRMED;
    case TrackState::Rejected:
      return go2_msgs::Victim::REJECTED;
  }
  return go2_msgs::Victim::TENTATIVE;
}

}  // namespace

VictimNodeParams VictimNode::readParams(const ros::NodeHandle& pnh) {
  const go2_params::RosParamSource src(pnh);
  VictimNodeParams p;
  go2_params::readNonEmpty(src, "map_frame", p.map_frame);
  go2_params::readBool(src, "lockstep", p.lockstep);
  go2_params::readNonEmpty(src, "lockstep_name", p.lockstep_name);
  go2_params::readInRange(src, "sync_queue_size", p.sync_queue_size, 1, 1000);
  go2_params::readInRange(src, "lockstep_tf_wait_s", p.lockstep_tf_wait_s, 0.0, 60.0);
  p.core = readVictimConfig(src);
  return p;
}

VictimNode::VictimNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh)
    : nh_(nh),
      pnh_(pnh),
      params_(readParams(pnh)),
      detector_(params_.core.detector),
      tracker_(params_.core.tracker),
      tf_listener_(tf_buffer_) {
  for (const char* k :
       {"frames_received", "frames_processed", "frames_skipped", "skipped_no_camera_info",
        "skipped_bad_encoding", "skipped_bad_size", "skipped_missing_tf", "skipped_nan_depth",
        "skipped_bad_intrinsics", "skipped_bad_pose", "skipped_out_of_order", "cues", "tracks",
        "tentative", "confirmed", "rejected", "acks"}) {
    stats_[k] = 0;
  }
  cues_pub_ = nh_.advertise<go2_msgs::VictimCueArray>("victims/cues", 10);
  tracks_pub_ = nh_.advertise<go2_msgs::VictimArray>("victims/tracks", 10);
  markers_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("victims/markers", 1, true);
  stats_pub_ = pnh_.advertise<diagnostic_msgs::DiagnosticStatus>("stats", 1, true);
  if (params_.lockstep) {
    // Protocol rule 4: answer only once the sim listens to our acks, so subscribe to the
    // camera only when the ack topic has a subscriber (never blocks onInit()).
    ack_pub_ = nh_.advertise<go2_msgs::LockstepAck>(
        "sim/lockstep_ack", 100,
        boost::bind(&VictimNode::onAckConnect, this, boost::placeholders::_1),
        ros::SubscriberStatusCallback());
    if (ack_pub_.getNumSubscribers() > 0) {
      subscribe();
    }
  } else {
    subscribe();
  }
  publishStats(ros::Time(0));
  ROS_INFO("victims: detector + tracker ready (lockstep %s, map frame '%s')",
           params_.lockstep ? "on" : "off", params_.map_frame.c_str());
}

void VictimNode::onAckConnect(const ros::SingleSubscriberPublisher&) {
  subscribe();
}

void VictimNode::subscribe() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (subscribed_) {
    return;
  }
  subscribed_ = true;
  const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
  rgb_sub_ = std::make_unique<message_filters::Subscriber<sensor_msgs::Image>>(
      nh_, "camera/color/image_raw", params_.sync_queue_size, hints);
  depth_sub_ = std::make_unique<message_filters::Subscriber<sensor_msgs::Image>>(
      nh_, "camera/depth/image_raw", params_.sync_queue_size, hints);
  info_sub_ = std::make_unique<message_filters::Subscriber<sensor_msgs::CameraInfo>>(
      nh_, "camera/color/camera_info", params_.sync_queue_size, hints);
  sync_ = std::make_unique<message_filters::Synchronizer<SyncPolicy>>(
      SyncPolicy(params_.sync_queue_size), *rgb_sub_, *depth_sub_, *info_sub_);
  using boost::placeholders::_1;
  using boost::placeholders::_2;
  using boost::placeholders::_3;
  sync_->registerCallback(boost::bind(&VictimNode::onFrame, this, _1, _2, _3));
  sync_->registerDropCallback(boost::bind(&VictimNode::onDropped, this, _1, _2, _3));
}

void VictimNode::onDropped(const sensor_msgs::ImageConstPtr& rgb,
                           const sensor_msgs::ImageConstPtr& depth,
                           const sensor_msgs::CameraInfoConstPtr& info) {
  std::lock_guard<std::mutex> lock(mutex_);
  count("frames_skipped");
  count(!info ? "skipped_no_camera_info" : "skipped_incomplete");
  ROS_WARN_THROTTLE(
      5.0, "victims: frame without its %s dropped",
      !info ? "camera_info" : (!rgb ? "colour image" : (!depth ? "depth image" : "?")));
}

void VictimNode::onFrame(const sensor_msgs::ImageConstPtr& rgb,
                         const sensor_msgs::ImageConstPtr& depth,
                         const sensor_msgs::CameraInfoConstPtr& info) {
  std::lock_guard<std::mutex> lock(mutex_);
  count("frames_received");
  const ros::Time stamp = rgb->header.stamp;
  if (!last_stamp_.isZero() && stamp <= last_stamp_) {
    count("frames_skipped");
    count("skipped_out_of_order");
    return;  // already answered for a later stamp
  }
  last_stamp_ = stamp;
  const std::string skipped = process(*rgb, *depth, *info);
  if (skipped.empty()) {
    count("frames_processed");
  } else {
    count("frames_skipped");
    count("skipped_" + skipped);
    ROS_WARN_THROTTLE(5.0, "victims: frame %.3f skipped: %s", stamp.toSec(), skipped.c_str());
  }
  // Outputs for every frame (unchanged tracks for a skipped one), then the ack.
  publish(stamp);
  publishStats(stamp);
  if (params_.lockstep) {
    // go2_msgs/LockstepAck: the frame is done, and cues and tracks stamped with it are out
    // (the watermark announces them to the planner and the supervisor).
    go2_msgs::LockstepAck ack;
    ack.header.stamp = stamp;
    ack.header.frame_id = params_.lockstep_name;
    for (const ros::Publisher* p : {&cues_pub_, &tracks_pub_}) {
      go2_msgs::TopicStamp t;
      t.topic = p->getTopic();
      t.stamp = stamp;
      ack.outputs.push_back(t);
    }
    ack_pub_.publish(ack);
    count("acks");
  }
}

std::string VictimNode::process(const sensor_msgs::Image& rgb, const sensor_msgs::Image& depth,
                                const sensor_msgs::CameraInfo& info) {
  if (rgb.encoding != "rgb8" || depth.encoding != "32FC1" || depth.is_bigendian) {
    return "bad_encoding";
  }
  if (rgb.width != depth.width || rgb.height != depth.height || info.width != rgb.width ||
      info.height != rgb.height || rgb.step < 3 * rgb.width || depth.step < 4 * depth.width ||
      rgb.data.size() < static_cast<std::size_t>(rgb.step) * rgb.height ||
      depth.data.size() < static_cast<std::size_t>(depth.step) * depth.height ||
      depth.step % 4 != 0) {
    return "bad_size";
  }
  Eigen::Isometry3d T_map_camera;
  // tf2 reads time 0 as "the latest transform", which depends on arrival timing; the first
  // frame of a run (stamp 0) is looked up 1 ns later instead (interpolated, deterministic).
  const ros::Time at = rgb.header.stamp.isZero() ? ros::Time(0, 1) : rgb.header.stamp;
  if (params_.lockstep) {
    // The sim waits for this frame's ack, so wait (wall clock, bounded) for its transform
    // rather than skip it: whether a frame is used must not depend on tf arrival timing
    // (robot_state_publisher's static frames at start-up).
    const ros::WallTime until =
        ros::WallTime::now() + ros::WallDuration(params_.lockstep_tf_wait_s);
    while (!tf_buffer_.canTransform(params_.map_frame, rgb.header.frame_id, at) &&
           ros::WallTime::now() < until && ros::ok()) {
      ros::WallDuration(0.002).sleep();
    }
  }
  try {
    T_map_camera =
        toEigen(tf_buffer_.lookupTransform(params_.map_frame, rgb.header.frame_id, at).transform);
  } catch (const tf2::TransformException& e) {
    ROS_WARN_THROTTLE(5.0, "victims: no transform %s <- %s at %.3f: %s", params_.map_frame.c_str(),
                      rgb.header.frame_id.c_str(), rgb.header.stamp.toSec(), e.what());
    return "missing_tf";
  }
  const RgbView rv{rgb.data.data(), rgb.step, static_cast<int>(rgb.width),
                   static_cast<int>(rgb.height)};
  const DepthView dv{reinterpret_cast<const float*>(depth.data.data()), depth.step,
                     static_cast<int>(depth.width), static_cast<int>(depth.height)};
  const PinholeIntrinsics K{info.K[0], info.K[4], info.K[2], info.K[5]};
  const double t = rgb.header.stamp.toSec();
  const FrameStatus s = detector_.detect(rv, dv, K, T_map_camera, t, cues_);
  if (s != FrameStatus::Ok) {
    return toString(s);
  }
  count("cues", static_cast<long>(cues_.size()));
  CameraView view;
  view.depth = dv;
  view.intrinsics = K;
  view.T_map_camera = T_map_camera;
  const TrackerUpdate u = tracker_.update(cues_, view, t);
  for (int id : u.confirmed_ids) {
    for (const Track& tr : tracker_.tracks()) {
      if (tr.id == id) {
        ROS_INFO(
            "victims: CONFIRMED victim track %d at (%.2f, %.2f) at sim time %.2f s "
            "(%d observations, %d with head, first seen %.2f s)",
            id, tr.position_m.x(), tr.position_m.y(), tr.confirmed_s, tr.observation_count,
            tr.head_observation_count, tr.first_seen_s);
      }
    }
  }
  for (int id : u.rejected_ids) {
    ROS_INFO("victims: track %d rejected (no head up close) at sim time %.2f s", id, t);
  }
  return "";
}

void VictimNode::publish(const ros::Time& stamp) {
  auto cues = boost::make_shared<go2_msgs::VictimCueArray>();
  auto tracks = boost::make_shared<go2_msgs::VictimArray>();
  auto markers = boost::make_shared<visualization_msgs::MarkerArray>();
  cues->header.stamp = tracks->header.stamp = stamp;
  cues->header.frame_id = tracks->header.frame_id = params_.map_frame;
  visualization_msgs::Marker clear;
  clear.action = visualization_msgs::Marker::DELETEALL;
  markers->markers.push_back(clear);
  long tentative = 0, confirmed = 0, rejected = 0;
  for (const Track& t : tracker_.tracks()) {
    go2_msgs::Victim v;
    v.id = static_cast<std::uint32_t>(t.id);
    v.state = toMsgState(t.state);
    v.position = toPoint(t.position_m);
    v.confidence = static_cast<float>(t.confidence);
    v.observation_count = static_cast<std::uint32_t>(t.observation_count);
    v.first_seen = ros::Time(t.first_seen_s);
    if (t.state == TrackState::Confirmed) {
      v.confirmed_stamp = ros::Time(t.confirmed_s);
    }
    v.label = t.head_observation_count > 0 ? "head_seen" : "no_head";
    tracks->victims.push_back(v);
    if (t.state == TrackState::Tentative) {
      go2_msgs::VictimCue c;
      c.header = cues->header;
      c.id = v.id;
      c.position = v.position;
      c.confidence = v.confidence;
      c.range_m = static_cast<float>(t.last_range_m);
      c.source = "colour_blob";
      cues->cues.push_back(c);
    }
    tentative += t.state == TrackState::Tentative;
    confirmed += t.state == TrackState::Confirmed;
    rejected += t.state == TrackState::Rejected;

    visualization_msgs::Marker m;
    m.header = tracks->header;
    m.ns = "victim_tracks";
    m.id = t.id;
    m.type = visualization_msgs::Marker::CYLINDER;
    m.pose.position = v.position;
    m.pose.orientation.w = 1.0;
    m.scale.x = m.scale.y = 0.5;
    m.scale.z = 0.1;
    m.color = colour(t.state);
    markers->markers.push_back(m);
    visualization_msgs::Marker label = m;
    label.ns = "victim_labels";
    label.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
    label.pose.position.z += 0.8;
    label.scale.x = label.scale.y = 0.0;
    label.scale.z = 0.3;
    char text[96];
    std::snprintf(text, sizeof(text), "victim %d %s %.2f (%d obs)", t.id, toString(t.state),
                  t.confidence, t.observation_count);
    label.text = text;
    markers->markers.push_back(label);
  }
  stats_["tracks"] = static_cast<long>(tracker_.tracks().size());
  stats_["tentative"] = tentative;
  stats_["confirmed"] = confirmed;
  stats_["rejected"] = rejected;
  cues_pub_.publish(cues);
  tracks_pub_.publish(tracks);
  markers_pub_.publish(markers);
}

void VictimNode::publishStats(const ros::Time& stamp) {
  auto s = boost::make_shared<diagnostic_msgs::DiagnosticStatus>();
  s->name = "victims";
  s->hardware_id = "sim_time " + std::to_string(stamp.toSec());
  const long skipped = stats_["frames_skipped"];
  s->level =
      skipped > 0 ? diagnostic_msgs::DiagnosticStatus::WARN : diagnostic_msgs::DiagnosticStatus::OK;
  s->message = skipped > 0 ? "some frames skipped" : "ok";
  for (const auto& kv : stats_) {
    diagnostic_msgs::KeyValue v;
    v.key = kv.first;
    v.value = std::to_string(kv.second);
    s->values.push_back(v);
  }
  stats_pub_.publish(s);
}

}  // namespace go2_victims
