// go2_sim_node: loads the go2_sim_bullet/SimNodelet into this process.
#include <nodelet/loader.h>
#include <ros/ros.h>

int main(int argc, char** argv) {
  ros::init(argc, argv, "go2_sim");
  nodelet::Loader loader;
  const nodelet::M_string remap(ros::names::getRemappings());
  const nodelet::V_string nargv;
  if (!loader.load(ros::this_node::getName(), "go2_sim_bullet/SimNodelet", remap, nargv)) {
    ROS_FATAL("go2_sim_node: could not load go2_sim_bullet/SimNodelet");
    return 1;
  }
  ros::spin();
  return 0;
}
