#include "go2_frontier/distance_field.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace go2_frontier {

namespace {
constexpr double kFar = 1e20;  // "no obstacle" in squared cells; finite so arithmetic stays exact
}

// 1-D squared distance transform of f_[0..n) into d_ (lower envelope of parabolas).
void DistanceField::transform1d(int n) {
  int k = 0;
  v_[0] = 0;
  z_[0] = -std::numeric_limits<double>::infinity();
  z_[1] = std::numeric_limits<double>::infinity();
  for (int q = 1; q < n; ++q) {
    double s =
        ((f_[q] + static_cast<double>(q) * q) - (f_[v_[k]] + static_cast<double>(v_[k]) * v_[k])) /
        (2.0 * (q - v_[k]));
    while (s <= z_[k]) {
      --k;
      s = ((f_[q] + static_cast<double>(q) * q) -
           (f_[v_[k]] + static_cast<double>(v_[k]) * v_[k])) /
          (2.0 * (q - v_[k]));
    }
    ++k;
    v_[k] = q;
    z_[k] = s;
    z_[k + 1] = std::numeric_limits<double>::infinity();
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z_[k + 1] < q) {
      ++k;
    }
    const double dq = q - v_[k];
    d_[q] = dq * dq + f_[v_[k]];
  }
}

void DistanceField::compute(const OccupancyGrid& map, int occupied_threshold) {
  const int w = map.width();
  const int h = map.height();
  const int n = std::max(w, h);
  sq_.resize(map.size());
  f_.resize(n);
  d_.resize(n);
  z_.resize(n + 1);
  v_.resize(n);
  // Phase 1 (Meijster): vertical distance to the nearest obstacle in the column,
  // two row-major sweeps (cache friendly). kFar where the column has none.
  const double far_cells = static_cast<double>(w + h);
  for (int x = 0; x < w; ++x) {
    sq_[x] = map[x] >= occupied_threshold ? 0.0 : far_cells;
  }
  for (int y = 1; y < h; ++y) {
    const int row = y * w;
    for (int x = 0; x < w; ++x) {
      sq_[row + x] = map[row + x] >= occupied_threshold ? 0.0 : sq_[row - w + x] + 1.0;
    }
  }
  for (int y = h - 2; y >= 0; --y) {
    const int row = y * w;
    for (int x = 0; x < w; ++x) {
      sq_[row + x] = std::min(sq_[row + x], sq_[row + w + x] + 1.0);
    }
  }
  // Phase 2: exact 1-D squared transform along each row of g^2.
  dist_m_.resize(map.size());
  const double res = map.resolution_m();
  for (int y = 0; y < h; ++y) {
    const int row = y * w;
    for (int x = 0; x < w; ++x) {
      const double g = sq_[row + x];
      f_[x] = g >= far_cells ? kFar : g * g;
    }
    transform1d(w);
    for (int x = 0; x < w; ++x) {
      dist_m_[row + x] = d_[x] >= kFar * 0.5 ? std::numeric_limits<float>::infinity()
                                             : static_cast<float>(std::sqrt(d_[x]) * res);
    }
  }
}

}  // namespace go2_frontier
