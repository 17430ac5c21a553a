#include "go2_frontier/grid_planner.h"
#include "go2_frontier/param_checks.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <stdexcept>
#include <string>
#include <utility>

namespace go2_frontier {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kSqrt2 = 1.4142135623730951;
constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};

using QueueItem = std::pair<double, int>;
using MinQueue = std::priority_queue<QueueItem, std::vector<QueueItem>, std::greater<QueueItem>>;
}  // namespace

GridPlanner::GridPlanner(const GridPlannerParams& params) : params_(params) {
  requireNonNegative("robot_radius_m", params.robot_radius_m);
  requireNonNegative("circumscribed_radius_m", params.circumscribed_radius_m);
  requireNonNegative("inflation_radius_m", params.inflation_radius_m);
  if (params.circumscribed_radius_m < params.robot_radius_m) {
    throw std::invalid_argument("circumscribed_radius_m must be >= robot_radius_m (" +
                                std::to_string(params.robot_radius_m) + "), got " +
                                std::to_string(params.circumscribed_radius_m));
  }
  if (params.inflation_radius_m < params.circumscribed_radius_m) {
    throw std::invalid_argument("inflation_radius_m must be >= circumscribed_radius_m (" +
                                std::to_string(params.circumscribed_radius_m) + "), got " +
                                std::to_string(params.inflation_radius_m));
  }
  requireInRange("inflation_cost_weight", params.inflation_cost_weight, 0.0, 100.0);
  requireInRange("path_inflation_cost_weight", params.path_inflation_cost_weight, 0.0, 100.0);
  requireIntInRange("occupied_threshold", params.occupied_threshold, 1, 100);
  requireNonNegative("start_search_radius_m", params.start_search_radius_m);
  // Dial's buckets are one cell of cost wide (the cheapest step); the dearest
  // step costs sqrt(2) * (1 + weight) cells, so this many buckets cycle.
  buckets_.resize(static_cast<size_t>(std::floor(kSqrt2 * (1.0 + params.inflation_cost_weight))) +
                  2);
}

double GridPlanner::penalty(double clearance_m) const {
  const double ins = params_.robot_radius_m;
  const double circ = params_.circumscribed_radius_m;
  const double infl = params_.inflation_radius_m;
  if (clearance_m <= ins) {
    return 1.0;
  }
  if (clearance_m <= circ) {
    return 1.0 - 0.5 * (clearance_m - ins) / (circ - ins);
  }
  if (clearance_m < infl) {
    const double t = 1.0 - (clearance_m - circ) / (infl - circ);
    return 0.5 * t * t;
  }
  return 0.0;
}

void GridPlanner::setMap(const OccupancyGrid& map) {
  map_ = &map;
  distance_field_.compute(map, params_.occupied_threshold);
  traversable_.assign(map.size(), 0);
  factor_.assign(map.size(), 0.0f);
  path_factor_.assign(map.size(), 0.0f);
  const float radius = static_cast<float>(params_.robot_radius_m);
  const double weight = params_.inflation_cost_weight;
  for (int i = 0; i < map.size(); ++i) {
    const int8_t v = map[i];
    const bool free = v >= 0 && v < params_.occupied_threshold;
    const bool unknown_ok = params_.allow_unknown && v < 0;
    // Strictly greater: a cell at exactly robot_radius from an obstacle would touch it.
    const float d = distance_field_.distance_m(i);
    traversable_[i] = (free || unknown_ok) && d > radius;
    if (d < params_.inflation_radius_m) {
      const double p = penalty(d);
      factor_[i] = static_cast<float>(weight * p);
      path_factor_[i] = static_cast<float>(params_.path_inflation_cost_weight * p);
    }
  }
  // The outermost ring is never traversable, so the searches need no bounds checks.
  const int w = map.width();
  const int h = map.height();
  for (int x = 0; x < w; ++x) {
    traversable_[x] = 0;
    traversable_[(h - 1) * w + x] = 0;
  }
  for (int y = 0; y < h; ++y) {
    traversable_[y * w] = 0;
    traversable_[y * w + w - 1] = 0;
  }
  dist_cells_.assign(map.size(), kInf);
  cost_cells_.assign(map.size(), kInf);
  parent_.assign(map.size(), -1);
  start_cell_ = -1;
}

void GridPlanner::blockDiscs(const std::vector<Eigen::Vector2d>& centres_m, double radius_m) {
  if (!map_ || !(radius_m > 0.0)) {
    return;
  }
  const double res = map_->resolution_m();
  const int r = static_cast<int>(std::ceil(radius_m / res));
  for (const Eigen::Vector2d& c : centres_m) {
    if (!c.allFinite()) {
      continue;
    }
    // A centre off the map can still block its edge.
    const int cx = static_cast<int>(std::floor((c.x() - map_->origin_m().x()) / res));
    const int cy = static_cast<int>(std::floor((c.y() - map_->origin_m().y()) / res));
    for (int y = std::max(0, cy - r); y <= std::min(map_->height() - 1, cy + r); ++y) {
      for (int x = std::max(0, cx - r); x <= std::min(map_->width() - 1, cx + r); ++x) {
        if ((map_->cellCenter(x, y) - c).norm() <= radius_m) {
          traversable_[map_->index(x, y)] = 0;
        }
      }
    }
  }
}

int GridPlanner::nearestTraversable(const Eigen::Vector2d& p_m) const {
  int x0 = 0;
  int y0 = 0;
  if (!map_->worldToCell(p_m, x0, y0)) {
    return -1;
  }
  if (traversable(map_->index(x0, y0))) {
    return map_->index(x0, y0);
  }
  const int r = static_cast<int>(std::ceil(params_.start_search_radius_m / map_->resolution_m()));
  int best = -1;
  double best_d2 = kInf;
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      const int x = x0 + dx;
      const int y = y0 + dy;
      if (!map_->inBounds(x, y) || !traversable(map_->index(x, y))) {
        continue;
      }
      const double d2 = (map_->cellCenter(x, y) - p_m).squaredNorm();
      if (d2 < best_d2 && d2 <= params_.start_search_radius_m * params_.start_search_radius_m) {
        best_d2 = d2;
        best = map_->index(x, y);
      }
    }
  }
  return best;
}

bool GridPlanner::computeDistancesFrom(const Eigen::Vector2d& robot_m) {
  std::fill(dist_cells_.begin(), dist_cells_.end(), kInf);
  std::fill(cost_cells_.begin(), cost_cells_.end(), kInf);
  std::fill(parent_.begin(), parent_.end(), -1);
  start_cell_ = map_ ? nearestTraversable(robot_m) : -1;
  if (start_cell_ < 0) {
    return false;
  }
  start_offset_m_ = (map_->cellCenter(start_cell_) - robot_m).norm();
  const int w = map_->width();
  // Traversable cells are never on the border, so idx + offset stays in the grid.
  const int offset[8] = {1, -1, w, -w, w + 1, -w + 1, w - 1, -w - 1};
  // Exact Dijkstra over the cost with a bucket queue (Dial): buckets one cell
  // of cost wide, which is the cheapest step, so no cell can improve another of
  // its own bucket and each bucket is final when reached.
  for (auto& b : buckets_) {
    b.clear();
  }
  const size_t nb = buckets_.size();
  size_t pending = 1;
  closed_.assign(map_->size(), 0);
  dist_cells_[start_cell_] = 0.0;
  cost_cells_[start_cell_] = 0.0;
  buckets_[0].push_back(start_cell_);
  for (size_t k = 0; pending > 0; ++k) {
    std::vector<int>& bucket = buckets_[k % nb];
    pending -= bucket.size();
    for (size_t i = 0; i < bucket.size(); ++i) {  // relaxations never target this bucket
      const int idx = bucket[i];
      if (closed_[idx]) {
        continue;
      }
      closed_[idx] = 1;
      const double c = cost_cells_[idx];
      const double d = dist_cells_[idx];
      const double f = factor_[idx];
      for (int n = 0; n < 8; ++n) {
        const int nidx = idx + offset[n];
        if (!traversable_[nidx] || closed_[nidx]) {
          continue;
        }
        // no corner cutting: both orthogonal neighbours of a diagonal step are free
        if (n >= 4 && (!traversable_[idx + kDx[n]] || !traversable_[idx + kDy[n] * w])) {
          continue;
        }
        const double step = n >= 4 ? kSqrt2 : 1.0;
        const double nc = c + step * (1.0 + 0.5 * (f + factor_[nidx]));
        if (nc < cost_cells_[nidx]) {
          cost_cells_[nidx] = nc;
          dist_cells_[nidx] = d + step;
          parent_[nidx] = idx;
          buckets_[static_cast<size_t>(nc) % nb].push_back(nidx);
          ++pending;
        }
      }
    }
    bucket.clear();
  }
  return true;
}

double GridPlanner::distance_m(int idx) const {
  if (idx < 0 || idx >= static_cast<int>(dist_cells_.size()) || !std::isfinite(dist_cells_[idx])) {
    return kInf;
  }
  return dist_cells_[idx] * map_->resolution_m() + start_offset_m_;
}

double GridPlanner::cost_m(int idx) const {
  if (idx < 0 || idx >= static_cast<int>(cost_cells_.size()) || !std::isfinite(cost_cells_[idx])) {
    return kInf;
  }
  return cost_cells_[idx] * map_->resolution_m() + start_offset_m_;
}

std::vector<int> GridPlanner::treePath(int idx) const {
  std::vector<int> path;
  if (!std::isfinite(distance_m(idx))) {
    return path;
  }
  for (int c = idx; c >= 0; c = parent_[c]) {
    path.push_back(c);
  }
  std::reverse(path.begin(), path.end());
  return path;
}

std::vector<int> GridPlanner::planAStar(int start_idx, int goal_idx, double* length_m,
                                        double* cost_m) const {
  std::vector<int> path;
  if (length_m) {
    *length_m = kInf;
  }
  if (cost_m) {
    *cost_m = kInf;
  }
  if (!map_ || start_idx < 0 || goal_idx < 0 || start_idx >= map_->size() ||
      goal_idx >= map_->size() || !traversable(start_idx) || !traversable(goal_idx)) {
    return path;
  }
  const int w = map_->width();
  const int gx = goal_idx % w;
  const int gy = goal_idx / w;
  auto heuristic = [gx, gy, w](int idx) {  // octile distance in cells
    const double dx = std::abs(idx % w - gx);
    const double dy = std::abs(idx / w - gy);
    return std::max(dx, dy) + (kSqrt2 - 1.0) * std::min(dx, dy);
  };
  std::vector<double> g(map_->size(), kInf);
  std::vector<double> len(map_->size(), kInf);
  std::vector<int> parent(map_->size(), -1);
  std::vector<uint8_t> closed(map_->size(), 0);
  MinQueue open;
  g[start_idx] = 0.0;
  len[start_idx] = 0.0;
  open.emplace(heuristic(start_idx), start_idx);
  while (!open.empty()) {
    const int idx = open.top().second;
    open.pop();
    if (closed[idx]) {
      continue;
    }
    closed[idx] = 1;
    if (idx == goal_idx) {
      break;
    }
    const int x = idx % w;
    const int y = idx / w;
    for (int k = 0; k < 8; ++k) {
      const int nx = x + kDx[k];
      const int ny = y + kDy[k];
      if (!map_->inBounds(nx, ny)) {
        continue;
      }
      const int nidx = ny * w + nx;
      if (!traversable_[nidx] || closed[nidx]) {
        continue;
      }
      if (k >= 4 && (!traversable_[y * w + nx] || !traversable_[ny * w + x])) {
        continue;
      }
      const double step = k >= 4 ? kSqrt2 : 1.0;
      const double ng = g[idx] + step * (1.0 + 0.5 * (path_factor_[idx] + path_factor_[nidx]));
      if (ng < g[nidx]) {
        g[nidx] = ng;
        len[nidx] = len[idx] + step;
        parent[nidx] = idx;
        open.emplace(ng + heuristic(nidx), nidx);
      }
    }
  }
  if (!std::isfinite(g[goal_idx])) {
    return path;
  }
  for (int c = goal_idx; c >= 0; c = parent[c]) {
    path.push_back(c);
  }
  std::reverse(path.begin(), path.end());
  if (length_m) {
    *length_m = len[goal_idx] * map_->resolution_m();
  }
  if (cost_m) {
    *cost_m = g[goal_idx] * map_->resolution_m();
  }
  return path;
}

double GridPlanner::pathLength_m(const std::vector<int>& cells) const {
  double len = 0.0;
  for (size_t i = 1; i < cells.size(); ++i) {
    len += (map_->cellCenter(cells[i]) - map_->cellCenter(cells[i - 1])).norm();
  }
  return len;
}

}  // namespace go2_frontier
