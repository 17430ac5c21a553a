// Situation-aware method: J(f) = wI I_n + wO O_n + wR R_n - wT T_n - wD D_n
// over the normalised features.
#pragma once

#include "go2_frontier/frontier_scorer.h"

namespace go2_frontier {

class SituationAwareScorer : public FrontierScorer {
 public:
  void initialize(const std::string& name, const ScorerParams& params) override;
  double score(const FrontierFeatures& f, const ScoringContext& context) const override;

 private:
  double w_info_ = 1.0;
  double w_observation_ = 0.5;
  double w_rescue_ = 2.0;
  double w_terrain_ = 0.5;
  double w_distance_ = 1.0;
};

}  // namespace go2_frontier
