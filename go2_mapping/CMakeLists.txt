cmake_minimum_required(VERSION 3.16)
project(go2_mapping)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS roscpp nodelet pluginlib tf2 tf2_ros sensor_msgs go2_lockstep
  nav_msgs visualization_msgs diagnostic_msgs std_srvs geometry_msgs go2_msgs go2_params)
find_package(octomap REQUIRED)
find_package(Eigen3 REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES go2_mapping_core
  CATKIN_DEPENDS roscpp nodelet sensor_msgs nav_msgs visualization_msgs diagnostic_msgs std_srvs
    go2_msgs go2_params
  DEPENDS OCTOMAP)

# ROS-free core: OctoMap + Eigen + STL, and go2_params for its parameter reader.
add_library(go2_mapping_core
  src/mapper_config.cpp
  src/fast_scan_inserter.cpp
  src/tree_comparison.cpp
  src/map_projection.cpp
  src/terrain_layer.cpp
  src/camera_coverage.cpp
  src/occupancy_mapper.cpp)
target_include_directories(go2_mapping_core PUBLIC include ${OCTOMAP_INCLUDE_DIRS})
target_include_directories(go2_mapping_core SYSTEM PUBLIC ${EIGEN3_INCLUDE_DIRS})
target_link_libraries(go2_mapping_core PUBLIC ${OCTOMAP_LIBRARIES} go2_params)

# ROS layer: the server class, the nodelet and the node.
add_library(go2_mapping_nodelet src/octomap_server.cpp src/octomap_server_nodelet.cpp)
target_include_directories(go2_mapping_nodelet PRIVATE src ${catkin_INCLUDE_DIRS})
target_link_libraries(go2_mapping_nodelet go2_mapping_core ${catkin_LIBRARIES})
add_dependencies(go2_mapping_nodelet ${catkin_EXPORTED_TARGETS})

add_executable(octomap_server_node src/octomap_server_node.cpp)
target_include_directories(octomap_server_node PRIVATE src ${catkin_INCLUDE_DIRS})
target_link_libraries(octomap_server_node go2_mapping_nodelet ${catkin_LIBRARIES})

# Benchmark and gtests only: their scans come from the simulator's scenario loader, URDF
# and lidar / camera models (go2_sim_bullet, bench/s2_recording.cpp); the core, the
# nodelet and the node do not depend on go2_sim_bullet. S2 and the URDF are found at
# run time through the package path (go2_params::findPackageFile), so the bench runs
# from an install space too; the gtests' own small world is test/box_room.yaml.
find_package(go2_sim_bullet REQUIRED)
add_executable(bench_mapping bench/bench_mapping.cpp bench/s2_recording.cpp)
target_include_directories(bench_mapping SYSTEM PRIVATE ${go2_sim_bullet_INCLUDE_DIRS})
target_link_libraries(bench_mapping go2_mapping_core ${go2_sim_bullet_LIBRARIES})
install(TARGETS bench_mapping RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
if(CATKIN_ENABLE_TESTING)
  # The bench's S2 input: walk in free space, deterministic, misses, exact insertion.
  catkin_add_gtest(test_s2_recording test/test_s2_recording.cpp bench/s2_recording.cpp)
  target_include_directories(test_s2_recording PRIVATE bench)
  target_include_directories(test_s2_recording SYSTEM PRIVATE ${go2_sim_bullet_INCLUDE_DIRS})
  target_link_libraries(test_s2_recording go2_mapping_core ${go2_sim_bullet_LIBRARIES}
    ${GTEST_MAIN_LIBRARIES})
endif()

install(TARGETS go2_mapping_core go2_mapping_nodelet octomap_server_node
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY launch config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  catkin_add_gtest(test_mapping_core
    test/test_fast_insert.cpp
    test/test_projection.cpp
    test/test_coverage.cpp
    test/test_terrain.cpp
    test/test_config.cpp
    test/test_main.cpp
    bench/s2_recording.cpp)
  target_include_directories(test_mapping_core PRIVATE bench test)
  target_include_directories(test_mapping_core SYSTEM PRIVATE ${go2_sim_bullet_INCLUDE_DIRS})
  target_link_libraries(test_mapping_core go2_mapping_core ${go2_sim_bullet_LIBRARIES})
  target_compile_definitions(test_mapping_core PRIVATE
    GO2_MAPPING_CONFIG="${PROJECT_SOURCE_DIR}/config/octomap_server.yaml"
    GO2_MAPPING_TEST_DIR="${PROJECT_SOURCE_DIR}/test")
  find_package(roslaunch REQUIRED)
  roslaunch_add_file_check(launch)
  add_rostest(test/octomap_server_node.test)
  add_rostest(test/octomap_server_nodelet.test)
endif()
