// Test fixture for the foundation rostest: a nodelet that republishes
// go2_msgs/VictimCueArray from `in` on `out` (only this nodelet publishes `out`).
#include <go2_msgs/VictimCueArray.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <pluginlib/class_list_macros.hpp>

namespace go2_rescue_test {

class CueRelay : public nodelet::Nodelet {
 private:
  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    pub_ = nh.advertise<go2_msgs::VictimCueArray>("out", 10, true);
    sub_ = nh.subscribe("in", 10, &CueRelay::relay, this);
  }

  void relay(const go2_msgs::VictimCueArray::ConstPtr& msg) { pub_.publish(msg); }

  ros::Publisher pub_;
  ros::Subscriber sub_;
};

}  // namespace go2_rescue_test

PLUGINLIB_EXPORT_CLASS(go2_rescue_test::CueRelay, nodelet::Nodelet)
