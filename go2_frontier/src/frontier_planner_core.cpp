#include "go2_frontier/frontier_planner_core.h"
#include "go2_frontier/param_checks.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace go2_frontier {

namespace {
FeatureComputerParams withPlanner(FeatureComputerParams f, const GridPlannerParams& p) {
  f.robot_radius_m = p.robot_radius_m;
  f.occupied_threshold = p.occupied_threshold;
  return f;
}
FrontierExtractorParams withPlanner(FrontierExtractorParams e, const GridPlannerParams& p) {
  e.occupied_threshold = p.occupied_threshold;
  return e;
}
}  // namespace

FrontierPlannerCore::FrontierPlannerCore(const FrontierPlannerParams& params,
                                         std::shared_ptr<const FrontierScorer> scorer)
    : params_(params),
      scorer_(std::move(scorer)),
      planner_(params.planner),
      extractor_(withPlanner(params.extractor, params.planner)),
      features_(withPlanner(params.features, params.planner)),
      normalizer_(params.normalizer),
      selector_(params.selector) {
  if (!scorer_) {
    throw std::invalid_argument("FrontierPlannerCore: scorer is null");
  }
  requireNonNegative("footprint_free_radius_m", params.footprint_free_radius_m);
  requireIntInRange("unreachable_hold_cycles", params.unreachable_hold_cycles, 0, 1000);
}

const OccupancyGrid& FrontierPlannerCore::withFootprintCleared(const OccupancyGrid& map,
                                                               const Eigen::Vector2d& robot_m) {
  const double r = params_.footprint_free_radius_m;
  if (r <= 0.0) {
    return map;
  }
  const double res = map.resolution_m();
  const Eigen::Vector2d& o = map.origin_m();
  const int x0 = std::max(0, static_cast<int>(std::floor((robot_m.x() - r - o.x()) / res)));
  const int y0 = std::max(0, static_cast<int>(std::floor((robot_m.y() - r - o.y()) / res)));
  const int x1 =
      std::min(map.width() - 1, static_cast<int>(std::floor((robot_m.x() + r - o.x()) / res)));
  const int y1 =
      std::min(map.height() - 1, static_cast<int>(std::floor((robot_m.y() + r - o.y()) / res)));
  bool copied = false;
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      if (map.at(x, y) < 0 && (map.cellCenter(x, y) - robot_m).norm() <= r) {
        if (!copied) {
          footprint_map_ = map;
          copied = true;
        }
        footprint_map_.at(x, y) = 0;
      }
    }
  }
  return copied ? footprint_map_ : map;
}

void FrontierPlannerCore::markFreeComponent(const OccupancyGrid& map, int start_cell) {
  // 4-connected flood fill over known-free cells (no clearance test; 4- not
  // 8-connected so that a diagonal gap between two wall cells does not leak).
  if (component_.size() != static_cast<size_t>(map.size())) {
    component_.assign(map.size(), 0);
    component_stamp_ = 0;
  }
  ++component_stamp_;
  const int threshold = params_.planner.occupied_threshold;
  auto free = [&map, threshold](int c) { return map[c] >= 0 && map[c] < threshold; };
  if (start_cell < 0 || !free(start_cell)) {
    return;
  }
  const int w = map.width();
  const int h = map.height();
  std::vector<int> stack{start_cell};
  component_[start_cell] = component_stamp_;
  while (!stack.empty()) {
    const int c = stack.back();
    stack.pop_back();
    const int x = c % w;
    const int y = c / w;
    const int next[4] = {x > 0 ? c - 1 : -1, x + 1 < w ? c + 1 : -1, y > 0 ? c - w : -1,
                         y + 1 < h ? c + w : -1};
    for (int n : next) {
      if (n >= 0 && component_[n] != component_stamp_ && free(n)) {
        component_[n] = component_stamp_;
        stack.push_back(n);
      }
    }
  }
}

CycleResult FrontierPlannerCore::runCycle(const CycleInput& in) {
  CycleResult result;
  if (!in.map || in.map->empty()) {
    throw std::invalid_argument("FrontierPlannerCore::runCycle: no projected map");
  }
  const OccupancyGrid& map = withFootprintCleared(*in.map, in.robot_m);
  planner_.setMap(map);
  // The controller aborts a goal it sees inside an obstacle (lidar points at it): when this
  // map shows that too, the frontier beyond has only moved; blacklisting it would leave it
  // unexplored (hard:21 nf: 9 of 11 aborts, the east rooms never entered).
  Eigen::Vector2d aborted_m;
  if (!params_.selector.blacklist_occupied_aborts && selector_.abortToCheck(aborted_m)) {
    const int cell = map.cellIndex(aborted_m);
    if (cell >= 0 && !planner_.traversable(cell)) {
      selector_.withdrawAbort();
      result.abort_withdrawn = true;
    }
  }
  planner_.blockDiscs(in.blocked_m, in.blocked_radius_m);
  if (!planner_.computeDistancesFrom(in.robot_m)) {
    result.status = CycleResult::Status::kRobotBlocked;
    return result;  // remembered candidates stay as they were
  }
  std::vector<FrontierCluster> clusters =
      params_.incremental_extraction ? extractor_.extractIncremental(map) : extractor_.extract(map);
  result.clusters_found = static_cast<int>(clusters.size());
  std::vector<FrontierCluster> unreachable;
  const int current_goal_cell = selector_.hasGoal() ? map.cellIndex(selector_.goal_m()) : -1;
  result.unreachable_dropped =
      extractor_.assignGoals(planner_, in.robot_m, clusters, &unreachable, current_goal_cell);
  const double near_blacklist_m =
      params_.extractor.goal_search_radius_m + params_.selector.blacklist_radius_m;
  std::vector<Eigen::Vector2d> lost_m;  // frontiers that exist but are unreachable
  if (!unreachable.empty()) {
    markFreeComponent(map, planner_.startCell());
  }
  for (const FrontierCluster& u : unreachable) {
    lost_m.push_back(u.centroid_m);
    const auto& bl = selector_.blacklist();
    const bool at_blacklisted = std::any_of(bl.begin(), bl.end(), [&](const Eigen::Vector2d& b) {
      return (b - u.centroid_m).norm() <= near_blacklist_m;
    });
    // Open: joined to the robot by known-free cells, i.e. only too narrow for the
    // planner's footprint. A pocket closed in by obstacles (e.g. inside a crate
    // mapped before its faces) or seen beyond a wall is not.
    const bool joined = std::any_of(u.cells.begin(), u.cells.end(),
                                    [this](int c) { return component_[c] == component_stamp_; });
    if (!at_blacklisted && joined) {
      ++result.open_unreachable;
    }
  }

  std::vector<FrontierFeatures> features;
  features.reserve(clusters.size());
  // I depends only on map cells within sensor range of the goal: reuse last
  // cycle's value for the same goal cell when nothing changed near it.
  const int range_cells =
      static_cast<int>(std::ceil(params_.features.sensor_range_m / map.resolution_m())) + 2;
  std::unordered_map<int, double> gain_cache;
  for (const FrontierCluster& c : clusters) {
    const std::vector<int> path = planner_.treePath(c.goal_cell);
    const auto hit = gain_cache_.find(c.goal_cell);
    const bool reuse =
        params_.incremental_extraction && hit != gain_cache_.end() &&
        !extractor_.changedNear(map.cellX(c.goal_cell), map.cellY(c.goal_cell), range_cells);
    features.push_back(features_.compute(map, in.coverage, in.terrain, planner_.distanceField(),
                                         in.cues, c, path, planner_.distance_m(c.goal_cell),
                                         reuse ? &hit->second : nullptr));
    result.info_gain_reused += reuse ? 1 : 0;
    gain_cache[c.goal_cell] = features.back().info_gain_cells;
  }
  gain_cache_ = std::move(gain_cache);

  // Holds: last cycle's candidates whose frontier is still there (an unreachable
  // cluster near its centroid) but that no reachable cluster matches any more.
  const size_t reachable_count = clusters.size();
  std::vector<Remembered> held;
  if (params_.unreachable_hold_cycles > 0) {
    const double r2 = params_.selector.same_goal_radius_m * params_.selector.same_goal_radius_m;
    auto near = [r2](const std::vector<FrontierCluster>& cs, const Eigen::Vector2d& p) {
      return std::any_of(cs.begin(), cs.end(), [&](const FrontierCluster& c) {
        return (c.centroid_m - p).squaredNorm() <= r2;
      });
    };
    for (Remembered& r : remembered_) {
      if (near(clusters, r.cluster.centroid_m) || !near(unreachable, r.cluster.centroid_m)) {
        continue;  // refreshed by a reachable cluster, or gone
      }
      if (r.unreachable_cycles + 1 > params_.unreachable_hold_cycles) {
        lost_m.push_back(r.cluster.goal_m);
        continue;  // unreachable for too long
      }
      ++r.unreachable_cycles;
      // Cells back into this map's indices (its geometry may have changed).
      r.cluster.cells.clear();
      for (const Eigen::Vector2d& p : r.cells_m) {
        const int cell = map.cellIndex(p);
        if (cell >= 0) {
          r.cluster.cells.push_back(cell);
        }
      }
      r.cluster.goal_cell = map.cellIndex(r.cluster.goal_m);
      held.push_back(std::move(r));
    }
  }
  for (const Remembered& r : held) {
    clusters.push_back(r.cluster);
    features.push_back(r.features);
  }
  result.held = static_cast<int>(held.size());
  result.non_finite_features = normalizer_.normalize(features);

  ScoringContext context;
  context.candidate_count = clusters.size();
  context.resolution_m = map.resolution_m();
  context.robot_m = in.robot_m;
  std::vector<GoalCandidate> goals(clusters.size());
  result.candidates.resize(clusters.size());
  for (size_t i = 0; i < clusters.size(); ++i) {
    FrontierCandidate& cand = result.candidates[i];
    cand.cluster = std::move(clusters[i]);
    cand.features = features[i];
    cand.score = scorer_->score(cand.features, context);
    if (!std::isfinite(cand.score)) {
      ++result.non_finite_features;
      cand.score = -std::numeric_limits<double>::infinity();
    }
    if (i >= reachable_count) {
      cand.reachable = false;
      cand.unreachable_cycles = held[i - reachable_count].unreachable_cycles;
    }
    goals[i].goal_m = cand.cluster.goal_m;
    goals[i].frontier_m = cand.cluster.centroid_m;
    goals[i].score = cand.score;
    goals[i].reachable = cand.reachable;
  }
  const GoalSelection sel = selector_.select(goals, in.robot_m, in.now_s, lost_m);
  for (size_t i = 0; i < goals.size(); ++i) {
    result.candidates[i].blacklisted = goals[i].blacklisted;
    result.candidates[i].suppressed = goals[i].suppressed;
  }
  // Remember this cycle's candidates for the holds of the next one.
  remembered_.clear();
  for (size_t i = 0; i < result.candidates.size(); ++i) {
    const FrontierCandidate& c = result.candidates[i];
    Remembered r;
    r.cluster = c.cluster;
    r.cells_m.reserve(c.cluster.cells.size());
    for (int cell : c.cluster.cells) {
      r.cells_m.push_back(map.cellCenter(cell));
    }
    r.features = c.features;
    r.unreachable_cycles = c.unreachable_cycles;
    remembered_.push_back(std::move(r));
  }
  result.goal_changed = sel.changed;
  result.goal_timed_out = sel.timed_out;
  result.blacklist_cleared = sel.blacklist_cleared;
  result.switch_reason = sel.reason;
  if (sel.index < 0) {
    result.status = CycleResult::Status::kNoFrontier;
    return result;
  }
  result.selected = sel.index;
  result.status = CycleResult::Status::kGoalSelected;
  const FrontierCandidate& chosen = result.candidates[static_cast<size_t>(sel.index)];
  if (!chosen.reachable) {
    return result;  // held goal: no path this cycle, the previous plan stays in force
  }
  const std::vector<int> cells = planner_.planAStar(planner_.startCell(), chosen.cluster.goal_cell,
                                                    &result.plan_length_m, &result.plan_cost_m);
  result.plan_m.reserve(cells.size());
  for (int c : cells) {
    result.plan_m.push_back(map.cellCenter(c));
  }
  return result;
}

bool FrontierPlannerCore::planTo(const Eigen::Vector2d& robot_m, const Eigen::Vector2d& goal_m,
                                 std::vector<Eigen::Vector2d>& plan_m, double& length_m) {
  plan_m.clear();
  length_m = 0.0;
  if (!planner_.hasMap() || !planner_.computeDistancesFrom(robot_m)) {
    return false;
  }
  const int goal_cell = planner_.map().cellIndex(goal_m);
  if (goal_cell < 0) {
    return false;
  }
  const std::vector<int> cells = planner_.planAStar(planner_.startCell(), goal_cell, &length_m);
  for (int c : cells) {
    plan_m.push_back(planner_.map().cellCenter(c));
  }
  return !cells.empty();
}

}  // namespace go2_frontier
