<?xml version="1.0"?>
<package format="3">
  <name>go2_control</name>
  <version>0.1.0</version>
  <description>Shared local controller: path tracking, speed modulation on terrain and clearance, recovery; commands cmd_vel.</description>
  <maintainer email="maintainers@go2-rescue.org">go2_rescue maintainers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>tf2_ros</depend>
  <depend>nav_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>go2_msgs</depend>
  <depend>eigen</depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>
</package>
