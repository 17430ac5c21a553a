// Closed loop on the core (exploration_sim): every scorer must finish the
// exploration (no endless loop on unresolvable frontiers), never plan through
// a real obstacle, and leave almost all reachable free space known.
#include <go2_frontier/information_gain_scorer.h>
#include <go2_frontier/nearest_frontier_scorer.h>
#include <go2_frontier/risk_aware_scorer.h>
#include <go2_frontier/situation_aware_scorer.h>
#include <gtest/gtest.h>

#include <memory>

#include "exploration_sim.h"

using namespace go2_frontier;

namespace {

template <typename S>
std::shared_ptr<FrontierScorer> make() {
  auto s = std::make_shared<S>();
  s->initialize("test", ScorerParams());
  return s;
}

void check(const char* name, std::shared_ptr<FrontierScorer> scorer) {
  const SyntheticScene scene = makeSyntheticBuilding(20.0, 15.0, 0.1, 11u, 0.1);
  const ExplorationRun r = simulateExploration(scene, FrontierPlannerParams{}, scorer, 400, 6.0);
  std::printf("%s: finished %d after %d cycles, path %.1f m, known %.3f of reachable free\n", name,
              r.finished, r.cycles, r.path_m, r.known_fraction);
  EXPECT_TRUE(r.finished) << name;
  EXPECT_GT(r.known_fraction, 0.97) << name;
  EXPECT_EQ(r.plans_through_obstacles, 0) << name;
}

}  // namespace

TEST(ExplorationLoop, NearestFrontierFinishes) {
  check("NearestFrontier", make<NearestFrontierScorer>());
}
TEST(ExplorationLoop, InformationGainFinishes) {
  check("InformationGain", make<InformationGainScorer>());
}
TEST(ExplorationLoop, RiskAwareFinishes) {
  check("RiskAware", make<RiskAwareScorer>());
}
TEST(ExplorationLoop, SituationAwareFinishes) {
  check("SituationAware", make<SituationAwareScorer>());
}
