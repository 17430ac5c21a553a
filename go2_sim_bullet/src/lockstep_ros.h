// ROS side of the lockstep protocol (README "Lockstep protocol"): a consumer acknowledges
// by publishing a go2_msgs/LockstepAck on `sim/lockstep_ack` with header.frame_id = its
// name, header.stamp = the sim time of the data it has finished (e.g. the stamp of the scan
// it inserted) and the newest stamp of each of its output topics. The listener turns that
// into LockstepBarrier::acknowledge(name, step) on its own callback queue and spinner
// thread, so acks arrive while the simulation thread is blocked in waitFor(), books the
// output stamps, and publishes `sim/lockstep_watermark` at every boundary. Library
// go2_sim_nodelet.
#pragma once

#include <go2_lockstep/watermark.h>
#include <go2_msgs/LockstepAck.h>
#include <go2_sim_bullet/lockstep_barrier.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>

#include <map>
#include <mutex>
#include <string>
#include <vector>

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

  // The commanding consumer's TwistStamped acknowledged `outputs` (resolved topic names)
  // at `stamp` (its outputs are stamped with the odom it answers).
  void acknowledgedOutputs(const std::vector<std::string>& outputs, const ros::Time& stamp);
  // Step k-1 has been released: freeze what has been acknowledged so far (before any
  // data of step k exists), for the watermark of boundary k.
  void freeze();
  // Publishes `sim/lockstep_watermark` of boundary `step` (stamp t_k) with the frozen
  // consumer outputs plus the simulator's own topics (resolved name -> newest stamp).
  void publishWatermark(std::uint64_t step, const ros::Time& t_k,
                        const std::map<std::string, ros::Time>& own);

 private:
  void onAck(const go2_msgs::LockstepAck::ConstPtr& msg);

  LockstepBarrier& barrier_;
  double step_s_;
  ros::NodeHandle nh_;
  ros::CallbackQueue queue_;
  ros::Subscriber sub_;
  std::unique_ptr<ros::AsyncSpinner> spinner_;
  std::atomic<std::uint64_t> unknown_{0};
  ros::Publisher watermark_pub_;
  std::mutex book_mutex_;
  go2_lockstep::WatermarkBook book_;
};

}  // namespace go2_sim_bullet
