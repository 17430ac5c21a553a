<?xml version="1.0"?>
<package format="3">
  <name>go2_mapping</name>
  <version>0.1.0</version>
  <description>OctoMap server with 2-D projection, camera-coverage and terrain layers.</description>
  <maintainer email="maintainers@go2-rescue.org">go2_rescue maintainers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>diagnostic_msgs</depend>
  <depend>std_srvs</depend>
  <depend>go2_msgs</depend>
  <depend>go2_lockstep</depend>
  <depend>go2_params</depend>
  <depend>octomap</depend>
  <depend>eigen</depend>
  <!-- bench_mapping and the gtests only (their scans come from the simulator's scenario
       loader and lidar); not the core, the nodelet or the node -->
  <build_depend>go2_sim_bullet</build_depend>
  <test_depend>go2_sim_bullet</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>roslaunch</test_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>rospy</test_depend>
  <test_depend>std_msgs</test_depend>
  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
