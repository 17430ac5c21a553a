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
  <depend>tf2_ros</depend>
  <depend>cv_bridge</depend>
  <depend>sensor_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>go2_msgs</depend>
  <depend>opencv</depend>
  <depend>eigen</depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>
</package>
