// Information gain baseline: expected map gain per unit of travel,
// score = w_info * I [cells] / (D [m] + distance_offset_m).
#pragma once

#include "go2_frontier/frontier_scorer.h"

namespace go2_frontier {

class InformationGainScorer : public FrontierScorer {
 public:
  void initialize(const std::string& name, const ScorerParams& params) override;
  double score(const FrontierFeatures& f, const ScoringContext& context) const override;

 private:
  double w_info_ = 1.0;
  double distance_offset_m_ = 1.0;
};

}  // namespace go2_frontier
