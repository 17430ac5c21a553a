<?xml version="1.0"?>
<package format="3">
  <name>go2_lockstep</name>
  <version>0.1.0</version>
  <description>The lockstep watermark protocol shared by the simulator and its consumers: ROS-free watermark bookkeeping and input inboxes, and the consumer's ROS client (acknowledgements with output stamps, watermark subscription).</description>
  <maintainer email="maintainers@go2-rescue.org">go2_rescue maintainers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>go2_msgs</depend>
  <test_depend>rosunit</test_depend>
</package>
