// victim_node: the same VictimNode class as the nodelet, in its own process.
#include <ros/ros.h>

#include <exception>

#include "victim_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "victims");
  // Handles outlive the node: destroying the last one shuts ROS (and its logging) down.
  ros::NodeHandle nh, pnh("~");
  try {
    go2_victims::VictimNode node(nh, pnh);
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("%s", e.what());
    return 1;
  }
  return 0;
}
