# go2_sim_bullet physics: URDF -> btMultiBody, trot controller, scenario loader and the
# Simulator (ROS-free library go2_sim_physics), with its gtests.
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

if(CATKIN_ENABLE_TESTING)
  foreach(_t test_urdf_builder test_leg_ik test_scenario_loader test_locomotion test_collisions)
    catkin_add_gtest(${_t} test/${_t}.cpp)
    target_link_libraries(${_t} go2_sim_physics gtest_main)
    target_compile_definitions(${_t} PRIVATE GO2_URDF_PATH="${PROJECT_SOURCE_DIR}/urdf/go2.urdf")
  endforeach()
  # The shipped scenarios and generator: go2_rescue's files, found at run time through the
  # package path (go2_params::findPackageFile), not a source path compiled in.
  target_link_libraries(test_scenario_loader go2_params)
endif()
