// The simulator's ROS side of the watermark (go2_sim_bullet/README.md, "Lockstep
// protocol"): receives the consumers' go2_msgs/LockstepAck on `sim/lockstep_ack`, books
// their output stamps, hands each acknowledgement to the simulator's barrier, and publishes
// `sim/lockstep_watermark` at every boundary. Library go2_lockstep_ros.
#pragma once

#include <go2_lockstep/watermark.h>
#include <go2_msgs/LockstepAck.h>
#include <ros/ros.h>

#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace go2_lockstep {

class WatermarkPublisher {
 public:
  // `on_ack(consumer, stamp)` is called for every acknowledgement (the barrier's
  // acknowledge); it may throw std::invalid_argument for an unknown consumer (logged).
  using AckCallback = std::function<void(const std::string& consumer, const ros::Time& stamp)>;
  WatermarkPublisher(ros::NodeHandle& nh, AckCallback on_ack);

  // The commanding consumer's TwistStamped acknowledges `outputs` (resolved topic names,
  // e.g. the controller's status) at `stamp`, before `on_ack` for it is called by the owner.
  void acknowledgedOutputs(const std::vector<std::string>& outputs, const ros::Time& stamp);
  // Step k-1 has been released: freeze what has been acknowledged so far.
  void freeze();
  // Publishes the watermark of boundary `step` at t_k with the simulator's own topics'
  // newest stamps (resolved names).
  void publish(std::uint64_t step, const ros::Time& t_k,
               const std::map<std::string, ros::Time>& own);
  // The resolved name of a relative topic of this node handle.
  std::string resolve(const std::string& topic) const { return nh_.resolveName(topic); }

 private:
  void onAck(const go2_msgs::LockstepAck::ConstPtr& msg);

  ros::NodeHandle nh_;
  AckCallback on_ack_;
  ros::Subscriber ack_sub_;
  ros::Publisher watermark_pub_;
  std::mutex mutex_;
  WatermarkBook book_;
};

}  // namespace go2_lockstep
