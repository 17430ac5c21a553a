<?xml version="1.0"?>
<package format="3">
  <name>go2_sim_bullet</name>
  <version>0.1.0</version>
  <description>Bullet-physics Unitree Go2 simulator: world from a scenario file, 12-joint multibody with sport-mode trot, lidar, RGB-D camera, IMU, odometry, sim clock and lockstep.</description>
  <maintainer email="maintainers@go2-rescue.org">go2_rescue maintainers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>tf2_ros</depend>
  <depend>sensor_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>go2_msgs</depend>
  <depend>go2_lockstep</depend>
  <depend>go2_params</depend>
  <depend>urdf</depend>
  <depend>bullet</depend>
  <depend>embree</depend>
  <depend>yaml-cpp</depend>
  <depend>eigen</depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>rospy</test_depend>
  <exec_depend>robot_state_publisher</exec_depend>
  <export>
    <nodelet plugin="${prefix}/sim_nodelet_plugins.xml"/>
  </export>
</package>
