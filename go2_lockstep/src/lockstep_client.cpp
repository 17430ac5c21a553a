#include <go2_lockstep_ros/lockstep_client.h>
#include <go2_msgs/LockstepAck.h>

#include <chrono>
#include <functional>
#include <thread>

namespace go2_lockstep {
namespace {

// Polls `done` every 5 ms for up to `timeout_s` wall seconds (or until ROS shuts down).
bool waitUntil(const std::function<bool()>& done, double timeout_s) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!done()) {
    if (std::chrono::steady_clock::now() > until || !ros::ok())
      return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

}  // namespace

Watermark fromMsg(const go2_msgs::LockstepWatermark& msg) {
  Watermark w;
  w.step = msg.step;
  w.stamp_ns = toNs(msg.header.stamp);
  for (const auto& t : msg.topics)
    w.topics[t.topic] = toNs(t.stamp);
  return w;
}

LockstepClient::LockstepClient(ros::NodeHandle& nh, std::string name, WatermarkCallback cb)
    : name_(std::move(name)), on_watermark_(std::move(cb)), nh_(nh) {
  ack_pub_ = nh.advertise<go2_msgs::LockstepAck>("sim/lockstep_ack", 100);
}

void LockstepClient::start() {
  if (on_watermark_ && !watermark_sub_) {
    watermark_sub_ = nh_.subscribe("sim/lockstep_watermark", 100, &LockstepClient::onWatermark,
                                   this, ros::TransportHints().tcpNoDelay());
  }
}

void LockstepClient::onWatermark(const go2_msgs::LockstepWatermark::ConstPtr& msg) {
  on_watermark_(fromMsg(*msg));
}

void LockstepClient::expectInputs(std::vector<ros::Subscriber> inputs, double timeout_s) {
  inputs_ = std::move(inputs);
  input_timeout_s_ = timeout_s;
  inputs_waited_ = false;
}

void LockstepClient::waitForInputs() {
  if (inputs_waited_)
    return;
  inputs_waited_ = true;
  auto missing = [this] {
    std::string list;
    for (const ros::Subscriber& s : inputs_) {
      if (s && s.getNumPublishers() == 0)
        list += (list.empty() ? "" : ", ") + s.getTopic();
    }
    return list;
  };
  if (input_timeout_s_ > 0.0 && !waitUntil([&] { return missing().empty(); }, input_timeout_s_))
    ROS_WARN(
        "lockstep: %s: no publisher connected after %.1f s on %s; messages published "
        "before the connection are missed and runs may differ",
        name_.c_str(), input_timeout_s_, missing().c_str());
}

void LockstepClient::acknowledge(const ros::Time& stamp, const std::string& consumer) {
  waitForInputs();
  // An ack published before the simulator's subscription exists would be lost (and the
  // simulator would wait for it until its timeout): only the first ones can wait here.
  if (!connected() && !waitConnected(10.0))
    ROS_WARN("lockstep: %s: nobody subscribes to %s yet", consumer.c_str(),
             ack_pub_.getTopic().c_str());
  auto ack = boost::make_shared<go2_msgs::LockstepAck>();
  ack->header.stamp = stamp;
  ack->header.frame_id = consumer;
  ack->header.seq = ++acks_;
  for (const auto& kv : ledger_.outputs()) {
    go2_msgs::TopicStamp t;
    t.topic = kv.first;
    t.stamp.fromNSec(static_cast<std::uint64_t>(kv.second));
    ack->outputs.push_back(t);
  }
  ack_pub_.publish(ack);
}

bool LockstepClient::waitConnected(double timeout_s) const {
  return waitUntil([this] { return connected(); }, timeout_s);
}

}  // namespace go2_lockstep
