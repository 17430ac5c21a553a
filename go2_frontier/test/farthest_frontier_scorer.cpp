// A scorer as a third party would write it in their own package: it uses only
// the public go2_frontier/frontier_scorer.h header and pluginlib, and is found by
// name through test/test_scorers.xml. It prefers the farthest frontier (the
// opposite of NearestFrontierScorer), so a test can tell which one ran.
#include <go2_frontier/frontier_scorer.h>

#include <pluginlib/class_list_macros.hpp>

namespace go2_frontier_test {

class FarthestFrontierScorer : public go2_frontier::FrontierScorer {
 public:
  void initialize(const std::string& /*name*/, const go2_frontier::ScorerParams& params) override {
    gain_ = params.weight("gain", 1.0);
  }
  double score(const go2_frontier::FrontierFeatures& f,
               const go2_frontier::ScoringContext& /*context*/) const override {
    return gain_ * f.travel_cost_m;
  }

 private:
  double gain_ = 1.0;
};

}  // namespace go2_frontier_test

PLUGINLIB_EXPORT_CLASS(go2_frontier_test::FarthestFrontierScorer, go2_frontier::FrontierScorer)
