#include "go2_frontier/frontier_planner_config.h"

#include <sstream>
#include <stdexcept>

namespace go2_frontier {

namespace {
using go2_params::readBool;
using go2_params::readInRange;
using go2_params::readNonEmpty;
using go2_params::readNonNegative;
using go2_params::readPositive;

std::string str(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}
}  // namespace

FrontierPlannerConfig readFrontierPlannerConfig(const go2_params::ParamSource& s) {
  FrontierPlannerConfig c;
  readPositive(s, "planner_frequency", c.planner_frequency_hz);
  readNonEmpty(s, "robot_base_frame", c.robot_base_frame);
  readNonEmpty(s, "global_frame", c.global_frame);
  readBool(s, "visualize", c.visualize);
  readNonEmpty(s, "scorer", c.scorer);
  readInRange(s, "label_top_n", c.label_top_n, 0, 1000);
  readPositive(s, "tf_timeout_s", c.tf_timeout_s);
  readBool(s, "lockstep", c.lockstep);
  readNonNegative(s, "lockstep_input_timeout_s", c.lockstep_input_timeout_s);

  MissionParams& m = c.mission;
  readBool(s, "return_to_start", m.return_to_start);
  readInRange(s, "finished_after_cycles", m.finished_after_cycles, 1, 1000000);
  readNonNegative(s, "goal_replan_shift_m", m.goal_replan_shift_m);
  readNonNegative(s, "blocked_spot_s", m.blocked_spot_s);
  readNonNegative(s, "blocked_spot_radius_m", m.blocked_spot_radius_m);
  readNonNegative(s, "blocked_spot_ahead_m", m.blocked_spot_ahead_m);
  readNonNegative(s, "stuck_window_s", m.stuck_window_s);
  readNonNegative(s, "stuck_max_move_m", m.stuck_max_move_m);
  readBool(s, "blocked_spot_on_timeout", m.blocked_spot_on_timeout);
  readBool(s, "blocked_spot_lift", m.blocked_spot_lift);
  readNonNegative(s, "unreachable_finish_s", m.unreachable_finish_s);
  readBool(s, "replan_while_recovering", m.replan_while_recovering);
  readNonNegative(s, "recovery_replan_max_shift_m", m.recovery_replan_max_shift_m);

  FrontierPlannerParams& p = c.core;
  GridPlannerParams& gp = p.planner;
  readNonNegative(s, "robot_radius_m", gp.robot_radius_m);
  readNonNegative(s, "circumscribed_radius_m", gp.circumscribed_radius_m);
  readNonNegative(s, "inflation_radius_m", gp.inflation_radius_m);
  if (gp.circumscribed_radius_m < gp.robot_radius_m) {
    go2_params::fail(s, "circumscribed_radius_m", str(gp.circumscribed_radius_m),
                     "must be >= robot_radius_m (" + str(gp.robot_radius_m) + ")");
  }
  if (gp.inflation_radius_m < gp.circumscribed_radius_m) {
    go2_params::fail(s, "inflation_radius_m", str(gp.inflation_radius_m),
                     "must be >= circumscribed_radius_m (" + str(gp.circumscribed_radius_m) + ")");
  }
  readInRange(s, "inflation_cost_weight", gp.inflation_cost_weight, 0.0, 100.0);
  readInRange(s, "path_inflation_cost_weight", gp.path_inflation_cost_weight, 0.0, 100.0);
  readInRange(s, "occupied_threshold", gp.occupied_threshold, 1, 100);
  readBool(s, "allow_unknown", gp.allow_unknown);
  readNonNegative(s, "start_search_radius_m", gp.start_search_radius_m);

  FrontierExtractorParams& ep = p.extractor;
  readNonNegative(s, "min_frontier_size", ep.min_frontier_size_m);
  readPositive(s, "max_frontier_length_m", ep.max_frontier_length_m);
  readNonNegative(s, "goal_search_radius_m", ep.goal_search_radius_m);
  readInRange(s, "goal_search_min_clearance_m", ep.goal_search_min_clearance_m, 0.0, 1.0);
  readInRange(s, "goal_turn_clearance_m", ep.goal_turn_clearance_m, 0.0, 2.0);
  readNonNegative(s, "min_goal_distance_m", ep.min_goal_distance_m);
  readNonNegative(s, "goal_keep_radius_m", ep.goal_keep_radius_m);
  readInRange(s, "goal_left_memory_cycles", ep.goal_left_memory_cycles, 0, 1000000);
  readBool(s, "goal_left_memory_lost_only", ep.goal_left_memory_lost_only);

  FeatureComputerParams& fp = p.features;
  readPositive(s, "sensor_range_m", fp.sensor_range_m);
  readInRange(s, "ray_count", fp.ray_count, 0, 100000);
  readNonNegative(s, "observation_radius_m", fp.observation_radius_m);
  readPositive(s, "sigma_r_m", fp.sigma_r_m);
  readNonNegative(s, "clearance_margin_m", fp.clearance_margin_m);
  readNonNegative(s, "clearance_weight", fp.clearance_weight);
  readInRange(s, "unknown_terrain_difficulty", fp.unknown_terrain_difficulty, 0.0, 1.0);

  NormalizerParams& np = p.normalizer;
  readPositive(s, "info_gain_ref_cells", np.info_gain_ref_cells);
  readPositive(s, "observation_deficit_ref_m2", np.observation_deficit_ref_m2);
  readPositive(s, "rescue_relevance_ref", np.rescue_relevance_ref);
  readPositive(s, "terrain_penalty_ref", np.terrain_penalty_ref);
  readPositive(s, "terrain_uncertainty_ref", np.terrain_uncertainty_ref);
  readPositive(s, "travel_cost_ref_m", np.travel_cost_ref_m);

  GoalSelectorParams& sp = p.selector;
  readNonNegative(s, "progress_timeout", sp.progress_timeout_s);
  readNonNegative(s, "hysteresis_abs", sp.hysteresis_abs);
  readNonNegative(s, "hysteresis_rel", sp.hysteresis_rel);
  readNonNegative(s, "same_goal_radius_m", sp.same_goal_radius_m);
  readNonNegative(s, "same_frontier_radius_m", sp.same_frontier_radius_m);
  readNonNegative(s, "blacklist_radius_m", sp.blacklist_radius_m);
  readNonNegative(s, "progress_min_m", sp.progress_min_m);
  readInRange(s, "switch_confirm_cycles", sp.switch_confirm_cycles, 1, 1000);
  readInRange(s, "abandoned_memory", sp.abandoned_memory, 0, 1000);
  readBool(s, "abandon_goal_trail", sp.abandon_goal_trail);
  readBool(s, "avoid_recent_goals", sp.avoid_recent_goals);
  readInRange(s, "blacklist_retries", sp.blacklist_retries, 0, 1000);
  readBool(s, "blacklist_occupied_aborts", sp.blacklist_occupied_aborts);
  if (ep.goal_keep_radius_m >= sp.same_goal_radius_m && ep.goal_keep_radius_m > 0.0) {
    // The kept goal lets go by jumping up to this far: the selector must still call that
    // the same goal (else it re-selects, and hysteresis is lost at every release).
    go2_params::fail(s, "goal_keep_radius_m", str(ep.goal_keep_radius_m),
                     "must be < same_goal_radius_m (" + str(sp.same_goal_radius_m) + ")");
  }

  readNonNegative(s, "footprint_free_radius_m", p.footprint_free_radius_m);
  readBool(s, "incremental_extraction", p.incremental_extraction);
  readInRange(s, "unreachable_hold_cycles", p.unreachable_hold_cycles, 0, 1000);
  return c;
}

std::string scorerNamespace(const std::string& lookup_name) {
  const auto slash = lookup_name.rfind('/');
  return slash == std::string::npos ? lookup_name : lookup_name.substr(slash + 1);
}

ScorerParams readScorerParams(const go2_params::ParamSource& source, const std::string& ns) {
  ScorerParams params(source.fullName(ns));
  if (source.has(ns) && source.keys(ns).empty()) {
    throw std::invalid_argument("parameter '" + source.fullName(ns) +
                                "' must be a dictionary of the scorer's weights");
  }
  for (const std::string& key : source.keys(ns)) {
    const std::string name = ns + "/" + key;
    double v = 0.0;
    bool b = false;
    try {
      source.getDouble(name, v);
    } catch (const std::invalid_argument&) {
      try {
        source.getBool(name, b);
      } catch (const std::invalid_argument&) {
        throw std::invalid_argument("parameter '" + source.fullName(name) + "' must be a number");
      }
      v = b ? 1.0 : 0.0;
    }
    params.set(key, v);
  }
  return params;
}

std::vector<std::string> initializeScorer(FrontierScorer& scorer, const std::string& lookup_name,
                                          const go2_params::ParamSource& source) {
  const std::string ns = scorerNamespace(lookup_name);
  const ScorerParams params = readScorerParams(source, ns);
  scorer.initialize(ns, params);
  std::vector<std::string> unused;
  for (const std::string& key : params.unusedKeys()) {
    unused.push_back(source.fullName(ns + "/" + key));
  }
  return unused;
}

}  // namespace go2_frontier
