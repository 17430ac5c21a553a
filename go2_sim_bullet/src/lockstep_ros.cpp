#include "lockstep_ros.h"

#include <go2_msgs/LockstepWatermark.h>

#include <cmath>
#include <stdexcept>

namespace go2_sim_bullet {

LockstepAckListener::LockstepAckListener(const ros::NodeHandle& nh, LockstepBarrier& barrier,
                                         double step_s, const std::string& topic)
    : barrier_(barrier), step_s_(step_s), nh_(nh) {
  if (!std::isfinite(step_s) || step_s <= 0.0) {
    throw std::invalid_argument("lockstep step period must be finite and > 0");
  }
  nh_.setCallbackQueue(&queue_);
  sub_ = nh_.subscribe(topic, 100, &LockstepAckListener::onAck, this,
                       ros::TransportHints().tcpNoDelay());
  watermark_pub_ =
      ros::NodeHandle(nh).advertise<go2_msgs::LockstepWatermark>("sim/lockstep_watermark", 100);
  spinner_ = std::make_unique<ros::AsyncSpinner>(1, &queue_);
  spinner_->start();
}

LockstepAckListener::~LockstepAckListener() {
  spinner_->stop();
  sub_.shutdown();
}

void LockstepAckListener::onAck(const go2_msgs::LockstepAck::ConstPtr& msg) {
  {
    // Outputs first: once the barrier is released the book may be frozen.
    std::lock_guard<std::mutex> lock(book_mutex_);
    for (const auto& o : msg->outputs)
      book_.acknowledged(o.topic, static_cast<std::int64_t>(o.stamp.toNSec()));
  }
  try {
    barrier_.acknowledge(msg->header.frame_id, lockstepStepOf(msg->header.stamp.toSec(), step_s_));
  } catch (const std::invalid_argument& e) {
    ++unknown_;
    ROS_WARN_THROTTLE(5.0, "%s", e.what());
  }
}

void LockstepAckListener::acknowledgedOutputs(const std::vector<std::string>& outputs,
                                              const ros::Time& stamp) {
  std::lock_guard<std::mutex> lock(book_mutex_);
  for (const std::string& t : outputs)
    book_.acknowledged(t, static_cast<std::int64_t>(stamp.toNSec()));
}

void LockstepAckListener::freeze() {
  std::lock_guard<std::mutex> lock(book_mutex_);
  book_.freeze();
}

void LockstepAckListener::publishWatermark(std::uint64_t step, const ros::Time& t_k,
                                           const std::map<std::string, ros::Time>& own) {
  std::map<std::string, std::int64_t> own_ns;
  for (const auto& kv : own)
    own_ns[kv.first] = static_cast<std::int64_t>(kv.second.toNSec());
  go2_lockstep::Watermark w;
  {
    std::lock_guard<std::mutex> lock(book_mutex_);
    w = book_.make(step, static_cast<std::int64_t>(t_k.toNSec()), own_ns);
  }
  auto msg = boost::make_shared<go2_msgs::LockstepWatermark>();
  msg->header.stamp = t_k;
  msg->step = step;
  for (const auto& kv : w.topics) {
    go2_msgs::TopicStamp t;
    t.topic = kv.first;
    t.stamp.fromNSec(static_cast<std::uint64_t>(kv.second));
    msg->topics.push_back(t);
  }
  watermark_pub_.publish(msg);
}

}  // namespace go2_sim_bullet
