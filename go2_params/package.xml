<?xml version="1.0"?>
<package format="3">
  <name>go2_params</name>
  <version>0.1.0</version>
  <description>One parameter reader for every go2_rescue package: a ROS-free typed ParamSource with validation helpers, over YAML files (in-process runner, tests) and over a ros::NodeHandle.</description>
  <maintainer email="maintainers@go2-rescue.org">go2_rescue maintainers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>yaml-cpp</depend>
  <test_depend>rosunit</test_depend>
</package>
