// octomap_server_node: the same OctomapServer class as the nodelet, in its own process.
#include <exception>

#include <ros/ros.h>

#include "octomap_server.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "octomap_server");
  // Handles outlive the server: destroying the last one shuts ROS (and its logging) down.
  ros::NodeHandle nh, pnh("~");
  try {
    go2_mapping::OctomapServer server(nh, pnh);
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("%s", e.what());
    return 1;
  }
  return 0;
}
