#include "go2_frontier/feature_normalizer.h"
#include "go2_frontier/param_checks.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace go2_frontier {

FeatureNormalizer::FeatureNormalizer(const NormalizerParams& params) : params_(params) {
  requirePositive("info_gain_ref_cells", params.info_gain_ref_cells);
  requirePositive("observation_deficit_ref_m2", params.observation_deficit_ref_m2);
  requirePositive("rescue_relevance_ref", params.rescue_relevance_ref);
  requirePositive("terrain_penalty_ref", params.terrain_penalty_ref);
  requirePositive("terrain_uncertainty_ref", params.terrain_uncertainty_ref);
  requirePositive("travel_cost_ref_m", params.travel_cost_ref_m);
}

double FeatureNormalizer::normalizeValue(double x, double max_x, double ref) {
  if (!std::isfinite(x) || x <= 0.0) {
    return 0.0;
  }
  return std::clamp(x / std::max(max_x, ref), 0.0, 1.0);
}

int FeatureNormalizer::normalize(std::vector<FrontierFeatures>& features) const {
  int bad = 0;
  auto sanitize = [&bad](double& x) {
    if (!std::isfinite(x) || x < 0.0) {
      ++bad;
      x = 0.0;
    }
  };
  double max_i = 0.0, max_o = 0.0, max_r = 0.0, max_t = 0.0, max_u = 0.0, max_d = 0.0;
  for (FrontierFeatures& f : features) {
    sanitize(f.info_gain_cells);
    sanitize(f.observation_deficit_m2);
    sanitize(f.rescue_relevance);
    sanitize(f.terrain_penalty);
    sanitize(f.terrain_uncertainty);
    sanitize(f.travel_cost_m);
    max_i = std::max(max_i, f.info_gain_cells);
    max_o = std::max(max_o, f.observation_deficit_m2);
    max_r = std::max(max_r, f.rescue_relevance);
    max_t = std::max(max_t, f.terrain_penalty);
    max_u = std::max(max_u, f.terrain_uncertainty);
    max_d = std::max(max_d, f.travel_cost_m);
  }
  for (FrontierFeatures& f : features) {
    f.info_gain_norm = normalizeValue(f.info_gain_cells, max_i, params_.info_gain_ref_cells);
    f.observation_deficit_norm =
        normalizeValue(f.observation_deficit_m2, max_o, params_.observation_deficit_ref_m2);
    f.rescue_relevance_norm =
        normalizeValue(f.rescue_relevance, max_r, params_.rescue_relevance_ref);
    f.terrain_penalty_norm = normalizeValue(f.terrain_penalty, max_t, params_.terrain_penalty_ref);
    f.terrain_uncertainty_norm =
        normalizeValue(f.terrain_uncertainty, max_u, params_.terrain_uncertainty_ref);
    f.travel_cost_norm = normalizeValue(f.travel_cost_m, max_d, params_.travel_cost_ref_m);
  }
  return bad;
}

}  // namespace go2_frontier
