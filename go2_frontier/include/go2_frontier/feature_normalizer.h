// Normalisation of each feature across the candidates of one cycle:
//   x_n = x / max(max_i x_i, x_ref)  in [0, 1],
// ratio-preserving (no min-max stretching of tiny differences), and the
// reference scale x_ref keeps weak evidence weak (a lone 0.1 cue stays 0.1).
// One candidate: x_n = min(x / x_ref, 1); equal values: all equal; all 0: all 0.
#pragma once

#include <vector>

#include "go2_frontier/frontier_features.h"

namespace go2_frontier {

struct NormalizerParams {
  double info_gain_ref_cells = 1.0;
  double observation_deficit_ref_m2 = 1.0;
  double rescue_relevance_ref = 1.0;  // one fully confident cue right at the goal
  double terrain_penalty_ref = 1.0;   // T is already a mean in [0, 1 + clearance_weight]
  double terrain_uncertainty_ref = 1.0;
  double travel_cost_ref_m = 1.0;
};

class FeatureNormalizer {
 public:
  // Throws std::invalid_argument naming a non-positive or non-finite reference.
  explicit FeatureNormalizer(const NormalizerParams& params = NormalizerParams());
  // Fills the *_norm fields. Non-finite or negative raw values count as 0 and
  // are counted in the return value.
  int normalize(std::vector<FrontierFeatures>& features) const;
  // x / max(max_x, ref), clamped to [0, 1].
  static double normalizeValue(double x, double max_x, double ref);

 private:
  NormalizerParams params_;
};

}  // namespace go2_frontier
