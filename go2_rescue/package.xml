<?xml version="1.0"?>
<package format="3">
  <name>go2_rescue</name>
  <version>0.1.0</version>
  <description>Bring-up of the go2_rescue stack: launch files, method configs, scenarios, rviz, evaluator scripts and the rostest regression suite.</description>
  <maintainer email="maintainers@go2-rescue.org">go2_rescue maintainers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>go2_msgs</depend>
  <depend>std_msgs</depend>
  <!-- mission core and in-process runner (h-runner) -->
  <depend>go2_params</depend>
  <build_depend>nlohmann-json3-dev</build_depend>
  <depend>go2_sim_bullet</depend>
  <depend>go2_mapping</depend>
  <depend>go2_frontier</depend>
  <depend>go2_control</depend>
  <depend>go2_victims</depend>
  <depend>go2_lockstep</depend>
  <depend>nav_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>std_srvs</depend>  <!-- the failure bundle's service (issue 14) -->
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>robot_state_publisher</exec_depend>
  <exec_depend>rviz</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-pandas</exec_depend>
  <exec_depend>python3-tqdm</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <test_depend>python3-nose</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>
  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
    <nodelet plugin="${prefix}/test/test_nodelets.xml"/>
  </export>
</package>
