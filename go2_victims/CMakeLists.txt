cmake_minimum_required(VERSION 3.16)
project(go2_victims)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS roscpp nodelet tf2 tf2_ros cv_bridge message_filters
  sensor_msgs geometry_msgs std_msgs visualization_msgs diagnostic_msgs go2_msgs go2_params)
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
find_package(Eigen3 REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES go2_victims_core
  CATKIN_DEPENDS roscpp nodelet sensor_msgs geometry_msgs std_msgs visualization_msgs
    diagnostic_msgs go2_msgs go2_params
  DEPENDS OpenCV)

# ROS-free core: detector, tracker, config (OpenCV + Eigen + go2_params' ParamSource).
add_library(go2_victims_core
  src/victim_detector.cpp
  src/victim_tracker.cpp
  src/victim_config.cpp)
target_include_directories(go2_victims_core PUBLIC include)
target_include_directories(go2_victims_core SYSTEM PUBLIC ${EIGEN3_INCLUDE_DIRS}
  ${OpenCV_INCLUDE_DIRS})
target_link_libraries(go2_victims_core PUBLIC go2_params ${OpenCV_LIBRARIES})
set_target_properties(go2_victims_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

# ROS layer: the node class, the nodelet and the node.
add_library(go2_victims_nodelet src/victim_node.cpp src/victim_nodelet.cpp)
target_include_directories(go2_victims_nodelet PRIVATE src ${catkin_INCLUDE_DIRS})
target_link_libraries(go2_victims_nodelet go2_victims_core go2_params_ros ${catkin_LIBRARIES})
add_dependencies(go2_victims_nodelet ${catkin_EXPORTED_TARGETS})

add_executable(victim_node src/victim_node_main.cpp)
target_include_directories(victim_node PRIVATE src ${catkin_INCLUDE_DIRS})
target_link_libraries(victim_node go2_victims_nodelet ${catkin_LIBRARIES})

# Tests and bench render their frames with the simulator's own scenario loader
# (go2_sim_physics) and camera model (go2_sim_sensors); the core, nodelet and node
# do not depend on go2_sim_bullet.
# The bench's worlds are go2_rescue's files (scenarios/s1.yaml, s2.yaml and
# scripts/generate_scenario) and its default config is config/victims.yaml, all found at
# run time through the package path (go2_params::findPackageFile), so the bench runs from
# an install space too; go2_rescue is not a dependency of go2_victims (it depends on it).
find_package(go2_sim_bullet REQUIRED)

add_executable(bench_victims bench/bench_victims.cpp test/sim_frames.cpp)
target_include_directories(bench_victims PRIVATE test)
target_include_directories(bench_victims SYSTEM PRIVATE ${go2_sim_bullet_INCLUDE_DIRS})
target_link_libraries(bench_victims go2_victims_core ${go2_sim_bullet_LIBRARIES})

install(TARGETS go2_victims_core go2_victims_nodelet victim_node bench_victims
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY launch config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_victims_core
    test/test_detector.cpp
    test/test_tracker.cpp
    test/test_config.cpp
    test/sim_frames.cpp)
  target_include_directories(test_victims_core PRIVATE test)
  target_include_directories(test_victims_core SYSTEM PRIVATE ${go2_sim_bullet_INCLUDE_DIRS})
  target_link_libraries(test_victims_core go2_victims_core ${go2_sim_bullet_LIBRARIES}
    ${GTEST_MAIN_LIBRARIES})
  target_compile_definitions(test_victims_core PRIVATE
    GO2_VICTIMS_CONFIG="${PROJECT_SOURCE_DIR}/config/victims.yaml")
  find_package(rostest REQUIRED)
  find_package(roslaunch REQUIRED)
  roslaunch_add_file_check(launch)
  add_rostest(test/victims_confirm.test)
  add_rostest(test/victims_distractor.test)
  add_rostest(test/victims_lockstep.test)
  add_rostest(test/victims_bad_input.test)
endif()
