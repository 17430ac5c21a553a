// A tentative victim cue in the map frame with detector confidence s_v in [0, 1].
#pragma once

#include <Eigen/Core>

namespace go2_frontier {

struct VictimCuePoint {
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
  double confidence = 0.0;
};

}  // namespace go2_frontier
