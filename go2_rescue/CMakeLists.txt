cmake_minimum_required(VERSION 3.16)
project(go2_rescue)

add_compile_options(-Wall -Wextra)
find_package(catkin REQUIRED COMPONENTS roscpp nodelet pluginlib go2_msgs std_msgs go2_sim_bullet)
find_package(Eigen3 REQUIRED)
find_package(nlohmann_json REQUIRED)
catkin_package()

# --- bring-up tools (lead) ---------------------------------------------------------------
# scenario_tool: the simulator's own loader as a validating JSON dump (check_scenario).
add_executable(scenario_tool src/tools/scenario_tool.cpp)
target_include_directories(scenario_tool PRIVATE ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIR})
target_link_libraries(scenario_tool ${catkin_LIBRARIES} nlohmann_json::nlohmann_json)
install(TARGETS scenario_tool RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
catkin_install_python(PROGRAMS scripts/check_scenario scripts/mission_summary
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY launch rviz DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
# --- end bring-up tools ------------------------------------------------------------------

catkin_install_python(PROGRAMS scripts/generate_scenario
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY config scenarios DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  # Test fixture nodelet: relays go2_msgs topics inside one manager (zero copy).
  add_library(go2_rescue_test_nodelets test/cue_relay_nodelet.cpp)
  target_include_directories(go2_rescue_test_nodelets PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(go2_rescue_test_nodelets ${catkin_LIBRARIES})
  add_dependencies(go2_rescue_test_nodelets ${catkin_EXPORTED_TARGETS})
  add_dependencies(tests go2_rescue_test_nodelets)
  add_rostest(test/msgs_nodelet.test)
endif()
