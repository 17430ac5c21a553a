// frontier_planner_node: the same FrontierPlannerRos as the nodelet, in its own process.
#include <ros/ros.h>

#include <iostream>

#include "frontier_planner_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "frontier_planner");
  try {
    go2_frontier::FrontierPlannerRos planner(ros::NodeHandle(), ros::NodeHandle("~"));
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("%s", e.what());
    std::cerr << e.what() << std::endl;  // also without rosconsole
    return 1;
  }
  return 0;
}
