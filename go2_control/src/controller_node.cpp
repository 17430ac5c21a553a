// controller_node: loads the go2_control/ControllerNodelet into this process.
#include <nodelet/loader.h>
#include <ros/ros.h>

int main(int argc, char** argv) {
  ros::init(argc, argv, "controller");
  nodelet::Loader loader;
  const nodelet::M_string remap(ros::names::getRemappings());
  const nodelet::V_string nargv;
  if (!loader.load(ros::this_node::getName(), "go2_control/ControllerNodelet", remap, nargv)) {
    ROS_FATAL("controller_node: could not load go2_control/ControllerNodelet");
    return 1;
  }
  ros::spin();
  return 0;
}
