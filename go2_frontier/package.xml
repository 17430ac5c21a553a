<?xml version="1.0"?>
<package format="3">
  <name>go2_frontier</name>
  <version>0.1.0</version>
  <description>frontier_planner nodelet: frontier extraction, features I/O/R/T/D, A* path planner and pluginlib frontier scorers (nearest, information gain, risk-aware, situation-aware).</description>
  <maintainer email="maintainers@go2-rescue.org">go2_rescue maintainers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>go2_msgs</depend>
  <depend>go2_lockstep</depend>
  <depend>go2_params</depend>
  <depend>rosgraph_msgs</depend>
  <depend>std_msgs</depend>
  <depend>eigen</depend>
  <!-- record_s2_map_sequence (developer tool for test/data) only -->
  <test_depend>go2_mapping</test_depend>
  <test_depend>go2_sim_bullet</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>

  <export>
    <!-- scorers of this package; third parties add their own file from their package.xml -->
    <go2_frontier plugin="${prefix}/plugins.xml"/>
    <!-- the test-only scorer that shows the third-party route (test/) -->
    <go2_frontier plugin="${prefix}/test/test_scorers.xml"/>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
