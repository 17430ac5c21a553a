# go2_sim_bullet physics fragment: URDF -> btMultiBody, trot controller, scenario loader,
# simulator core (ROS-free library go2_sim_physics), the sim nodelet/node, tests, bench.
find_package(urdfdom REQUIRED)

add_library(go2_sim_physics
  src/robot_model.cpp
  src/urdf_builder.cpp
  src/multibody_robot.cpp
  src/leg_ik.cpp
  src/trot_controller.cpp
  src/simulator.cpp
  src/scenario_loader.cpp
)
target_include_directories(go2_sim_physics PUBLIC include)
target_include_directories(go2_sim_physics SYSTEM PUBLIC ${EIGEN3_INCLUDE_DIR} ${BULLET_INCLUDE_DIRS}
  ${urdfdom_INCLUDE_DIRS})
target_link_libraries(go2_sim_physics PUBLIC ${BULLET_LIBRARIES} ${urdfdom_LIBRARIES} yaml-cpp)
target_compile_options(go2_sim_physics PRIVATE -O3)

# Thin ROS layer: the nodelet (all ROS code) and a node that only loads it.
add_library(go2_sim_nodelet src/sim_nodelet.cpp)
target_include_directories(go2_sim_nodelet SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(go2_sim_nodelet go2_sim_physics ${catkin_LIBRARIES})
add_dependencies(go2_sim_nodelet ${catkin_EXPORTED_TARGETS})
add_executable(go2_sim_node src/sim_node.cpp)
set_target_properties(go2_sim_node PROPERTIES OUTPUT_NAME sim_node)
target_include_directories(go2_sim_node SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(go2_sim_node ${catkin_LIBRARIES})

add_executable(bench_sim_physics bench/bench_sim_physics.cpp)
target_link_libraries(bench_sim_physics go2_sim_physics)
target_compile_definitions(bench_sim_physics PRIVATE GO2_URDF_PATH="${PROJECT_SOURCE_DIR}/urdf/go2.urdf"
  GO2_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/../go2_rescue/scenarios")

install(TARGETS go2_sim_physics go2_sim_nodelet
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(TARGETS go2_sim_node RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY urdf launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(FILES sim_nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  set(_go2_test_defs GO2_URDF_PATH="${PROJECT_SOURCE_DIR}/urdf/go2.urdf"
      GO2_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/../go2_rescue/scenarios")
  foreach(_t test_urdf_builder test_leg_ik test_scenario_loader test_locomotion test_collisions)
    catkin_add_gtest(${_t} test/${_t}.cpp)
    target_link_libraries(${_t} go2_sim_physics gtest_main)
    target_compile_definitions(${_t} PRIVATE ${_go2_test_defs})
  endforeach()
  find_package(rostest REQUIRED)
  add_rostest(test/sim_node.test)
  add_dependencies(tests go2_sim_nodelet go2_sim_node)
endif()
