#include "lockstep_ros.h"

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
  spinner_ = std::make_unique<ros::AsyncSpinner>(1, &queue_);
  spinner_->start();
}

LockstepAckListener::~LockstepAckListener() {
  spinner_->stop();
  sub_.shutdown();
}

void LockstepAckListener::onAck(const std_msgs::Header::ConstPtr& msg) {
  try {
    barrier_.acknowledge(msg->frame_id, lockstepStepOf(msg->stamp.toSec(), step_s_));
  } catch (const std::invalid_argument& e) {
    ++unknown_;
    ROS_WARN_THROTTLE(5.0, "%s", e.what());
  }
}

}  // namespace go2_sim_bullet
