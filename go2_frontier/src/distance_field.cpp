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
  sq_.assign(map.size(), kFar);
  f_.resize(n);
  d_.resize(n);
  z_.resize(n + 1);
  v_.resize(n);
  for (int i = 0; i < map.size(); ++i) {
    if (map[i] >= occupied_threshold) {
      sq_[i] = 0.0;
    }
  }
  for (int x = 0; x < w; ++x) {  // columns
    for (int y = 0; y < h; ++y) {
      f_[y] = sq_[y * w + x];
    }
    transform1d(h);
    for (int y = 0; y < h; ++y) {
      sq_[y * w + x] = d_[y];
    }
  }
  for (int y = 0; y < h; ++y) {  // rows
    for (int x = 0; x < w; ++x) {
      f_[x] = sq_[y * w + x];
    }
    transform1d(w);
    for (int x = 0; x < w; ++x) {
      sq_[y * w + x] = d_[x];
    }
  }
  dist_m_.resize(map.size());
  const double res = map.resolution_m();
  for (int i = 0; i < map.size(); ++i) {
    dist_m_[i] = sq_[i] >= kFar * 0.5 ? std::numeric_limits<float>::infinity()
                                      : static_cast<float>(std::sqrt(sq_[i]) * res);
  }
}

}  // namespace go2_frontier
