// A lockstep consumer's ROS side (go2_sim_bullet/README.md, "Lockstep protocol"):
// subscribes `sim/lockstep_watermark`, keeps the ledger of its own outputs and publishes
// its acknowledgements (go2_msgs/LockstepAck) on `sim/lockstep_ack`. Library
// go2_lockstep_ros. Use from one callback queue (a nodelet's single-threaded one).
#pragma once

#include <go2_lockstep/watermark.h>
#include <go2_msgs/LockstepWatermark.h>
#include <ros/ros.h>

#include <functional>
#include <mutex>
#include <string>
#include <vector>

namespace go2_lockstep {

inline std::int64_t toNs(const ros::Time& t) {
  return static_cast<std::int64_t>(t.toNSec());
}
Watermark fromMsg(const go2_msgs::LockstepWatermark& msg);

// Subscribes `topic` (queue 1000) into `box` (a StampedInbox<Msg::ConstPtr>), keyed by
// the header stamp, then calls `after()` (the consumer's poll): the input side of every
// lockstep consumer. `mutex` (may be null) is held around the push and `after()`.
template <class Msg, class Box, class After>
ros::Subscriber subscribeInbox(ros::NodeHandle& nh, const std::string& topic, Box& box,
                               std::mutex* mutex, After after,
                               const ros::TransportHints& hints = ros::TransportHints()) {
  const boost::function<void(const typename Msg::ConstPtr&)> cb =
      [&box, mutex, after](const typename Msg::ConstPtr& m) {
        std::unique_lock<std::mutex> lock;
        if (mutex)
          lock = std::unique_lock<std::mutex>(*mutex);
        box.push(toNs(m->header.stamp), m);
        after();
      };
  return nh.subscribe<Msg>(topic, 1000, cb, ros::VoidConstPtr(), hints);
}

class LockstepClient {
 public:
  using WatermarkCallback = std::function<void(const Watermark&)>;
  // `name`: the consumer name registered with the simulator (~lockstep/required_consumers).
  // `on_watermark` may be empty (triggered consumers that read only the simulator's data).
  // The watermark subscription starts with start(), once the owner can take callbacks (the
  // watermark is latched, so the first one may arrive at once, on another thread).
  LockstepClient(ros::NodeHandle& nh, std::string name, WatermarkCallback on_watermark = {});
  void start();

  const std::string& name() const { return name_; }
  // Call right after publishing a message on an output topic that other consumers read;
  // `topic` is the resolved name (ros::Publisher::getTopic()), as in the watermark.
  void published(const std::string& topic, const ros::Time& stamp) {
    ledger_.published(topic, toNs(stamp));
  }
  // "Everything up to `stamp` is done": LockstepAck with the newest stamp of every output.
  void acknowledge(const ros::Time& stamp) { acknowledge(stamp, name_); }
  // The same under another registered consumer name (one node acknowledging two inputs,
  // e.g. the mapper's scans and depth frames).
  void acknowledge(const ros::Time& stamp, const std::string& consumer);
  // Inputs produced by other consumers of the graph. Their producers publish from step 0
  // on, latched, and a subscription that connects after a newer message went out would
  // miss the one a watermark announces (the run would depend on how fast the graph came
  // up). So this consumer's first answer waits until each of them has a publisher
  // connected, up to `timeout_s` wall seconds (0: no wait), then warns naming the topics
  // still without one. The first acknowledge() waits; a consumer that answers otherwise
  // (the controller's command) calls waitForInputs() itself.
  void expectInputs(std::vector<ros::Subscriber> inputs, double timeout_s);
  void waitForInputs();
  // True once the simulator subscribes to our acknowledgements (an ack published before
  // the connection exists would be lost and the simulator would time out).
  bool connected() const { return ack_pub_.getNumSubscribers() > 0; }
  // Blocks up to `timeout_s` wall seconds for connected(); false on timeout.
  bool waitConnected(double timeout_s) const;

 private:
  void onWatermark(const go2_msgs::LockstepWatermark::ConstPtr& msg);

  std::string name_;
  OutputLedger ledger_;
  WatermarkCallback on_watermark_;
  ros::Publisher ack_pub_;
  ros::NodeHandle nh_;
  ros::Subscriber watermark_sub_;
  std::uint32_t acks_ = 0;
  std::vector<ros::Subscriber> inputs_;
  double input_timeout_s_ = 0.0;
  bool inputs_waited_ = false;
};

}  // namespace go2_lockstep
