<?xml version="1.0"?>
<package format="3">
  <name>go2_control</name>
  <version>0.1.0</version>
  <description>Shared local controller: regulated pure pursuit for the Go2, obstacle-aware speed, stuck recovery; commands cmd_vel.</description>
  <maintainer email="maintainers@go2-rescue.org">go2_rescue maintainers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>nav_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>diagnostic_msgs</depend>
  <depend>pluginlib</depend>
  <depend>go2_msgs</depend>
  <depend>go2_params</depend>
  <depend>go2_lockstep</depend>
  <depend>eigen</depend>
  <build_depend>go2_sim_bullet</build_depend>
  <test_depend>go2_sim_bullet</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>rospy</test_depend>
  <test_depend>gtest</test_depend>

  <export>
    <nodelet plugin="${prefix}/controller_nodelet_plugins.xml"/>
  </export>
</package>
