cmake_minimum_required(VERSION 3.16)
project(go2_control)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS roscpp nodelet pluginlib tf2 tf2_ros nav_msgs
  geometry_msgs sensor_msgs diagnostic_msgs go2_msgs go2_params go2_lockstep)
find_package(Eigen3 REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES go2_control_core
  CATKIN_DEPENDS roscpp nodelet nav_msgs geometry_msgs sensor_msgs diagnostic_msgs go2_msgs
    go2_params
  DEPENDS EIGEN3)

# ROS-free core: Eigen + STL + go2_params (ParamSource).
add_library(go2_control_core
  src/controller_config.cpp
  src/obstacle_field.cpp
  src/path_geometry.cpp
  src/controller.cpp)
target_include_directories(go2_control_core PUBLIC include)
target_include_directories(go2_control_core SYSTEM PUBLIC ${EIGEN3_INCLUDE_DIR})
# Only the ROS-free part of go2_params (ParamSource, YamlParamSource).
target_link_libraries(go2_control_core PUBLIC go2_params)
set_target_properties(go2_control_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(go2_control_core PRIVATE -O3)

include(cmake/node.cmake OPTIONAL)
include(cmake/bench.cmake OPTIONAL)

install(TARGETS go2_control_core
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/go2_control/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_controller_core test/test_controller_core.cpp test/test_obstacle_field.cpp
    test/test_controller_config.cpp)
  target_link_libraries(test_controller_core go2_control_core gtest_main)
  target_compile_definitions(test_controller_core PRIVATE
    GO2_CONTROL_CONFIG="${PROJECT_SOURCE_DIR}/config/controller.yaml")
  # rostests with the real simulator node (each with a time-limit)
  find_package(rostest REQUIRED)
  add_rostest(test/controller_doorway.test)
  add_rostest(test/controller_dead_end.test)
  add_rostest(test/controller_lockstep.test)
  add_dependencies(tests go2_control_nodelet controller_node)
endif()
