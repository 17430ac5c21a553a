// The four scorers of the study (exported to pluginlib in scorer_plugins.cpp).
#include <algorithm>

#include "go2_frontier/information_gain_scorer.h"
#include "go2_frontier/nearest_frontier_scorer.h"
#include "go2_frontier/risk_aware_scorer.h"
#include "go2_frontier/situation_aware_scorer.h"

namespace go2_frontier {

void NearestFrontierScorer::initialize(const std::string& /*name*/, const ScorerParams& params) {
  w_distance_ = params.get("w_distance", w_distance_, 1e-9, 1e6);
}

double NearestFrontierScorer::score(const FrontierFeatures& f, const ScoringContext&) const {
  return -w_distance_ * f.travel_cost_m;
}

void InformationGainScorer::initialize(const std::string& /*name*/, const ScorerParams& params) {
  w_info_ = params.get("w_info", w_info_, 1e-9, 1e6);
  distance_offset_m_ = params.get("distance_offset_m", distance_offset_m_, 1e-3, 1e3);
}

double InformationGainScorer::score(const FrontierFeatures& f, const ScoringContext&) const {
  return w_info_ * f.info_gain_cells / (f.travel_cost_m + distance_offset_m_);
}

void RiskAwareScorer::initialize(const std::string& /*name*/, const ScorerParams& params) {
  w_info_ = params.weight("w_info", w_info_);
  w_distance_ = params.weight("w_distance", w_distance_);
  w_terrain_ = params.weight("w_terrain", w_terrain_);
  w_uncertainty_ = params.weight("w_uncertainty", w_uncertainty_);
  max_difficulty_ = params.get("max_difficulty", max_difficulty_, 0.0, 1.0);
  veto_penalty_ = params.weight("veto_penalty", veto_penalty_);
}

double RiskAwareScorer::score(const FrontierFeatures& f, const ScoringContext&) const {
  double s = w_info_ * f.info_gain_norm - w_distance_ * f.travel_cost_norm -
             w_terrain_ * f.terrain_penalty_norm - w_uncertainty_ * f.terrain_uncertainty_norm;
  if (f.terrain_max > max_difficulty_) {
    s -= veto_penalty_;
  }
  return s;
}

void SituationAwareScorer::initialize(const std::string& /*name*/, const ScorerParams& params) {
  w_info_ = params.weight("w_info", w_info_);
  w_observation_ = params.weight("w_observation", w_observation_);
  w_rescue_ = params.weight("w_rescue", w_rescue_);
  w_terrain_ = params.weight("w_terrain", w_terrain_);
  w_distance_ = params.weight("w_distance", w_distance_);
}

double SituationAwareScorer::score(const FrontierFeatures& f, const ScoringContext&) const {
  return w_info_ * f.info_gain_norm + w_observation_ * f.observation_deficit_norm +
         w_rescue_ * f.rescue_relevance_norm - w_terrain_ * f.terrain_penalty_norm -
         w_distance_ * f.travel_cost_norm;
}

}  // namespace go2_frontier
