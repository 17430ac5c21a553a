# go2_sim_bullet sensors: ray casting (Embree and Bullet backends) and the sensor
# models: lidar, RGB-D camera, IMU, odometry drift, fault injection, SensorSuite and its
# parameter reader. Library go2_sim_sensors is ROS-free and independent of
# go2_sim_physics. With its gtests.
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
  src/sensor_suite.cpp
  src/sensor_suite_params.cpp)
target_include_directories(go2_sim_sensors PUBLIC include ${EIGEN3_INCLUDE_DIR}
  PRIVATE ${BULLET_INCLUDE_DIRS})
target_compile_options(go2_sim_sensors PRIVATE ${BULLET_CFLAGS_OTHER})
find_package(Threads REQUIRED)
target_link_libraries(go2_sim_sensors PUBLIC go2_params Threads::Threads
  PRIVATE embree ${BULLET_LIBRARIES})

if(CATKIN_ENABLE_TESTING)
  # test_ray_caster and test_camera_model also cast on the real S2: go2_rescue's
  # scenarios/s2.yaml through the scenario loader (go2_sim_physics), found at run time
  # through the package path (test/s2_test_world.h).
  catkin_add_gtest(test_ray_caster test/test_ray_caster.cpp)
  target_link_libraries(test_ray_caster go2_sim_sensors go2_sim_physics ${GTEST_MAIN_LIBRARIES})
  catkin_add_gtest(test_lidar_model test/test_lidar_model.cpp)
  target_link_libraries(test_lidar_model go2_sim_sensors ${GTEST_MAIN_LIBRARIES})
  catkin_add_gtest(test_camera_model test/test_camera_model.cpp)
  target_link_libraries(test_camera_model go2_sim_sensors go2_sim_physics ${GTEST_MAIN_LIBRARIES})
  catkin_add_gtest(test_sensor_models test/sensor_models_test.cpp)
  target_link_libraries(test_sensor_models go2_sim_sensors ${GTEST_MAIN_LIBRARIES})
  catkin_add_gtest(test_sensor_suite test/sensor_suite_test.cpp)
  target_link_libraries(test_sensor_suite go2_sim_sensors ${GTEST_MAIN_LIBRARIES})
endif()
