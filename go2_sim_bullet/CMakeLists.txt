cmake_minimum_required(VERSION 3.16)
project(go2_sim_bullet)

add_compile_options(-Wall -Wextra)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(catkin REQUIRED COMPONENTS
  roscpp nodelet pluginlib tf2_ros sensor_msgs nav_msgs geometry_msgs rosgraph_msgs go2_msgs urdf)
find_package(Eigen3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED bullet)
find_package(embree 3 REQUIRED)
find_package(yaml-cpp REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES go2_sim_physics go2_sim_sensors
  CATKIN_DEPENDS roscpp nodelet sensor_msgs nav_msgs geometry_msgs rosgraph_msgs go2_msgs
  DEPENDS EIGEN3)

include_directories(include ${EIGEN3_INCLUDE_DIR})

# Each part of the simulator owns a fragment: physics, locomotion, scenarios and
# the node (physics.cmake); ray casting and sensor models (sensors.cmake).
include(cmake/physics.cmake OPTIONAL)
include(cmake/sensors.cmake OPTIONAL)
