#include "grid_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace go2_control_bench {

using go2_sim_bullet::ObjectKind;
using go2_sim_bullet::Shape;
using go2_sim_bullet::WorldObject;

GridPlanner::GridPlanner(const go2_sim_bullet::World& world, double resolution_m)
    : ox_(world.min_x_m - 1.0), oy_(world.min_y_m - 1.0), res_(resolution_m) {
  w_ = static_cast<int>(std::ceil((world.max_x_m - world.min_x_m + 2.0) / res_));
  h_ = static_cast<int>(std::ceil((world.max_y_m - world.min_y_m + 2.0) / res_));
  std::vector<char> occ(static_cast<std::size_t>(w_) * h_, 0);
  for (const WorldObject& o : world.objects) {
    if (o.kind == ObjectKind::Rubble || o.centre_m.z() - 0.5 * o.size_m.z() > 0.5) {
      continue;  // rubble is walked over; overhangs above the robot do not block
    }
    const double r = 0.5 * o.size_m.head<2>().norm();
    const int x0 = std::max(0, static_cast<int>((o.centre_m.x() - r - ox_) / res_));
    const int x1 = std::min(w_ - 1, static_cast<int>((o.centre_m.x() + r - ox_) / res_) + 1);
    const int y0 = std::max(0, static_cast<int>((o.centre_m.y() - r - oy_) / res_));
    const int y1 = std::min(h_ - 1, static_cast<int>((o.centre_m.y() + r - oy_) / res_) + 1);
    const double c = std::cos(o.yaw_rad), s = std::sin(o.yaw_rad);
    for (int iy = y0; iy <= y1; ++iy) {
      for (int ix = x0; ix <= x1; ++ix) {
        const Eigen::Vector2d p = centre(ix, iy) - o.centre_m.head<2>();
        bool inside;
        if (o.shape == Shape::Box) {
          const double lx = c * p.x() + s * p.y(), ly = -s * p.x() + c * p.y();
          inside = std::abs(lx) <= 0.5 * o.size_m.x() && std::abs(ly) <= 0.5 * o.size_m.y();
        } else {
          inside = p.norm() <= 0.5 * o.size_m.x();
        }
        if (inside) {
          occ[index(ix, iy)] = 1;
        }
      }
    }
  }
  // Multi-source Dijkstra over 8 neighbours: distance to the nearest occupied cell.
  dist_.assign(occ.size(), std::numeric_limits<float>::infinity());
  using Item = std::pair<float, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
  for (int i = 0; i < static_cast<int>(occ.size()); ++i) {
    if (occ[i]) {
      dist_[i] = 0.f;
      q.emplace(0.f, i);
    }
  }
  while (!q.empty()) {
    const auto [d, i] = q.top();
    q.pop();
    if (d > dist_[i]) {
      continue;
    }
    const int ix = i % w_, iy = i / w_;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const int jx = ix + dx, jy = iy + dy;
        if ((dx == 0 && dy == 0) || jx < 0 || jy < 0 || jx >= w_ || jy >= h_) {
          continue;
        }
        const float nd = d + static_cast<float>(res_ * std::hypot(dx, dy));
        const int j = index(jx, jy);
        if (nd < dist_[j]) {
          dist_[j] = nd;
          q.emplace(nd, j);
        }
      }
    }
  }
}

bool GridPlanner::cellOf(const Eigen::Vector2d& p, int* ix, int* iy) const {
  *ix = static_cast<int>(std::floor((p.x() - ox_) / res_));
  *iy = static_cast<int>(std::floor((p.y() - oy_) / res_));
  return *ix >= 0 && *iy >= 0 && *ix < w_ && *iy < h_;
}

Eigen::Vector2d GridPlanner::centre(int ix, int iy) const {
  return Eigen::Vector2d(ox_ + (ix + 0.5) * res_, oy_ + (iy + 0.5) * res_);
}

double GridPlanner::clearance(const Eigen::Vector2d& p) const {
  int ix, iy;
  return cellOf(p, &ix, &iy) ? dist_[index(ix, iy)] : 0.0;
}

std::vector<Eigen::Vector2d> GridPlanner::plan(const Eigen::Vector2d& start,
                                               const Eigen::Vector2d& goal, double inflate_m,
                                               double prefer_m) const {
  int sx, sy, gx, gy;
  if (!cellOf(start, &sx, &sy) || !cellOf(goal, &gx, &gy)) {
    return {};
  }
  const double inflate =
      std::min({inflate_m, 0.95 * clearance(start) - res_, 0.95 * clearance(goal) - res_});
  if (inflate <= 0.0) {
    return {};
  }
  const int n = w_ * h_;
  std::vector<float> g(n, std::numeric_limits<float>::infinity());
  std::vector<int> parent(n, -1);
  using Item = std::pair<float, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  const int s = index(sx, sy), t = index(gx, gy);
  g[s] = 0.f;
  open.emplace(0.f, s);
  auto h = [&](int i) { return static_cast<float>(res_ * std::hypot(i % w_ - gx, i / w_ - gy)); };
  while (!open.empty()) {
    const auto [f, i] = open.top();
    open.pop();
    if (i == t) {
      break;
    }
    if (f > g[i] + h(i) + 1e-4f) {
      continue;
    }
    const int ix = i % w_, iy = i / w_;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const int jx = ix + dx, jy = iy + dy;
        if ((dx == 0 && dy == 0) || jx < 0 || jy < 0 || jx >= w_ || jy >= h_) {
          continue;
        }
        const int j = index(jx, jy);
        if (dist_[j] < inflate) {
          continue;
        }
        const double pen = std::max(0.0, (prefer_m - dist_[j]) / prefer_m);
        const float ng = g[i] + static_cast<float>(res_ * std::hypot(dx, dy) * (1.0 + 4.0 * pen));
        if (ng < g[j]) {
          g[j] = ng;
          parent[j] = i;
          open.emplace(ng + h(j), j);
        }
      }
    }
  }
  if (parent[t] < 0 && s != t) {
    return {};
  }
  std::vector<Eigen::Vector2d> cells;
  for (int i = t; i >= 0; i = parent[i]) {
    cells.push_back(centre(i % w_, i / w_));
    if (i == s) {
      break;
    }
  }
  std::reverse(cells.begin(), cells.end());
  cells.front() = start;
  cells.back() = goal;
  // Smooth (keeping the ends and the inflated free space), then resample every 0.1 m.
  for (int it = 0; it < 60; ++it) {
    for (std::size_t k = 1; k + 1 < cells.size(); ++k) {
      const Eigen::Vector2d q = cells[k] + 0.4 * (cells[k - 1] + cells[k + 1] - 2.0 * cells[k]);
      if (clearance(q) >= inflate) {
        cells[k] = q;
      }
    }
  }
  std::vector<Eigen::Vector2d> out{cells.front()};
  double carry = 0.0;
  for (std::size_t k = 1; k < cells.size(); ++k) {
    const Eigen::Vector2d a = cells[k - 1], b = cells[k];
    const double len = (b - a).norm();
    double u = 0.1 - carry;
    while (u < len) {
      out.push_back(a + (b - a) * (u / len));
      u += 0.1;
    }
    carry = len - (u - 0.1);
  }
  if ((out.back() - goal).norm() > 1e-6) {
    out.push_back(goal);
  }
  return out;
}

}  // namespace go2_control_bench
