cmake_minimum_required(VERSION 3.16)
project(go2_rescue)

add_compile_options(-Wall -Wextra)
find_package(catkin REQUIRED COMPONENTS roscpp nodelet pluginlib go2_msgs std_msgs)
catkin_package()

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
