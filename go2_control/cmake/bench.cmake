# Benchmark: devel/lib/go2_control/bench_control -> $GO2_BENCH_DIR/control.json. Closed
# loop with the real simulator core (go2_sim_physics) and its lidar (go2_sim_sensors); the
# core, the nodelet and the node do not depend on go2_sim_bullet.
add_executable(bench_control bench/bench_control.cpp bench/grid_planner.cpp)
target_link_libraries(bench_control go2_control_core go2_sim_physics go2_sim_sensors ${catkin_LIBRARIES})
# The URDF and S2 are looked up at run time (go2_params::findPackageFile), so the bench works
# from an install space too.
set_target_properties(bench_control PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/lib/go2_control)
