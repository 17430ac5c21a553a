cmake_minimum_required(VERSION 3.16)
project(go2_rescue)

add_compile_options(-Wall -Wextra)
find_package(catkin REQUIRED COMPONENTS roscpp nodelet pluginlib go2_msgs std_msgs go2_params
  go2_sim_bullet go2_lockstep nav_msgs visualization_msgs std_srvs)
find_package(Eigen3 REQUIRED)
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
  catkin_add_nosetests(test/test_trace_report.py)
  catkin_add_nosetests(test/test_eval_process.py TIMEOUT 400)
  # --backend slurm on a real one-node cluster (scripts/slurm_local_cluster.sh); fails when it cannot start.
  catkin_add_nosetests(test/test_eval_slurm.py TIMEOUT 400)
  # 2 real S1 trials through mission_runner: CSV, tables and figures.
  catkin_add_nosetests(test/test_eval_smoke.py TIMEOUT 1900)
  # End-to-end missions of the ROS graph (mission.launch in lockstep): completion, timeout,
  # identical reruns, a killed planner, a malformed scenario, an unknown method.
  catkin_add_nosetests(test/test_mission.py TIMEOUT 1500)
  # Issue 14: failure bundle (tail buffer, PNG, a timed-out S1 trial's bundle, none for a
  # COMPLETED one) and replay (reproduces a trial; other code version; tampered result).
  catkin_add_nosetests(test/test_evidence.py TIMEOUT 900)
endif()
# The 16-trial study sample, timed end to end (make bench -> study.json).
catkin_install_python(PROGRAMS bench/bench_study DESTINATION lib/${PROJECT_NAME})
# ---- end of the evaluator block ----
catkin_package(
  INCLUDE_DIRS include
  LIBRARIES go2_rescue_core)

# ---- mission core (supervisor, result file) and in-process mission runner -------------
# (h-runner; the ROS supervisor node links go2_rescue_core)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
find_package(nlohmann_json 3 REQUIRED)

# ROS-free: MissionSupervisor (outcome rules, metrics), the result file writer.
add_library(go2_rescue_core src/mission_supervisor.cpp src/mission_result.cpp)
target_include_directories(go2_rescue_core PUBLIC include)
target_link_libraries(go2_rescue_core PUBLIC go2_params PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(go2_rescue_core PRIVATE
  GO2_RESCUE_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/..")
set_target_properties(go2_rescue_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
install(TARGETS go2_rescue_core
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

# The in-process mission runner: the real cores on the lockstep schedule (README).
add_library(go2_rescue_runner src/mission_runner.cpp src/runner_stages.cpp)
target_include_directories(go2_rescue_runner PUBLIC include PRIVATE src ${catkin_INCLUDE_DIRS})
target_link_libraries(go2_rescue_runner PUBLIC go2_rescue_core
  PRIVATE go2_sim_core go2_sim_physics go2_sim_sensors go2_mapping_core go2_frontier_core
  go2_control_core go2_victims_core go2_params ${catkin_LIBRARIES})
target_compile_definitions(go2_rescue_runner PRIVATE
  GO2_SOURCE_ROOT="${CMAKE_CURRENT_SOURCE_DIR}/..")
add_executable(mission_runner src/mission_runner_main.cpp)
target_link_libraries(mission_runner go2_rescue_runner)
# Benchmark: devel/lib/go2_rescue/bench_exploration -> $GO2_BENCH_DIR/exploration.json
add_executable(bench_exploration bench/bench_exploration.cpp)
target_link_libraries(bench_exploration go2_rescue_runner nlohmann_json::nlohmann_json yaml-cpp)
target_compile_definitions(bench_exploration PRIVATE GO2_SOURCE_ROOT="${CMAKE_CURRENT_SOURCE_DIR}/..")
add_dependencies(bench_exploration go2_frontier_scorers)
install(TARGETS go2_rescue_runner mission_runner bench_exploration
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_mission_supervisor test/test_mission_supervisor.cpp test/gtest_main.cpp)
  target_link_libraries(test_mission_supervisor go2_rescue_core nlohmann_json::nlohmann_json)
  # Real missions (S1): about half a minute of CPU (more wall time on a loaded machine).
  catkin_add_gtest(test_mission_runner test/test_mission_runner.cpp test/gtest_main.cpp
    TIMEOUT 1200)
  target_link_libraries(test_mission_runner go2_rescue_runner nlohmann_json::nlohmann_json)
  target_compile_definitions(test_mission_runner PRIVATE
    GO2_SOURCE_ROOT="${CMAKE_CURRENT_SOURCE_DIR}/.."
    GO2_MISSION_RUNNER_EXE="$<TARGET_FILE:mission_runner>")
  add_dependencies(test_mission_runner go2_frontier_scorers mission_runner)
endif()
# ---- end of the mission core block ------------------------------------------------------

# --- bring-up tools (lead) ---------------------------------------------------------------
# scenario_tool: the simulator's own loader as a validating JSON dump (check_scenario).
add_executable(scenario_tool src/tools/scenario_tool.cpp)
target_include_directories(scenario_tool PRIVATE ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIR})
target_link_libraries(scenario_tool ${catkin_LIBRARIES} nlohmann_json::nlohmann_json)
install(TARGETS scenario_tool RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
catkin_install_python(PROGRAMS scripts/check_scenario scripts/mission_summary
  scripts/run_mission scripts/mission_progress scripts/check_mission bench/bench_mission
  scripts/mission_evidence scripts/replay scripts/trace_report
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY launch rviz DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

# The mission supervisor's ROS shell around go2_rescue_core: nodelet + node.
add_library(go2_rescue_supervisor src/supervisor/supervisor_ros.cpp
  src/supervisor/supervisor_nodelet.cpp)
target_include_directories(go2_rescue_supervisor PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(go2_rescue_supervisor go2_rescue_core ${catkin_LIBRARIES})
add_dependencies(go2_rescue_supervisor ${catkin_EXPORTED_TARGETS})
add_executable(mission_supervisor_node src/supervisor/supervisor_node.cpp)
target_include_directories(mission_supervisor_node PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(mission_supervisor_node go2_rescue_supervisor ${catkin_LIBRARIES})
install(TARGETS go2_rescue_supervisor mission_supervisor_node
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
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
