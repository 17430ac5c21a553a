// Base class of the pluginlib frontier scorers (ROS-free). A scorer maps the
// features of one candidate to a score; the planner goes to the argmax.
// Third parties derive from it in their own package, export the class with
// PLUGINLIB_EXPORT_CLASS(..., go2_frontier::FrontierScorer) and list it in a
// plugin XML exported as <go2_frontier plugin="${prefix}/their_plugins.xml"/>.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <string>

#include "go2_frontier/frontier_features.h"
#include "go2_frontier/scorer_params.h"

namespace go2_frontier {

// What a scorer may know about the cycle besides the candidate's features.
struct ScoringContext {
  std::size_t candidate_count = 0;
  double resolution_m = 0.0;
  Eigen::Vector2d robot_m = Eigen::Vector2d::Zero();
};

class FrontierScorer {
 public:
  virtual ~FrontierScorer() = default;
  FrontierScorer(const FrontierScorer&) = delete;
  FrontierScorer& operator=(const FrontierScorer&) = delete;

  // Reads the scorer's parameters from its namespace `name`; throws
  // std::invalid_argument naming a bad parameter.
  virtual void initialize(const std::string& name, const ScorerParams& params) = 0;
  // Higher is better. Must be finite.
  virtual double score(const FrontierFeatures& features, const ScoringContext& context) const = 0;

 protected:
  FrontierScorer() = default;  // pluginlib needs a no-argument constructor
};

}  // namespace go2_frontier
