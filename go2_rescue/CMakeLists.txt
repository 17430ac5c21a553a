cmake_minimum_required(VERSION 3.16)
project(go2_rescue)

add_compile_options(-Wall -Wextra)
find_package(catkin REQUIRED COMPONENTS roscpp nodelet pluginlib go2_msgs std_msgs)

# ---- Evaluator (issue 12): go2_rescue_eval Python package, scripts/evaluate, nosetests ----
# (catkin_python_setup must precede catkin_package, so the whole block sits here.)
catkin_python_setup()
# lib/go2_rescue = CATKIN_PACKAGE_BIN_DESTINATION, which catkin_package() defines only later
catkin_install_python(PROGRAMS scripts/evaluate DESTINATION lib/${PROJECT_NAME})
if(CATKIN_ENABLE_TESTING)
  if(NOT NOSETESTS)  # catkin would skip the tests silently
    message(FATAL_ERROR "nosetests3 not found: install python3-nose (scripts/install_deps.sh)")
  endif()
  # Unit tests on constructed result files and a fake runner (test/fake_mission_runner).
  catkin_add_nosetests(test/test_eval_stats.py)
  catkin_add_nosetests(test/test_eval_trials.py)
  catkin_add_nosetests(test/test_eval_results.py)
  catkin_add_nosetests(test/test_eval_tables.py)
  catkin_add_nosetests(test/test_eval_process.py TIMEOUT 400)
  # --backend slurm on a real one-node cluster (scripts/slurm_local_cluster.sh); fails when it cannot start.
  catkin_add_nosetests(test/test_eval_slurm.py TIMEOUT 400)
  # Not listed yet: test/test_eval_smoke.py (2 real trials; needs mission_runner).
endif()
# Not installed yet (make bench would fail until mission_runner exists):
# catkin_install_python(PROGRAMS bench/bench_study DESTINATION lib/${PROJECT_NAME})
# ---- end of the evaluator block ----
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
