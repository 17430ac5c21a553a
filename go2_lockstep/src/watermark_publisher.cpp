#include <go2_lockstep_ros/watermark_publisher.h>
#include <go2_msgs/LockstepWatermark.h>

#include <stdexcept>

namespace go2_lockstep {

WatermarkPublisher::WatermarkPublisher(ros::NodeHandle& nh, AckCallback on_ack)
    : nh_(nh), on_ack_(std::move(on_ack)) {
  watermark_pub_ = nh_.advertise<go2_msgs::LockstepWatermark>("sim/lockstep_watermark", 100, true);
  ack_sub_ = nh_.subscribe("sim/lockstep_ack", 1000, &WatermarkPublisher::onAck, this,
                           ros::TransportHints().tcpNoDelay());
}

void WatermarkPublisher::onAck(const go2_msgs::LockstepAck::ConstPtr& msg) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& o : msg->outputs)
      book_.acknowledged(o.topic, static_cast<std::int64_t>(o.stamp.toNSec()));
  }
  try {
    on_ack_(msg->header.frame_id, msg->header.stamp);
  } catch (const std::invalid_argument& e) {
    ROS_WARN_THROTTLE(5.0, "lockstep: acknowledgement ignored: %s", e.what());
  }
}

void WatermarkPublisher::acknowledgedOutputs(const std::vector<std::string>& outputs,
                                             const ros::Time& stamp) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (const std::string& t : outputs)
    book_.acknowledged(t, static_cast<std::int64_t>(stamp.toNSec()));
}

void WatermarkPublisher::freeze() {
  std::lock_guard<std::mutex> lock(mutex_);
  book_.freeze();
}

void WatermarkPublisher::publish(std::uint64_t step, const ros::Time& t_k,
                                 const std::map<std::string, ros::Time>& own) {
  std::map<std::string, std::int64_t> own_ns;
  for (const auto& kv : own)
    own_ns[kv.first] = static_cast<std::int64_t>(kv.second.toNSec());
  Watermark w;
  {
    std::lock_guard<std::mutex> lock(mutex_);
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

}  // namespace go2_lockstep
