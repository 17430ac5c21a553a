<?xml version="1.0"?>
<package format="3">
  <name>go2_victims</name>
  <version>0.1.0</version>
  <description>Victim cue detection from the RGB-D camera and confirmation from repeated, spatially deduplicated evidence.</description>
  <maintainer email="maintainers@go2-rescue.org">go2_rescue maintainers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>cv_bridge</depend>
  <depend>message_filters</depend>
  <depend>sensor_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>std_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>diagnostic_msgs</depend>
  <depend>go2_msgs</depend>
  <depend>go2_params</depend>
  <depend>opencv</depend>
  <depend>eigen</depend>
  <build_depend>go2_sim_bullet</build_depend>
  <test_depend>go2_sim_bullet</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>roslaunch</test_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>rospy</test_depend>
  <exec_depend>robot_state_publisher</exec_depend>

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
