# Ray casting (Embree and Bullet backends) and the sensor models: lidar, RGB-D
# camera, IMU, odometry drift, fault injection. Library go2_sim_sensors is
# ROS-free and independent of go2_sim_physics.
add_library(go2_sim_sensors
  src/ray_caster.cpp
  src/embree_ray_caster.cpp
  src/bullet_ray_caster.cpp
  src/lidar_model.cpp
  src/camera_model.cpp
  src/imu_model.cpp
  src/sensor_odometry_drift.cpp
  src/sensor_fault_injector.cpp
  src/sensor_bench_world.cpp
  src/lockstep_barrier.cpp
  src/sensor_suite.cpp
  src/sensor_suite_params.cpp)
target_include_directories(go2_sim_sensors PUBLIC include ${EIGEN3_INCLUDE_DIR}
  PRIVATE ${BULLET_INCLUDE_DIRS})
target_compile_options(go2_sim_sensors PRIVATE ${BULLET_CFLAGS_OTHER})
find_package(Threads REQUIRED)
target_link_libraries(go2_sim_sensors PUBLIC Threads::Threads PRIVATE embree ${BULLET_LIBRARIES})

# Benchmark: devel/lib/go2_sim_bullet/bench_sim_sensors -> $GO2_BENCH_DIR/sim_sensors.json
# (links go2_sim_physics only for the scenario loader, to bench on the real S2).
# rtf_full runs the physics loop with the SensorSuite (sensor_sim_inputs.cpp compiled in,
# the ROS-free bridge, so the bench needs no ROS library).
add_executable(bench_sim_sensors src/bench_sim_sensors.cpp src/sensor_sim_inputs.cpp)
target_link_libraries(bench_sim_sensors go2_sim_sensors go2_sim_physics)
target_compile_definitions(bench_sim_sensors PRIVATE
  GO2_S2_SCENARIO="${PROJECT_SOURCE_DIR}/../go2_rescue/scenarios/s2.yaml"
  GO2_URDF_PATH="${PROJECT_SOURCE_DIR}/urdf/go2.urdf")

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_ray_caster test/test_ray_caster.cpp)
  target_link_libraries(test_ray_caster go2_sim_sensors ${GTEST_MAIN_LIBRARIES})
  catkin_add_gtest(test_lidar_model test/test_lidar_model.cpp)
  target_link_libraries(test_lidar_model go2_sim_sensors ${GTEST_MAIN_LIBRARIES})
  catkin_add_gtest(test_camera_model test/test_camera_model.cpp)
  target_link_libraries(test_camera_model go2_sim_sensors ${GTEST_MAIN_LIBRARIES})
  catkin_add_gtest(test_sensor_models test/sensor_models_test.cpp)
  target_link_libraries(test_sensor_models go2_sim_sensors ${GTEST_MAIN_LIBRARIES})
  catkin_add_gtest(test_lockstep_barrier test/lockstep_barrier_test.cpp)
  target_link_libraries(test_lockstep_barrier go2_sim_sensors ${GTEST_MAIN_LIBRARIES})
  catkin_add_gtest(test_sensor_suite test/sensor_suite_test.cpp)
  target_link_libraries(test_sensor_suite go2_sim_sensors ${GTEST_MAIN_LIBRARIES})
endif()

# sensor_msgs conversions for the SimNodelet (the only ROS-dependent sensor code).
add_library(go2_sim_sensors_ros src/sensor_msgs_conversions.cpp src/sensor_params_ros.cpp
  src/lockstep_ros.cpp)
target_include_directories(go2_sim_sensors_ros PUBLIC ${catkin_INCLUDE_DIRS})
target_link_libraries(go2_sim_sensors_ros go2_sim_sensors ${catkin_LIBRARIES})
add_dependencies(go2_sim_sensors_ros ${catkin_EXPORTED_TARGETS})
if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_sensor_msgs_conversions test/sensor_msgs_conversions_test.cpp)
  target_link_libraries(test_sensor_msgs_conversions go2_sim_sensors_ros ${GTEST_MAIN_LIBRARIES})
  find_package(rostest REQUIRED)
  add_rostest_gtest(test_lockstep_ros test/lockstep_ros.test test/lockstep_ros_test.cpp)
  target_link_libraries(test_lockstep_ros go2_sim_sensors_ros ${GTEST_LIBRARIES})
endif()

install(TARGETS go2_sim_sensors go2_sim_sensors_ros
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})

# The bridge to the physics Simulator and the SimStepHook that publishes every
# sensor (for the SimNodelet: addHook(std::make_shared<SensorPublisherHook>(nh, pnh, world))).
if(TARGET go2_sim_physics)
  add_library(go2_sim_sensors_hook src/sensor_sim_inputs.cpp src/sensor_publisher_hook.cpp)
  target_include_directories(go2_sim_sensors_hook PUBLIC ${catkin_INCLUDE_DIRS})
  target_link_libraries(go2_sim_sensors_hook go2_sim_sensors_ros go2_sim_physics)
  # The SimNodelet (physics.cmake) publishes the sensors through this hook and runs lockstep.
  if(TARGET go2_sim_nodelet)
    target_link_libraries(go2_sim_nodelet go2_sim_sensors_hook)
  endif()
  install(TARGETS go2_sim_sensors_hook
    ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
    LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
  if(CATKIN_ENABLE_TESTING)
    catkin_add_gtest(test_sensor_sim_inputs test/sensor_sim_inputs_test.cpp)
    target_link_libraries(test_sensor_sim_inputs go2_sim_sensors_hook ${GTEST_MAIN_LIBRARIES})
    target_compile_definitions(test_sensor_sim_inputs PRIVATE
      GO2_URDF_PATH="${PROJECT_SOURCE_DIR}/urdf/go2.urdf")
    find_package(rostest REQUIRED)
    add_rostest_gtest(test_sensor_publisher_hook test/sensor_publisher_hook.test
      test/sensor_publisher_hook_test.cpp)
    target_link_libraries(test_sensor_publisher_hook go2_sim_sensors_hook ${GTEST_LIBRARIES})
    target_compile_definitions(test_sensor_publisher_hook PRIVATE
      GO2_URDF_PATH="${PROJECT_SOURCE_DIR}/urdf/go2.urdf")
    # The real SimNodelet: sensors, lockstep determinism, stalled consumer.
    add_rostest(test/sim_sensors.test)
    add_rostest(test/lockstep_determinism.test)
    add_rostest(test/lockstep_timeout.test)
    add_rostest(test/odom_drift.test)
  endif()
endif()
