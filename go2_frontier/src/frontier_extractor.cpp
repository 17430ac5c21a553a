#include "go2_frontier/frontier_extractor.h"
#include "go2_frontier/param_checks.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <limits>
#include <stdexcept>
#include <string>

namespace go2_frontier {

namespace {
constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};

// Calls f(ni) for the index ni of every in-bounds 8-neighbour of cell index c.
template <typename Grid, typename F>
void forEachNeighbour8(const Grid& map, int w, int c, F&& f) {
  for (int k = 0; k < 8; ++k) {
    const int nx = c % w + kDx[k];
    const int ny = c / w + kDy[k];
    if (map.inBounds(nx, ny)) {
      f(ny * w + nx);
    }
  }
}

}  // namespace

FrontierExtractor::FrontierExtractor(const FrontierExtractorParams& params) : params_(params) {
  requireNonNegative("min_frontier_size", params.min_frontier_size_m);
  requireNonNegative("goal_search_radius_m", params.goal_search_radius_m);
  requireNonNegative("goal_search_min_clearance_m", params.goal_search_min_clearance_m);
  requireNonNegative("goal_turn_clearance_m", params.goal_turn_clearance_m);
  requireNonNegative("min_goal_distance_m", params.min_goal_distance_m);
  requireNonNegative("goal_keep_radius_m", params.goal_keep_radius_m);
  requireIntInRange("goal_left_memory_cycles", params.goal_left_memory_cycles, 0, 1000000);
  requirePositive("max_frontier_length_m", params.max_frontier_length_m);
  requireIntInRange("occupied_threshold", params.occupied_threshold, 1, 100);
}

bool FrontierExtractor::isFree(const OccupancyGrid& map, int idx) const {
  const int8_t v = map[idx];
  return v >= 0 && v < params_.occupied_threshold;
}

bool FrontierExtractor::isFrontierCell(const OccupancyGrid& map, int x, int y) const {
  if (!map.inBounds(x, y) || !isFree(map, map.index(x, y))) {
    return false;
  }
  for (int k = 0; k < 4; ++k) {
    const int nx = x + kDx[k];
    const int ny = y + kDy[k];
    if (!map.inBounds(nx, ny)) {
      if (params_.outside_is_unknown) {
        return true;
      }
      continue;
    }
    if (map.at(nx, ny) < 0) {
      return true;
    }
  }
  return false;
}

bool FrontierExtractor::changedNear(int x, int y, int radius_cells) const {
  if (!last_incremental_) {
    return true;
  }
  const auto& b = changed_box_;
  return b[2] >= 0 && x + radius_cells >= b[0] && x - radius_cells <= b[2] &&
         y + radius_cells >= b[1] && y - radius_cells <= b[3];
}

std::vector<FrontierCluster> FrontierExtractor::extract(const OccupancyGrid& map) {
  last_incremental_ = false;
  const int n = map.size();
  resizeBuffers(n);
  // Stamps: label_ == frontier_stamp marks a frontier cell, == cluster_stamp a clustered one.
  const int frontier_stamp = ++stamp_;
  const int w = map.width();
  const int h = map.height();
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (isFrontierCell(map, x, y)) {
        label_[y * w + x] = frontier_stamp;
      }
    }
  }
  const int clustered_stamp = ++stamp_;
  std::vector<FrontierCluster> clusters;
  std::vector<int> cells;
  std::deque<int> queue;
  for (int idx = 0; idx < n; ++idx) {
    if (label_[idx] != frontier_stamp) {
      continue;
    }
    cells.clear();
    label_[idx] = clustered_stamp;
    queue.push_back(idx);
    while (!queue.empty()) {
      const int c = queue.front();
      queue.pop_front();
      cells.push_back(c);
      const int x = c % w;
      const int y = c / w;
      for (int k = 0; k < 8; ++k) {
        const int nx = x + kDx[k];
        const int ny = y + kDy[k];
        if (!map.inBounds(nx, ny)) {
          continue;
        }
        const int ni = ny * w + nx;
        if (label_[ni] == frontier_stamp) {
          label_[ni] = clustered_stamp;
          queue.push_back(ni);
        }
      }
    }
    if (cells.size() * map.resolution_m() + 1e-9 < params_.min_frontier_size_m) {
      continue;
    }
    std::sort(cells.begin(), cells.end());
    splitCluster(map, cells, clusters);
  }
  return clusters;
}

void FrontierExtractor::resizeBuffers(int n) {
  if (static_cast<int>(label_.size()) != n) {
    label_.assign(n, 0);
    geo_.assign(n, 0);
    band_.assign(n, 0);
    search_.assign(n, 0);
    stamp_ = 0;
  }
}

std::vector<FrontierCluster> FrontierExtractor::assemble() const {
  // Raster order of the components' first cells, as extract() produces them.
  std::vector<const Component*> order;
  order.reserve(comps_.size());
  for (const auto& kv : comps_) {
    order.push_back(&kv.second);
  }
  std::sort(order.begin(), order.end(), [](const Component* a, const Component* b) {
    return a->cells.front() < b->cells.front();
  });
  std::vector<FrontierCluster> out;
  for (const Component* c : order) {
    out.insert(out.end(), c->pieces.begin(), c->pieces.end());
  }
  return out;
}

std::vector<FrontierCluster> FrontierExtractor::extractIncremental(const OccupancyGrid& map) {
  const int n = map.size();
  const int w = map.width();
  const int h = map.height();
  resizeBuffers(n);
  const bool full = !inc_valid_ || !prev_map_.sameGeometry(map);
  int x0 = 0, y0 = 0, x1 = w - 1, y1 = h - 1;
  if (full) {
    flags_.assign(n, 0);
    comp_of_.assign(n, -1);
    comps_.clear();
    last_incremental_ = false;
  } else {
    x0 = w;
    y0 = h;
    x1 = -1;
    y1 = -1;
    const std::vector<int8_t>& a = prev_map_.data();
    const std::vector<int8_t>& b = map.data();
    for (int y = 0; y < h; ++y) {
      const int row = y * w;
      for (int x = 0; x < w; ++x) {
        if (a[row + x] != b[row + x]) {
          x0 = std::min(x0, x);
          x1 = std::max(x1, x);
          y0 = std::min(y0, y);
          y1 = std::max(y1, y);
        }
      }
    }
    changed_box_ = {x0, y0, x1, y1};
    last_incremental_ = true;
    if (x1 < 0) {
      last_updated_cells_ = 0;
      return assemble();
    }
  }
  prev_map_ = map;
  inc_valid_ = true;
  // Frontier flags depend on the 4-neighbours: recompute in the box grown by 1.
  const int fx0 = std::max(0, x0 - 1), fy0 = std::max(0, y0 - 1);
  const int fx1 = std::min(w - 1, x1 + 1), fy1 = std::min(h - 1, y1 + 1);
  last_updated_cells_ = (fx1 - fx0 + 1) * (fy1 - fy0 + 1);
  for (int y = fy0; y <= fy1; ++y) {
    for (int x = fx0; x <= fx1; ++x) {
      flags_[y * w + x] = isFrontierCell(map, x, y);
    }
  }
  std::vector<int> seeds;
  if (full) {
    for (int i = 0; i < n; ++i) {
      if (flags_[i]) {
        seeds.push_back(i);
      }
    }
  } else {
    // Components 8-adjacent to a recomputed cell (box grown by 2) are regrown;
    // no other component can touch a new or changed frontier cell.
    std::vector<int> affected;
    for (int y = std::max(0, y0 - 2); y <= std::min(h - 1, y1 + 2); ++y) {
      for (int x = std::max(0, x0 - 2); x <= std::min(w - 1, x1 + 2); ++x) {
        const int id = comp_of_[y * w + x];
        if (id >= 0 && std::find(affected.begin(), affected.end(), id) == affected.end()) {
          affected.push_back(id);
        }
      }
    }
    for (int id : affected) {
      for (int c : comps_[id].cells) {
        comp_of_[c] = -1;
        seeds.push_back(c);
      }
      comps_.erase(id);
    }
    for (int y = fy0; y <= fy1; ++y) {
      for (int x = fx0; x <= fx1; ++x) {
        if (flags_[y * w + x]) {
          seeds.push_back(y * w + x);
        }
      }
    }
  }
  std::deque<int> queue;
  for (int seed : seeds) {
    if (!flags_[seed] || comp_of_[seed] >= 0) {
      continue;
    }
    const int id = next_comp_id_++;
    Component comp;
    comp_of_[seed] = id;
    queue.push_back(seed);
    while (!queue.empty()) {
      const int c = queue.front();
      queue.pop_front();
      comp.cells.push_back(c);
      forEachNeighbour8(map, w, c, [&](int ni) {
        if (flags_[ni] && comp_of_[ni] < 0) {
          comp_of_[ni] = id;
          queue.push_back(ni);
        }
      });
    }
    std::sort(comp.cells.begin(), comp.cells.end());
    if (comp.cells.size() * map.resolution_m() + 1e-9 >= params_.min_frontier_size_m) {
      splitCluster(map, comp.cells, comp.pieces);
    }
    comps_.emplace(id, std::move(comp));
  }
  return assemble();
}

void FrontierExtractor::splitCluster(const OccupancyGrid& map, const std::vector<int>& cells,
                                     std::vector<FrontierCluster>& out) {
  auto emit = [&map, &out](std::vector<int> piece) {
    FrontierCluster cluster;
    cluster.centroid_m.setZero();
    for (int c : piece) {
      cluster.centroid_m += map.cellCenter(c);
    }
    cluster.centroid_m /= static_cast<double>(piece.size());
    cluster.cells = std::move(piece);
    out.push_back(std::move(cluster));
  };
  const double length_m = cells.size() * map.resolution_m();
  if (length_m <= params_.max_frontier_length_m) {
    emit(cells);
    return;
  }
  const int w = map.width();
  const int member = ++stamp_;  // band_ == member marks the cells of this cluster
  for (int c : cells) {
    band_[c] = member;
  }
  // Geodesic BFS inside the cluster; returns the farthest cell.
  auto bfs = [&](int source) {
    const int visited = ++stamp_;
    std::deque<int> queue{source};
    search_[source] = visited;
    geo_[source] = 0;
    int farthest = source;
    while (!queue.empty()) {
      const int c = queue.front();
      queue.pop_front();
      if (geo_[c] > geo_[farthest]) {
        farthest = c;
      }
      forEachNeighbour8(map, w, c, [&](int ni) {
        if (band_[ni] == member && search_[ni] != visited) {
          search_[ni] = visited;
          geo_[ni] = geo_[c] + 1;
          queue.push_back(ni);
        }
      });
    }
    return farthest;
  };
  const int end = bfs(cells.front());
  const int other_end = bfs(end);  // geo_ now holds the distance from one end
  const int max_geo = geo_[other_end];
  const int pieces = static_cast<int>(std::ceil(length_m / params_.max_frontier_length_m));
  // Band of each cell (offset so that band values never collide with stamps).
  std::vector<int> band_of(cells.size());
  for (size_t i = 0; i < cells.size(); ++i) {
    band_of[i] = std::min(pieces - 1, geo_[cells[i]] * pieces / (max_geo + 1));
  }
  // Connected components of each band are the pieces.
  const int base = ++stamp_;
  stamp_ += pieces;
  for (size_t i = 0; i < cells.size(); ++i) {
    band_[cells[i]] = base + band_of[i];
  }
  const int done = ++stamp_;
  for (size_t i = 0; i < cells.size(); ++i) {
    const int seed = cells[i];
    if (search_[seed] == done) {
      continue;
    }
    const int b = band_[seed];
    std::vector<int> piece;
    std::deque<int> queue{seed};
    search_[seed] = done;
    while (!queue.empty()) {
      const int c = queue.front();
      queue.pop_front();
      piece.push_back(c);
      forEachNeighbour8(map, w, c, [&](int ni) {
        if (band_[ni] == b && search_[ni] != done) {
          search_[ni] = done;
          queue.push_back(ni);
        }
      });
    }
    std::sort(piece.begin(), piece.end());
    emit(std::move(piece));
  }
}

int FrontierExtractor::assignGoals(const GridPlanner& planner, const Eigen::Vector2d& robot_m,
                                   std::vector<FrontierCluster>& clusters,
                                   std::vector<FrontierCluster>* unreachable,
                                   int current_goal_cell) {
  const OccupancyGrid& map = planner.map();
  resizeBuffers(map.size());
  const int w = map.width();
  const int max_steps =
      static_cast<int>(std::floor(params_.goal_search_radius_m / map.resolution_m()));
  const double min_d2 = params_.min_goal_distance_m * params_.min_goal_distance_m;
  // A free cell next to an obstacle is a wall's edge, not a way: a ray grazing a wall
  // leaves one-cell holes in it, and the search went through them to a goal on the
  // wall's other side, which came and went with the hole (medium:12 nf: 35 s between
  // two goal cells of one frontier, on either side of a wall).
  const DistanceField& clearance = planner.distanceField();
  const float min_clearance = static_cast<float>(params_.goal_search_min_clearance_m);
  // A goal is where the robot stops and then turns to its next goal: a cell from which it
  // can turn in place is preferred (hard:21 nf: a goal in a pocket between two boxes and a
  // wall, 0.45 m from each, and the robot stood there for 530 s, unable to turn or back out).
  const float turn_clearance = static_cast<float>(params_.goal_turn_clearance_m);
  const float turn_hysteresis = static_cast<float>(map.resolution_m());
  int removed = 0;
  std::vector<FrontierCluster> kept;
  kept.reserve(clusters.size());
  std::deque<int> queue;
  int keeper = -1;  // index in `kept` of the frontier that keeps the followed goal's cell
  double keeper_d2 = 0.0;
  const double keep_r2 = params_.goal_keep_radius_m * params_.goal_keep_radius_m;
  const Eigen::Vector2d current_m =
      current_goal_cell >= 0 ? map.cellCenter(current_goal_cell) : Eigen::Vector2d::Zero();
  // The cells the followed goal left in the last goal_left_memory_cycles calls.
  ++goal_calls_;
  const double cell_m = map.resolution_m();
  const bool lost_only = params_.goal_left_memory_lost_only;
  if (current_goal_cell >= 0) {
    if (have_followed_ && (current_m - followed_m_).norm() > 0.5 * cell_m &&
        (!lost_only || followed_lost_)) {
      left_goals_.emplace_back(followed_m_, goal_calls_);
    }
    followed_m_ = current_m;
    have_followed_ = true;
  } else if (lost_only) {
    have_followed_ = false;  // no goal this call: the next one is not a move away from it
  }
  bool any_reaches_current = false;
  const int memory = params_.goal_left_memory_cycles;
  left_goals_.erase(std::remove_if(left_goals_.begin(), left_goals_.end(),
                                   [&](const std::pair<Eigen::Vector2d, int>& g) {
                                     return g.second <= goal_calls_ - memory;
                                   }),
                    left_goals_.end());
  // A left cell that pulls at the goal again is remembered anew: while it keeps
  // flickering the followed goal stays (until its frontier no longer reaches it, or
  // the selector drops it: reached, aborted, no progress).
  auto wasLeft = [&](const Eigen::Vector2d& p) {
    bool left = false;
    for (std::pair<Eigen::Vector2d, int>& g : left_goals_) {
      if ((g.first - p).norm() <= 1.5 * cell_m) {
        g.second = goal_calls_;
        left = true;
      }
    }
    return left;
  };
  for (FrontierCluster& cluster : clusters) {
    const int visited = ++stamp_;
    queue.clear();
    for (int c : cluster.cells) {
      search_[c] = visited;
      geo_[c] = 0;
      queue.push_back(c);
    }
    int best = -1, best_turn = -1;
    double best_d2 = std::numeric_limits<double>::infinity(), best_turn_d2 = best_d2;
    bool reaches_current = false;  // the followed goal's cell is a reachable choice here
    while (!queue.empty()) {
      const int c = queue.front();
      queue.pop_front();
      const Eigen::Vector2d p = map.cellCenter(c);
      if (std::isfinite(planner.distance_m(c)) &&
          (c == current_goal_cell || (p - robot_m).squaredNorm() >= min_d2)) {
        const double d2 = (p - cluster.centroid_m).squaredNorm();
        reaches_current = reaches_current || c == current_goal_cell;
        if (d2 < best_d2 || (d2 == best_d2 && c < best)) {
          best_d2 = d2;
          best = c;
        }
        // The followed goal's cell keeps its place with one cell less: a wall's face
        // voxel at a cell boundary moved its clearance across the threshold and back, and
        // the goal between it and the nearest cell 1.9 m away (hard:21 ra: 28 flip-flops).
        const float need =
            c == current_goal_cell ? turn_clearance - turn_hysteresis : turn_clearance;
        if (turn_clearance > 0.0f && clearance.distance_m(c) >= need &&
            (d2 < best_turn_d2 || (d2 == best_turn_d2 && c < best_turn))) {
          best_turn_d2 = d2;
          best_turn = c;
        }
      }
      if (geo_[c] >= max_steps) {
        continue;
      }
      forEachNeighbour8(map, w, c, [&](int ni) {
        if (search_[ni] != visited && isFree(map, ni) &&
            !(clearance.distance_m(ni) <= min_clearance)) {
          search_[ni] = visited;
          geo_[ni] = geo_[c] + 1;
          queue.push_back(ni);
        }
      });
    }
    if (best_turn >= 0) {
      best = best_turn;
    }
    if (best < 0) {
      ++removed;
      if (unreachable) {
        unreachable->push_back(std::move(cluster));
      }
      continue;
    }
    cluster.goal_cell = best;
    cluster.goal_m = map.cellCenter(best);
    any_reaches_current = any_reaches_current || reaches_current;
    if (reaches_current) {
      // The search from this frontier reached the followed goal's cell: it still serves
      // this frontier. Among such frontiers, the one whose own goal is nearest to it.
      const double d2 = (current_m - cluster.goal_m).squaredNorm();
      const bool near = d2 <= keep_r2 + 1e-9 || wasLeft(cluster.goal_m);
      if (near && (keeper < 0 || d2 < keeper_d2)) {
        keeper = static_cast<int>(kept.size());
        keeper_d2 = d2;
      }
    }
    kept.push_back(std::move(cluster));
  }
  // The followed goal's cell stays that frontier's goal while the frontier's search still
  // reaches it (within goal_search_radius_m of its cells) and it is within
  // goal_keep_radius_m of the frontier's own goal cell: a frontier's centroid moves as the
  // map grows, and jumps when two frontiers merge and split again (a frontier near
  // max_frontier_length_m: 16 + 15 cells, then 29, then 13 + 15), and its nearest cell
  // went with it 0.6-0.9 m back and forth (hard:21 nf, 5 flip-flops in 10 s). Until
  // 2026-12-24 it was kept only while at most a cell farther from the centroid. It also
  // stays while the frontier's own goal is a cell it left a few cycles ago: that cell's
  // reachability flickers (hard:22 nf, a goal 0.20 m from a box and a wall: 7 flip-flops).
  followed_lost_ = current_goal_cell >= 0 && !any_reaches_current;
  if (keeper >= 0) {
    FrontierCluster& k = kept[static_cast<size_t>(keeper)];
    k.goal_cell = current_goal_cell;
    k.goal_m = current_m;
  }
  clusters = std::move(kept);
  return removed;
}

}  // namespace go2_frontier
