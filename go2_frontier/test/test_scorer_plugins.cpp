// pluginlib: the four scorers and the external test scorer load by name; a bad
// name is refused with a clear exception.
#include <go2_frontier/frontier_scorer.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <pluginlib/class_loader.hpp>

using go2_frontier::FrontierFeatures;
using go2_frontier::FrontierScorer;
using go2_frontier::ScorerParams;
using go2_frontier::ScoringContext;

namespace {
FrontierFeatures near_() {
  FrontierFeatures f;
  f.travel_cost_m = 2.0;
  f.travel_cost_norm = 0.2;
  f.info_gain_cells = 10;
  f.info_gain_norm = 0.1;
  return f;
}
FrontierFeatures far_() {
  FrontierFeatures f;
  f.travel_cost_m = 10.0;
  f.travel_cost_norm = 1.0;
  f.info_gain_cells = 10;
  f.info_gain_norm = 0.1;
  return f;
}
// One loader per test, created before (so destroyed after) the instances it made;
// a static loader would be destroyed after class_loader's own statics.
class ScorerPlugins : public ::testing::Test {
 protected:
  pluginlib::ClassLoader<FrontierScorer>& loader() { return loader_; }
  pluginlib::ClassLoader<FrontierScorer> loader_{"go2_frontier", "go2_frontier::FrontierScorer"};
};
}  // namespace

TEST_F(ScorerPlugins, AllFourAreDeclaredAndLoadByName) {
  const auto declared = loader().getDeclaredClasses();
  for (const char* name :
       {"go2_frontier/NearestFrontierScorer", "go2_frontier/InformationGainScorer",
        "go2_frontier/RiskAwareScorer", "go2_frontier/SituationAwareScorer"}) {
    EXPECT_NE(std::find(declared.begin(), declared.end(), name), declared.end()) << name;
    std::shared_ptr<FrontierScorer> s = loader().createSharedInstance(name);
    ASSERT_TRUE(s) << name;
    s->initialize(name, ScorerParams(name));
    // Every one of them prefers the near candidate when gains are equal.
    EXPECT_GT(s->score(near_(), ScoringContext{}), s->score(far_(), ScoringContext{})) << name;
  }
}

TEST_F(ScorerPlugins, ExternalTestPluginLoadsWithoutChangesToThePackage) {
  std::shared_ptr<FrontierScorer> s =
      loader().createSharedInstance("go2_frontier_test/FarthestFrontierScorer");
  ASSERT_TRUE(s);
  s->initialize("FarthestFrontierScorer", ScorerParams("FarthestFrontierScorer"));
  EXPECT_GT(s->score(far_(), ScoringContext{}), s->score(near_(), ScoringContext{}));
}

TEST_F(ScorerPlugins, UnknownNameIsRefused) {
  const auto declared = loader().getDeclaredClasses();
  EXPECT_EQ(std::find(declared.begin(), declared.end(), "go2_frontier/NoSuchScorer"),
            declared.end());
  EXPECT_FALSE(loader().isClassAvailable("go2_frontier/NoSuchScorer"));
  EXPECT_THROW(loader().createSharedInstance("go2_frontier/NoSuchScorer"),
               pluginlib::PluginlibException);
}
