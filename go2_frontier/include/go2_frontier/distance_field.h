// Exact Euclidean distance [m] from every cell to the nearest occupied cell
// (Felzenszwalb & Huttenlocher separable squared-EDT). Unknown cells are not
// obstacles. Cells of a map without any obstacle get +infinity.
#pragma once

#include <vector>

#include "go2_frontier/occupancy_grid.h"

namespace go2_frontier {

class DistanceField {
 public:
  // Cells with value >= occupied_threshold are obstacles.
  void compute(const OccupancyGrid& map, int occupied_threshold);
  float distance_m(int idx) const { return dist_m_[idx]; }
  const std::vector<float>& distances_m() const { return dist_m_; }

 private:
  void transform1d(int n);

  std::vector<float> dist_m_;
  std::vector<double> sq_;  // squared distances in cells^2, per cell
  std::vector<double> f_, d_, z_;
  std::vector<int> v_;
};

}  // namespace go2_frontier
