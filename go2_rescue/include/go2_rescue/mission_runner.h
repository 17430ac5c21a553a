// The in-process mission runner: one process, no ROS graph, the real cores
// (simulator with physics, gait and sensors; OctoMap mapper; frontier planner
// with its pluginlib scorer; controller; victim core; MissionSupervisor)
// stepped on the lockstep schedule of go2_rescue/README.md ("Lockstep
// schedule"), with the parameter files the launch files load. Same inputs and
// seeds => the same result file (wall_time_s aside).
#pragma once

#include <go2_rescue/mission_result.h>

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace go2_rescue {

// Bad input (scenario, method, parameter, option): the message is one line
// naming the file, field or parameter. The CLI exits 2 and writes nothing.
class BadInput : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RunnerOptions {
  std::string scenario_path;
  std::string method = "sa";     // sa | ig | nf | ra | a scorer plugin name
  std::int64_t seed = 1;         // sensor noise
  std::int64_t spawn_seed = -1;  // start perturbation; -1 = the scenario's seed
  double budget_s = -1.0;        // -1 = the scenario's time_budget_s
  // "section/key=value" overrides of the parameter tree (see README), value in YAML.
  std::vector<std::string> overrides;
  // Folder with mission.yaml and methods.yaml; empty = go2_rescue/config of the source tree.
  std::string config_dir;
  bool progress = false;  // a progress line on stderr every 10 s of sim time
  // Non-empty: a JSON-lines trace of every planning cycle (robot, state, candidates, goal,
  // switch reason) and every controller state change, for debugging a mission.
  std::string trace_path;
};

// CPU seconds spent per component (thread CPU time of the runner's thread).
struct ComponentTimes {
  double physics_s = 0, sensors_s = 0, mapper_s = 0, victims_s = 0, planner_s = 0, controller_s = 0,
         supervisor_s = 0;
  double total() const {
    return physics_s + sensors_s + mapper_s + victims_s + planner_s + controller_s + supervisor_s;
  }
};

struct RunnerResult {
  MissionInfo info;
  MissionMetrics metrics;
  double wall_time_s = 0.0;
  double cpu_time_s = 0.0;  // process CPU time of the whole run
  ComponentTimes cpu;
  // Extras for the exploration benchmark (not in the result file).
  double explored_m2_final = 0.0;
};

class MissionRunner {
 public:
  // Loads the scenario, the parameters and every core; throws BadInput on bad
  // input (nothing is started), std::runtime_error on an internal failure.
  explicit MissionRunner(const RunnerOptions& options);
  ~MissionRunner();
  MissionRunner(const MissionRunner&) = delete;
  MissionRunner& operator=(const MissionRunner&) = delete;

  // Runs the mission to its end (the supervisor's outcome).
  RunnerResult run();
  const MissionInfo& info() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The pluginlib class of a method: sa, ig, nf, ra -> go2_frontier/...Scorer; any name with a
// '/' is taken as a plugin name. Throws BadInput for anything else.
std::string scorerForMethod(const std::string& method);

}  // namespace go2_rescue
