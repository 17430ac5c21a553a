// mission_supervisor_node: the same SupervisorRos as the nodelet, in its own process.
#include <ros/ros.h>

#include "supervisor_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "supervisor");
  ros::NodeHandle nh, pnh("~");
  try {
    go2_rescue::SupervisorRos supervisor(nh, pnh);
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("%s", e.what());
    return 2;
  }
  return 0;
}
