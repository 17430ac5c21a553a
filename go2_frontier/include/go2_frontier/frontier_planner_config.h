// Every parameter of the frontier planner from one go2_params::ParamSource, ROS-free:
// the node reads its private namespace through RosParamSource, the in-process
// mission runner the same YAML files (go2_frontier/config/frontier_planner.yaml,
// then go2_rescue/config/methods.yaml) through YamlParamSource. Missing
// parameters keep the defaults (= config/frontier_planner.yaml); a wrong type
// or a bad value throws std::invalid_argument naming the parameter.
#pragma once

#include <go2_params/param_source.h>

#include <string>
#include <vector>

#include "go2_frontier/frontier_mission.h"
#include "go2_frontier/frontier_planner_core.h"
#include "go2_frontier/frontier_scorer.h"
#include "go2_frontier/scorer_params.h"

namespace go2_frontier {

struct FrontierPlannerConfig {
  FrontierPlannerParams core;
  MissionParams mission;
  // ROS shell (the runner may ignore these)
  double planner_frequency_hz = 1.0;  // key planner_frequency; period = 1 / this [sim s]
  std::string robot_base_frame = "base";
  std::string global_frame = "map";
  bool visualize = true;
  std::string scorer = "go2_frontier/SituationAwareScorer";  // pluginlib lookup name
  int label_top_n = 3;
  double tf_timeout_s = 0.2;
  bool lockstep = false;  // periodic lockstep consumer "planner" (go2_sim_bullet/README.md)
  // Lockstep: before the first ack, wait up to this long [wall s] for a publisher on every
  // input (go2_lockstep LockstepClient::expectInputs); 0 = no wait.
  double lockstep_input_timeout_s = 10.0;
};

FrontierPlannerConfig readFrontierPlannerConfig(const go2_params::ParamSource& source);

// "go2_frontier/SituationAwareScorer" -> "SituationAwareScorer": the namespace
// of the scorer's weights.
std::string scorerNamespace(const std::string& lookup_name);

// The numeric values under `ns` (e.g. "SituationAwareScorer"), named by their
// full parameter name in errors. Bools count as 1 / 0; anything else throws.
ScorerParams readScorerParams(const go2_params::ParamSource& source, const std::string& ns);

// Reads the weights of `scorer` (loaded by its lookup name) from
// source/<scorerNamespace(lookup_name)> and initialises it; returns the keys
// the scorer did not read (typos), as full names. Throws std::invalid_argument.
std::vector<std::string> initializeScorer(FrontierScorer& scorer, const std::string& lookup_name,
                                          const go2_params::ParamSource& source);

}  // namespace go2_frontier
