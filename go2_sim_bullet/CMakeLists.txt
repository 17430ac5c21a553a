cmake_minimum_required(VERSION 3.16)
project(go2_sim_bullet)

add_compile_options(-Wall -Wextra)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(catkin REQUIRED COMPONENTS
  roscpp nodelet pluginlib tf2_ros sensor_msgs nav_msgs geometry_msgs rosgraph_msgs go2_msgs go2_lockstep urdf
  go2_params)
find_package(Eigen3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED bullet)
find_package(embree 3 REQUIRED)
find_package(yaml-cpp REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES go2_sim_core go2_sim_physics go2_sim_sensors
  CATKIN_DEPENDS roscpp nodelet sensor_msgs nav_msgs geometry_msgs rosgraph_msgs go2_msgs go2_params
  DEPENDS EIGEN3)

include_directories(include ${EIGEN3_INCLUDE_DIR})

# The ROS-free libraries, each with its gtests: physics, locomotion and scenarios
# (go2_sim_physics, cmake/physics.cmake); ray casting and sensor models (go2_sim_sensors,
# cmake/sensors.cmake).
include(cmake/physics.cmake)
include(cmake/sensors.cmake)

# Simulator core (ROS-free): the node's config reader, the step scheduler with the
# lockstep barrier, and the bridge from the Simulator to the SensorSuite.
add_library(go2_sim_core
  src/lockstep_barrier.cpp
  src/sim_step_scheduler.cpp
  src/sim_node_config.cpp
  src/sensor_sim_inputs.cpp)
target_include_directories(go2_sim_core PUBLIC include)
target_link_libraries(go2_sim_core PUBLIC go2_sim_physics go2_sim_sensors go2_params
  Threads::Threads)

# Benchmarks: devel/lib/go2_sim_bullet/bench_sim_{physics,sensors}
# -> $GO2_BENCH_DIR/sim_{physics,sensors}.json. They find the URDF and go2_rescue's S2
# through the package path at run time (go2_params::findPackageFile), so they run from
# an install space too.
add_executable(bench_sim_physics bench/bench_sim_physics.cpp)
target_link_libraries(bench_sim_physics go2_sim_physics go2_params)
add_executable(bench_sim_sensors bench/bench_sim_sensors.cpp)
target_link_libraries(bench_sim_sensors go2_sim_core)

# ROS side (src/, never installed headers): message conversions, the lockstep ack
# listener, the publishers, the SensorPublisherHook and the SimNodelet, in one library
# that the plugin XML names; sim_node only loads it.
add_library(go2_sim_nodelet
  src/sensor_msgs_conversions.cpp
  src/lockstep_ros.cpp
  src/sensor_publisher_hook.cpp
  src/sim_publishers.cpp
  src/sim_nodelet.cpp)
target_include_directories(go2_sim_nodelet PUBLIC src)
target_include_directories(go2_sim_nodelet SYSTEM PUBLIC ${catkin_INCLUDE_DIRS})
target_link_libraries(go2_sim_nodelet go2_sim_core go2_params_ros ${catkin_LIBRARIES})
add_dependencies(go2_sim_nodelet ${catkin_EXPORTED_TARGETS})
add_executable(go2_sim_node src/sim_node.cpp)
set_target_properties(go2_sim_node PROPERTIES OUTPUT_NAME sim_node)
target_include_directories(go2_sim_node SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(go2_sim_node ${catkin_LIBRARIES})

install(TARGETS go2_sim_core go2_sim_physics go2_sim_sensors go2_sim_nodelet
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(TARGETS go2_sim_node bench_sim_physics bench_sim_sensors
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/go2_sim_bullet/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY urdf launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(FILES sim_nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  set(_go2_test_defs GO2_URDF_PATH="${PROJECT_SOURCE_DIR}/urdf/go2.urdf"
      GO2_PACKAGE_DIR="${PROJECT_SOURCE_DIR}")
  foreach(_t test_lockstep_barrier test_sim_step_scheduler test_sim_node_config
             test_sensor_sim_inputs)
    catkin_add_gtest(${_t} test/${_t}.cpp)
    target_link_libraries(${_t} go2_sim_core ${GTEST_MAIN_LIBRARIES})
    target_compile_definitions(${_t} PRIVATE ${_go2_test_defs})
  endforeach()
  catkin_add_gtest(test_sensor_msgs_conversions test/sensor_msgs_conversions_test.cpp)
  target_link_libraries(test_sensor_msgs_conversions go2_sim_nodelet ${GTEST_MAIN_LIBRARIES})

  find_package(rostest REQUIRED)
  add_rostest_gtest(test_lockstep_ros test/lockstep_ros.test test/lockstep_ros_test.cpp)
  target_link_libraries(test_lockstep_ros go2_sim_nodelet ${GTEST_LIBRARIES})
  add_rostest_gtest(test_sensor_publisher_hook test/sensor_publisher_hook.test
    test/sensor_publisher_hook_test.cpp)
  target_link_libraries(test_sensor_publisher_hook go2_sim_nodelet ${GTEST_LIBRARIES})
  target_compile_definitions(test_sensor_publisher_hook PRIVATE ${_go2_test_defs})
  # The real SimNodelet: walking, sensors, lockstep determinism, stalled consumer, drift.
  add_rostest(test/sim_node.test)
  add_rostest(test/sim_sensors.test)
  add_rostest(test/lockstep_determinism.test)
  add_rostest(test/lockstep_timeout.test)
  add_rostest(test/odom_drift.test)
  add_dependencies(tests go2_sim_nodelet go2_sim_node)
endif()
