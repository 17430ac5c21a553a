// Nearest frontier baseline: score = -w_distance * D [m] (shortest path wins).
#pragma once

#include "go2_frontier/frontier_scorer.h"

namespace go2_frontier {

class NearestFrontierScorer : public FrontierScorer {
 public:
  void initialize(const std::string& name, const ScorerParams& params) override;
  double score(const FrontierFeatures& f, const ScoringContext& context) const override;

 private:
  double w_distance_ = 1.0;
};

}  // namespace go2_frontier
