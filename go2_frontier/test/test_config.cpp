// readFrontierPlannerConfig / readScorerParams over go2_params: the package's
// config/frontier_planner.yaml and the code have the same defaults, bad values
// are refused with the parameter's full name, scorer weights come from the
// scorer's namespace and typos are reported.
#include <go2_frontier/frontier_planner_config.h>
#include <go2_frontier/situation_aware_scorer.h>
#include <go2_params/yaml_param_source.h>
#include <gtest/gtest.h>

#include <set>
#include <string>

using namespace go2_frontier;
using go2_params::YamlParamSource;

namespace {
YamlParamSource doc(const std::string& text) {
  return YamlParamSource(YAML::Load(text), "test.yaml");
}

// Records every name the reader asks for.
class Recording : public go2_params::ParamSource {
 public:
  explicit Recording(const go2_params::ParamSource& s) : s_(s) {}
  bool getDouble(const std::string& n, double& v) const override {
    return note(n), s_.getDouble(n, v);
  }
  bool getInt(const std::string& n, int& v) const override { return note(n), s_.getInt(n, v); }
  bool getBool(const std::string& n, bool& v) const override { return note(n), s_.getBool(n, v); }
  bool getString(const std::string& n, std::string& v) const override {
    return note(n), s_.getString(n, v);
  }
  bool getDoubleList(const std::string& n, std::vector<double>& v) const override {
    return note(n), s_.getDoubleList(n, v);
  }
  bool has(const std::string& n) const override { return s_.has(n); }
  std::vector<std::string> keys(const std::string& n) const override { return s_.keys(n); }
  std::string fullName(const std::string& n) const override { return s_.fullName(n); }
  mutable std::set<std::string> asked;

 private:
  void note(const std::string& n) const { asked.insert(n); }
  const go2_params::ParamSource& s_;
};

std::string errorOf(const std::string& text) {
  try {
    readFrontierPlannerConfig(doc(text));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(FrontierPlannerConfig, ThePackageYamlHoldsTheCodeDefaults) {
  const FrontierPlannerConfig d;  // the code's defaults
  const YamlParamSource file =
      YamlParamSource::fromFile(std::string(GO2_FRONTIER_DIR) + "/config/frontier_planner.yaml");
  // Every key of the file is one the reader knows (the yaml is not stale) ...
  const FrontierPlannerConfig c = readFrontierPlannerConfig(file);
  // ... and it sets the same values as the code.
  EXPECT_EQ(c.planner_frequency_hz, d.planner_frequency_hz);
  EXPECT_EQ(c.lockstep, d.lockstep);
  EXPECT_EQ(c.lockstep_input_timeout_s, d.lockstep_input_timeout_s);
  EXPECT_EQ(c.robot_base_frame, d.robot_base_frame);
  EXPECT_EQ(c.global_frame, d.global_frame);
  EXPECT_EQ(c.visualize, d.visualize);
  EXPECT_EQ(c.scorer, d.scorer);
  EXPECT_EQ(c.label_top_n, d.label_top_n);
  EXPECT_EQ(c.tf_timeout_s, d.tf_timeout_s);
  EXPECT_EQ(c.mission.return_to_start, d.mission.return_to_start);
  EXPECT_EQ(c.mission.finished_after_cycles, d.mission.finished_after_cycles);
  EXPECT_EQ(c.mission.goal_replan_shift_m, d.mission.goal_replan_shift_m);
  EXPECT_EQ(c.mission.blocked_spot_s, d.mission.blocked_spot_s);
  EXPECT_EQ(c.mission.blocked_spot_radius_m, d.mission.blocked_spot_radius_m);
  EXPECT_EQ(c.mission.blocked_spot_ahead_m, d.mission.blocked_spot_ahead_m);
  EXPECT_EQ(c.mission.stuck_window_s, d.mission.stuck_window_s);
  EXPECT_EQ(c.mission.stuck_max_move_m, d.mission.stuck_max_move_m);
  EXPECT_EQ(c.mission.blocked_spot_on_timeout, d.mission.blocked_spot_on_timeout);
  EXPECT_EQ(c.mission.blocked_spot_lift, d.mission.blocked_spot_lift);
  EXPECT_EQ(c.mission.unreachable_finish_s, d.mission.unreachable_finish_s);
  EXPECT_EQ(c.mission.replan_while_recovering, d.mission.replan_while_recovering);
  EXPECT_EQ(c.mission.recovery_replan_max_shift_m, d.mission.recovery_replan_max_shift_m);
  const GridPlannerParams &g = c.core.planner, &gd = d.core.planner;
  EXPECT_EQ(g.robot_radius_m, gd.robot_radius_m);
  EXPECT_EQ(g.circumscribed_radius_m, gd.circumscribed_radius_m);
  EXPECT_EQ(g.inflation_radius_m, gd.inflation_radius_m);
  EXPECT_EQ(g.inflation_cost_weight, gd.inflation_cost_weight);
  EXPECT_EQ(g.occupied_threshold, gd.occupied_threshold);
  EXPECT_EQ(g.allow_unknown, gd.allow_unknown);
  EXPECT_EQ(g.start_search_radius_m, gd.start_search_radius_m);
  const FrontierExtractorParams &e = c.core.extractor, &ed = d.core.extractor;
  EXPECT_EQ(e.min_frontier_size_m, ed.min_frontier_size_m);
  EXPECT_EQ(e.max_frontier_length_m, ed.max_frontier_length_m);
  EXPECT_EQ(e.goal_search_radius_m, ed.goal_search_radius_m);
  EXPECT_EQ(e.goal_search_min_clearance_m, ed.goal_search_min_clearance_m);
  EXPECT_EQ(e.goal_turn_clearance_m, ed.goal_turn_clearance_m);
  EXPECT_EQ(e.min_goal_distance_m, ed.min_goal_distance_m);
  EXPECT_EQ(e.goal_keep_radius_m, ed.goal_keep_radius_m);
  EXPECT_EQ(e.goal_left_memory_cycles, ed.goal_left_memory_cycles);
  EXPECT_EQ(e.goal_left_memory_lost_only, ed.goal_left_memory_lost_only);
  const FeatureComputerParams &f = c.core.features, &fd = d.core.features;
  EXPECT_EQ(f.sensor_range_m, fd.sensor_range_m);
  EXPECT_EQ(f.ray_count, fd.ray_count);
  EXPECT_EQ(f.observation_radius_m, fd.observation_radius_m);
  EXPECT_EQ(f.sigma_r_m, fd.sigma_r_m);
  EXPECT_EQ(f.clearance_margin_m, fd.clearance_margin_m);
  EXPECT_EQ(f.clearance_weight, fd.clearance_weight);
  EXPECT_EQ(f.unknown_terrain_difficulty, fd.unknown_terrain_difficulty);
  const NormalizerParams &n = c.core.normalizer, &nd = d.core.normalizer;
  EXPECT_EQ(n.info_gain_ref_cells, nd.info_gain_ref_cells);
  EXPECT_EQ(n.observation_deficit_ref_m2, nd.observation_deficit_ref_m2);
  EXPECT_EQ(n.rescue_relevance_ref, nd.rescue_relevance_ref);
  EXPECT_EQ(n.terrain_penalty_ref, nd.terrain_penalty_ref);
  EXPECT_EQ(n.terrain_uncertainty_ref, nd.terrain_uncertainty_ref);
  EXPECT_EQ(n.travel_cost_ref_m, nd.travel_cost_ref_m);
  const GoalSelectorParams &s = c.core.selector, &sd = d.core.selector;
  EXPECT_EQ(s.hysteresis_abs, sd.hysteresis_abs);
  EXPECT_EQ(s.hysteresis_rel, sd.hysteresis_rel);
  EXPECT_EQ(s.same_goal_radius_m, sd.same_goal_radius_m);
  EXPECT_EQ(s.same_frontier_radius_m, sd.same_frontier_radius_m);
  EXPECT_EQ(s.blacklist_radius_m, sd.blacklist_radius_m);
  EXPECT_EQ(s.progress_timeout_s, sd.progress_timeout_s);
  EXPECT_EQ(s.progress_min_m, sd.progress_min_m);
  EXPECT_EQ(s.switch_confirm_cycles, sd.switch_confirm_cycles);
  EXPECT_EQ(s.abandoned_memory, sd.abandoned_memory);
  EXPECT_EQ(s.abandon_goal_trail, sd.abandon_goal_trail);
  EXPECT_EQ(s.avoid_recent_goals, sd.avoid_recent_goals);
  EXPECT_EQ(c.core.footprint_free_radius_m, d.core.footprint_free_radius_m);
  EXPECT_EQ(c.core.incremental_extraction, d.core.incremental_extraction);
  EXPECT_EQ(c.core.unreachable_hold_cycles, d.core.unreachable_hold_cycles);
  // Every key of the file is read (no stale or misspelt key), and every key the
  // reader knows is in the file (so the file documents them all).
  const Recording rec(file);
  readFrontierPlannerConfig(rec);
  const std::set<std::string> scorers = {"NearestFrontierScorer", "InformationGainScorer",
                                         "RiskAwareScorer", "SituationAwareScorer"};
  std::set<std::string> in_file;
  for (const std::string& k : file.keys("")) {
    if (scorers.count(k) == 0) {
      in_file.insert(k);
      EXPECT_EQ(rec.asked.count(k), 1u)
          << "config/frontier_planner.yaml: '" << k << "' is not a frontier_planner parameter";
    }
  }
  for (const std::string& k : rec.asked) {
    EXPECT_EQ(in_file.count(k), 1u) << "'" << k << "' is missing from config/frontier_planner.yaml";
  }
  EXPECT_GE(in_file.size(), 40u);
  for (const std::string& ns : scorers) {
    EXPECT_FALSE(file.keys(ns).empty()) << ns;
  }
}

TEST(FrontierPlannerConfig, MissingKeysKeepTheDefaultsAndValuesAreRead) {
  const FrontierPlannerConfig c = readFrontierPlannerConfig(
      doc("planner_frequency: 2\nlockstep: true\nrobot_radius_m: 0.2\nswitch_confirm_cycles: 4\n"
          "scorer: go2_frontier/NearestFrontierScorer\n"));
  EXPECT_DOUBLE_EQ(c.planner_frequency_hz, 2.0);
  EXPECT_TRUE(c.lockstep);
  EXPECT_DOUBLE_EQ(c.core.planner.robot_radius_m, 0.2);
  EXPECT_EQ(c.core.selector.switch_confirm_cycles, 4);
  EXPECT_EQ(c.scorer, "go2_frontier/NearestFrontierScorer");
  EXPECT_EQ(c.mission.finished_after_cycles, MissionParams().finished_after_cycles);
}

TEST(FrontierPlannerConfig, BadValuesNameTheParameter) {
  EXPECT_NE(errorOf("robot_radius_m: -1\n").find("test.yaml: robot_radius_m"), std::string::npos)
      << errorOf("robot_radius_m: -1\n");
  EXPECT_NE(errorOf("planner_frequency: fast\n").find("planner_frequency"), std::string::npos);
  EXPECT_NE(errorOf("finished_after_cycles: 0\n").find("finished_after_cycles"), std::string::npos);
  EXPECT_NE(errorOf("blocked_spot_radius_m: -0.1\n").find("blocked_spot_radius_m"),
            std::string::npos);
  EXPECT_NE(errorOf("robot_radius_m: 0.4\n").find("circumscribed_radius_m"), std::string::npos);
  EXPECT_NE(errorOf("inflation_radius_m: 0.2\n").find("inflation_radius_m"), std::string::npos);
  EXPECT_NE(errorOf("occupied_threshold: 101\n").find("occupied_threshold"), std::string::npos);
  EXPECT_NE(errorOf("scorer: ''\n").find("scorer"), std::string::npos);
  EXPECT_NE(errorOf("unknown_terrain_difficulty: 2\n").find("unknown_terrain_difficulty"),
            std::string::npos);
  // The kept goal lets go by a jump of up to goal_keep_radius_m: the selector must still
  // call it the same goal.
  const std::string keep = errorOf("goal_keep_radius_m: 1.2\n");
  EXPECT_NE(keep.find("goal_keep_radius_m"), std::string::npos) << keep;
  EXPECT_NE(keep.find("same_goal_radius_m"), std::string::npos) << keep;
  EXPECT_EQ(errorOf("goal_keep_radius_m: 1.2\nsame_goal_radius_m: 1.5\n"), "");
  EXPECT_NE(errorOf("goal_keep_radius_m: -0.1\n").find("goal_keep_radius_m"), std::string::npos);
  EXPECT_EQ(errorOf("robot_radius_m: 0.1\n"), "");
}

TEST(FrontierPlannerConfig, ScorerWeightsFromItsNamespace) {
  const YamlParamSource s =
      doc("SituationAwareScorer: {w_info: 2, w_rescue: 0.5, w_typo: 1, w_flag: true}\n");
  EXPECT_EQ(scorerNamespace("go2_frontier/SituationAwareScorer"), "SituationAwareScorer");
  const ScorerParams p = readScorerParams(s, "SituationAwareScorer");
  EXPECT_DOUBLE_EQ(p.weight("w_info", 1.0), 2.0);
  EXPECT_DOUBLE_EQ(p.weight("w_flag", 0.0), 1.0);  // bools count as 1 / 0
  SituationAwareScorer sa;
  const std::vector<std::string> unused =
      initializeScorer(sa, "go2_frontier/SituationAwareScorer", s);
  ASSERT_EQ(unused.size(), 2u);
  EXPECT_EQ(unused[0], "test.yaml: SituationAwareScorer/w_flag");
  EXPECT_EQ(unused[1], "test.yaml: SituationAwareScorer/w_typo");
  // A bad weight names its full parameter name.
  SituationAwareScorer bad;
  try {
    initializeScorer(bad, "go2_frontier/SituationAwareScorer",
                     doc("SituationAwareScorer: {w_info: -1}\n"));
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("SituationAwareScorer/w_info"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(
      readScorerParams(doc("SituationAwareScorer: {w_info: abc}\n"), "SituationAwareScorer"),
      std::invalid_argument);
  EXPECT_THROW(readScorerParams(doc("SituationAwareScorer: 3\n"), "SituationAwareScorer"),
               std::invalid_argument);
}
