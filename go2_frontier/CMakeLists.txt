cmake_minimum_required(VERSION 3.16)
project(go2_frontier)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS
  roscpp nodelet pluginlib tf2 tf2_ros tf2_geometry_msgs nav_msgs geometry_msgs
  visualization_msgs go2_msgs go2_lockstep go2_params rosgraph_msgs std_msgs diagnostic_msgs)
find_package(Eigen3 REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES go2_frontier_core
  CATKIN_DEPENDS roscpp nodelet pluginlib tf2_ros nav_msgs geometry_msgs visualization_msgs go2_msgs
                 go2_params
  DEPENDS EIGEN3)

# ROS-free core: extraction, planner, features, normalisation, scorers, goal choice.
add_library(go2_frontier_core
  src/occupancy_grid.cpp
  src/distance_field.cpp
  src/grid_planner.cpp
  src/frontier_extractor.cpp
  src/feature_computer.cpp
  src/feature_normalizer.cpp
  src/scorer_params.cpp
  src/scorers.cpp
  src/goal_selector.cpp
  src/frontier_planner_core.cpp
  src/frontier_mission.cpp
  src/frontier_planner_config.cpp)
# ROS-free: only go2_params' core library (not go2_params_ros) is linked here.
target_include_directories(go2_frontier_core PUBLIC include ${EIGEN3_INCLUDE_DIRS}
                           ${go2_params_INCLUDE_DIRS})
target_link_libraries(go2_frontier_core go2_params)

# pluginlib library of the four scorers (plugins.xml: lib/libgo2_frontier_scorers).
add_library(go2_frontier_scorers src/scorer_plugins.cpp)
target_include_directories(go2_frontier_scorers PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(go2_frontier_scorers go2_frontier_core ${catkin_LIBRARIES})

# ROS layer: the frontier_planner class, its nodelet and its node.
add_library(go2_frontier_nodelet src/frontier_planner_ros.cpp src/frontier_planner_nodelet.cpp)
target_include_directories(go2_frontier_nodelet PRIVATE src ${catkin_INCLUDE_DIRS})
target_link_libraries(go2_frontier_nodelet go2_frontier_core ${catkin_LIBRARIES})
add_dependencies(go2_frontier_nodelet ${catkin_EXPORTED_TARGETS})

add_executable(frontier_planner_node src/frontier_planner_node.cpp)
target_include_directories(frontier_planner_node PRIVATE src ${catkin_INCLUDE_DIRS})
target_link_libraries(frontier_planner_node go2_frontier_nodelet ${catkin_LIBRARIES})

# Benchmark: devel/lib/go2_frontier/bench_frontier -> $GO2_BENCH_DIR/frontier.json
add_executable(bench_frontier bench/bench_frontier.cpp bench/synthetic_building.cpp
               bench/exploration_sim.cpp bench/s2_sequence_metrics.cpp)
target_include_directories(bench_frontier PRIVATE bench)
target_link_libraries(bench_frontier go2_frontier_core)
# The recorded S2 sequence: installed with the package, found in the source tree in devel.
target_compile_definitions(bench_frontier PRIVATE
  GO2_FRONTIER_DATA_INSTALL="${CMAKE_INSTALL_PREFIX}/${CATKIN_PACKAGE_SHARE_DESTINATION}/test/data/s2_map_sequence.bin"
  GO2_FRONTIER_DATA_SOURCE="${PROJECT_SOURCE_DIR}/test/data/s2_map_sequence.bin")

install(TARGETS go2_frontier_core go2_frontier_scorers go2_frontier_nodelet
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(TARGETS frontier_planner_node bench_frontier
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(FILES plugins.xml nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(FILES test/data/s2_map_sequence.bin DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/test/data)
install(DIRECTORY launch config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  # Third-party style scorer: only the public header, exported from test/test_scorers.xml.
  add_library(go2_frontier_test_scorer test/farthest_frontier_scorer.cpp)
  target_include_directories(go2_frontier_test_scorer PRIVATE include ${EIGEN3_INCLUDE_DIRS}
                             ${catkin_INCLUDE_DIRS})
  target_link_libraries(go2_frontier_test_scorer go2_frontier_core ${catkin_LIBRARIES})
  add_dependencies(tests go2_frontier_test_scorer go2_frontier_scorers go2_frontier_nodelet)

  catkin_add_gtest(test_frontier_core
    test/test_grid_planner.cpp
    test/test_frontier_extractor.cpp
    test/test_features.cpp
    test/test_scorers.cpp
    test/test_goal_selector.cpp
    test/test_planner_core.cpp
    test/test_exploration_loop.cpp
    test/test_goal_stability.cpp
    test/test_footprint_cost.cpp
    test/test_mission.cpp
    test/test_config.cpp
    test/test_s2_sequence.cpp
    test/gtest_main.cpp
    bench/synthetic_building.cpp
    bench/exploration_sim.cpp
    bench/s2_sequence_metrics.cpp)
  target_include_directories(test_frontier_core PRIVATE bench test)
  target_compile_definitions(test_frontier_core PRIVATE GO2_FRONTIER_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(test_frontier_core go2_frontier_core)

  # Developer tool that records test/data/s2_map_sequence.bin from the simulator's
  # lidar and go2_mapping's mapper (test_depends; the tests only read the file).
  find_package(go2_sim_bullet QUIET)
  if(TARGET go2_mapping_core AND go2_sim_bullet_FOUND)
    add_executable(record_s2_map_sequence test/record_s2_map_sequence.cpp)
    target_include_directories(record_s2_map_sequence PRIVATE bench)
    target_include_directories(record_s2_map_sequence SYSTEM PRIVATE ${go2_sim_bullet_INCLUDE_DIRS})
    target_link_libraries(record_s2_map_sequence go2_frontier_core go2_mapping_core
                          ${go2_sim_bullet_LIBRARIES})
    # S2 (go2_rescue's scenarios/s2.yaml) and the URDF are found at run time through the
    # package path (go2_params::findPackageFile), not through source paths compiled in.
    catkin_add_gtest(test_s2_recording_fresh test/test_s2_recording_fresh.cpp test/gtest_main.cpp)
    add_dependencies(test_s2_recording_fresh record_s2_map_sequence)
    target_link_libraries(test_s2_recording_fresh go2_params)
    target_compile_definitions(test_s2_recording_fresh PRIVATE
      GO2_RECORDER="$<TARGET_FILE:record_s2_map_sequence>"
      GO2_SEQUENCE="${PROJECT_SOURCE_DIR}/test/data/s2_map_sequence.bin")
  endif()

  catkin_add_gtest(test_scorer_plugins test/test_scorer_plugins.cpp test/gtest_main.cpp)
  target_include_directories(test_scorer_plugins PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_scorer_plugins go2_frontier_core ${catkin_LIBRARIES})
  add_dependencies(test_scorer_plugins go2_frontier_scorers go2_frontier_test_scorer)

  # The same test against the nodelet and against the node.
  add_rostest(test/frontier_planner.test DEPENDENCIES go2_frontier_nodelet frontier_planner_node
              go2_frontier_scorers)
  add_rostest(test/frontier_planner_node.test DEPENDENCIES go2_frontier_nodelet
              frontier_planner_node go2_frontier_scorers)
  add_rostest(test/frontier_planner_lockstep.test DEPENDENCIES frontier_planner_node
              go2_frontier_scorers)
endif()
