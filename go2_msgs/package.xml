<?xml version="1.0"?>
<package format="3">
  <name>go2_msgs</name>
  <version>0.1.0</version>
  <description>Messages and services shared by the go2_rescue packages.</description>
  <maintainer email="maintainers@go2-rescue.org">go2_rescue maintainers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <exec_depend>message_runtime</exec_depend>
  <test_depend>rosunit</test_depend>
</package>
