// ROS side of the lockstep proposal: a consumer acknowledges by publishing a
// std_msgs/Header on `sim/lockstep_ack` with frame_id = its name and stamp = the
// sim time of the data it has finished (e.g. the stamp of the scan it inserted).
// The listener turns that into LockstepBarrier::acknowledge(name, step) on its own
// callback queue and spinner thread, so acks arrive while the simulation thread
// is blocked in waitFor(). Library go2_sim_ros.
#pragma once

#include <go2_sim_bullet/lockstep_barrier.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <std_msgs/Header.h>

#include <atomic>
#include <cstdint>
#include <memory>

namespace go2_sim_bullet {

class LockstepAckListener {
 public:
  // `step_s`: the simulator's lockstep period (e.g. the control period) [s].
  LockstepAckListener(const ros::NodeHandle& nh, LockstepBarrier& barrier, double step_s,
                      const std::string& topic = "sim/lockstep_ack");
  ~LockstepAckListener();
  LockstepAckListener(const LockstepAckListener&) = delete;
  LockstepAckListener& operator=(const LockstepAckListener&) = delete;

  // Acks from names that are not registered (ignored, counted).
  std::uint64_t unknownAcks() const { return unknown_; }

 private:
  void onAck(const std_msgs::Header::ConstPtr& msg);

  LockstepBarrier& barrier_;
  double step_s_;
  ros::NodeHandle nh_;
  ros::CallbackQueue queue_;
  ros::Subscriber sub_;
  std::unique_ptr<ros::AsyncSpinner> spinner_;
  std::atomic<std::uint64_t> unknown_{0};
};

}  // namespace go2_sim_bullet
