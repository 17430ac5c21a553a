// Risk-aware baseline: strong penalties on difficult and uncertain terrain,
// score = w_info I_n - w_distance D_n - w_terrain T_n - w_uncertainty U_n
//         - veto_penalty [if the worst difficulty on the path > max_difficulty].
#pragma once

#include "go2_frontier/frontier_scorer.h"

namespace go2_frontier {

class RiskAwareScorer : public FrontierScorer {
 public:
  void initialize(const std::string& name, const ScorerParams& params) override;
  double score(const FrontierFeatures& f, const ScoringContext& context) const override;

 private:
  double w_info_ = 0.5;
  double w_distance_ = 1.0;
  double w_terrain_ = 4.0;
  double w_uncertainty_ = 2.0;
  double max_difficulty_ = 0.6;
  double veto_penalty_ = 10.0;
};

}  // namespace go2_frontier
