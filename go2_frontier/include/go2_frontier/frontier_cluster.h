// One frontier cluster: its cells, centroid and the reachable goal chosen for it.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace go2_frontier {

struct FrontierCluster {
  std::vector<int> cells;                                // cell indices in the projected map
  Eigen::Vector2d centroid_m = Eigen::Vector2d::Zero();  // mean of the cell centres
  int goal_cell = -1;  // reachable goal cell, -1 before assignGoals
  Eigen::Vector2d goal_m = Eigen::Vector2d::Zero();
};

}  // namespace go2_frontier
