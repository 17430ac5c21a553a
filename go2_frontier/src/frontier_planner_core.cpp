#include "go2_frontier/frontier_planner_core.h"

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
  if (!std::isfinite(params.footprint_free_radius_m) || params.footprint_free_radius_m < 0.0) {
    throw std::invalid_argument("footprint_free_radius_m must be finite and >= 0, got " +
                                std::to_string(params.footprint_free_radius_m));
  }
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

CycleResult FrontierPlannerCore::runCycle(const CycleInput& in) {
  CycleResult result;
  if (!in.map || in.map->empty()) {
    throw std::invalid_argument("FrontierPlannerCore::runCycle: no projected map");
  }
  const OccupancyGrid& map = withFootprintCleared(*in.map, in.robot_m);
  planner_.setMap(map);
  if (!planner_.computeDistancesFrom(in.robot_m)) {
    result.status = CycleResult::Status::kRobotBlocked;
    return result;
  }
  std::vector<FrontierCluster> clusters =
      params_.incremental_extraction ? extractor_.extractIncremental(map) : extractor_.extract(map);
  result.clusters_found = static_cast<int>(clusters.size());
  result.unreachable_dropped = extractor_.assignGoals(planner_, in.robot_m, clusters);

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
    goals[i].goal_m = cand.cluster.goal_m;
    goals[i].score = cand.score;
  }
  const GoalSelection sel = selector_.select(goals, in.robot_m, in.now_s);
  for (size_t i = 0; i < goals.size(); ++i) {
    result.candidates[i].blacklisted = goals[i].blacklisted;
  }
  result.goal_changed = sel.changed;
  result.goal_timed_out = sel.timed_out;
  if (sel.index < 0) {
    result.status = CycleResult::Status::kNoFrontier;
    return result;
  }
  result.selected = sel.index;
  result.status = CycleResult::Status::kGoalSelected;
  const std::vector<int> cells = planner_.planAStar(
      planner_.startCell(), result.candidates[static_cast<size_t>(sel.index)].cluster.goal_cell,
      &result.plan_length_m);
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
  int gx = 0;
  int gy = 0;
  if (!planner_.map().worldToCell(goal_m, gx, gy)) {
    return false;
  }
  const std::vector<int> cells =
      planner_.planAStar(planner_.startCell(), planner_.map().index(gx, gy), &length_m);
  for (int c : cells) {
    plan_m.push_back(planner_.map().cellCenter(c));
  }
  return !cells.empty();
}

}  // namespace go2_frontier
