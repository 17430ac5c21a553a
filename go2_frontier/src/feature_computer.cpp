#include "go2_frontier/feature_computer.h"
#include "go2_frontier/param_checks.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace go2_frontier {

namespace {
constexpr double kTwoPi = 6.283185307179586;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Integral of min(1, r / r1) dr over [a, b] (sector width in cells along a ray).
double sectorCells(double a, double b, double r1) {
  auto primitive = [r1](double r) { return r <= r1 ? 0.5 * r * r / r1 : r - 0.5 * r1; };
  return b > a ? primitive(b) - primitive(a) : 0.0;
}
}  // namespace

FeatureComputer::FeatureComputer(const FeatureComputerParams& params) : params_(params) {
  requirePositive("sensor_range_m", params.sensor_range_m);
  requireIntInRange("ray_count", params.ray_count, 0, 100000, " (0 = automatic)");
  requireNonNegative("observation_radius_m", params.observation_radius_m);
  requirePositive("sigma_r_m", params.sigma_r_m);
  requireNonNegative("clearance_margin_m", params.clearance_margin_m);
  requireNonNegative("clearance_weight", params.clearance_weight);
  requireNonNegative("robot_radius_m", params.robot_radius_m);
  requireInRange("unknown_terrain_difficulty", params.unknown_terrain_difficulty, 0.0, 1.0);
  requireIntInRange("occupied_threshold", params.occupied_threshold, 1, 100);
}

double FeatureComputer::informationGain(const OccupancyGrid& map, const Eigen::Vector2d& goal_m) {
  if (static_cast<int>(seen_.size()) != map.size()) {
    seen_.assign(map.size(), 0);
    stamp_ = 0;
  }
  const int stamp = ++stamp_;
  const double res = map.resolution_m();
  const double range = params_.sensor_range_m;
  const int rays = params_.ray_count > 0
                       ? params_.ray_count
                       : std::max(8, static_cast<int>(std::ceil(kTwoPi * range / res)));
  const double r1 = rays * res / kTwoPi;  // radius at which a ray's sector is one cell wide
  int x0 = 0;
  int y0 = 0;
  if (!map.worldToCell(goal_m, x0, y0)) {
    return 0.0;
  }
  const Eigen::Vector2d& o = map.origin_m();
  double unknown_cells = 0.0;
  double outside_cells = 0.0;
  for (int k = 0; k < rays; ++k) {
    const double theta = kTwoPi * k / rays;
    const double dx = std::cos(theta);
    const double dy = std::sin(theta);
    int cx = x0;
    int cy = y0;
    const int step_x = dx >= 0.0 ? 1 : -1;
    const int step_y = dy >= 0.0 ? 1 : -1;
    double t_max_x = kInf;
    double t_max_y = kInf;
    double t_delta_x = kInf;
    double t_delta_y = kInf;
    if (std::abs(dx) > 1e-12) {
      t_max_x = ((cx + (step_x > 0 ? 1 : 0)) * res + o.x() - goal_m.x()) / dx;
      t_delta_x = res / std::abs(dx);
    }
    if (std::abs(dy) > 1e-12) {
      t_max_y = ((cy + (step_y > 0 ? 1 : 0)) * res + o.y() - goal_m.y()) / dy;
      t_delta_y = res / std::abs(dy);
    }
    double t = 0.0;
    while (t <= range) {
      if (!map.inBounds(cx, cy)) {
        outside_cells += sectorCells(t, range, r1) / res;
        break;
      }
      const int idx = map.index(cx, cy);
      const int8_t v = map[idx];
      if (v < 0) {
        if (seen_[idx] != stamp) {
          seen_[idx] = stamp;
          unknown_cells += 1.0;
        }
      } else if (v >= params_.occupied_threshold) {
        break;
      }
      if (t_max_x < t_max_y) {
        t = t_max_x;
        t_max_x += t_delta_x;
        cx += step_x;
      } else {
        t = t_max_y;
        t_max_y += t_delta_y;
        cy += step_y;
      }
    }
  }
  return unknown_cells + outside_cells;
}

double FeatureComputer::observationDeficit(const OccupancyGrid& coverage,
                                           const Eigen::Vector2d& goal_m) const {
  if (coverage.empty()) {
    return 0.0;
  }
  const double res = coverage.resolution_m();
  const double r = params_.observation_radius_m;
  const Eigen::Vector2d& o = coverage.origin_m();
  const int x_min = std::max(0, static_cast<int>(std::floor((goal_m.x() - r - o.x()) / res)));
  const int y_min = std::max(0, static_cast<int>(std::floor((goal_m.y() - r - o.y()) / res)));
  const int x_max =
      std::min(coverage.width() - 1, static_cast<int>(std::floor((goal_m.x() + r - o.x()) / res)));
  const int y_max =
      std::min(coverage.height() - 1, static_cast<int>(std::floor((goal_m.y() + r - o.y()) / res)));
  double deficit = 0.0;
  for (int y = y_min; y <= y_max; ++y) {
    for (int x = x_min; x <= x_max; ++x) {
      const int8_t v = coverage.at(x, y);
      if (v > 0 && (coverage.cellCenter(x, y) - goal_m).squaredNorm() <= r * r) {
        deficit += std::min<int>(v, 100) / 100.0;
      }
    }
  }
  return deficit * res * res;
}

double FeatureComputer::rescueRelevance(const std::vector<VictimCuePoint>& cues,
                                        const Eigen::Vector2d& p_m) const {
  const double two_sigma2 = 2.0 * params_.sigma_r_m * params_.sigma_r_m;
  double r = 0.0;
  for (const VictimCuePoint& cue : cues) {
    if (!cue.position_m.allFinite() || !std::isfinite(cue.confidence)) {
      continue;
    }
    const double s = std::clamp(cue.confidence, 0.0, 1.0);
    r += s * std::exp(-(p_m - cue.position_m).squaredNorm() / two_sigma2);
  }
  return r;
}

TerrainCost FeatureComputer::terrainCost(const OccupancyGrid& map, const OccupancyGrid* terrain,
                                         const DistanceField& clearance,
                                         const std::vector<int>& path) const {
  TerrainCost cost;
  if (path.empty()) {
    return cost;
  }
  const bool same = terrain && terrain->sameGeometry(map);
  double weighted = 0.0;
  double length = 0.0;
  double unknown_length = 0.0;
  auto cellCost = [&](int idx, double ds) {
    double difficulty = 0.0;
    if (terrain) {
      const int8_t v = same ? (*terrain)[idx] : terrain->valueAtWorld(map.cellCenter(idx));
      if (v < 0) {
        difficulty = params_.unknown_terrain_difficulty;
        unknown_length += ds;
      } else {
        difficulty = std::min<int>(v, 100) / 100.0;
        cost.max_difficulty = std::max(cost.max_difficulty, difficulty);
      }
    }
    double clearance_term = 0.0;
    if (params_.clearance_margin_m > 0.0) {
      const double slack = clearance.distance_m(idx) - params_.robot_radius_m;
      clearance_term =
          params_.clearance_weight * std::clamp(1.0 - slack / params_.clearance_margin_m, 0.0, 1.0);
    }
    weighted += (difficulty + clearance_term) * ds;
    length += ds;
  };
  if (path.size() == 1) {
    cellCost(path.front(), 1.0);
  } else {
    for (size_t i = 1; i < path.size(); ++i) {
      cellCost(path[i], (map.cellCenter(path[i]) - map.cellCenter(path[i - 1])).norm());
    }
  }
  cost.penalty = weighted / length;
  cost.uncertainty = unknown_length / length;
  return cost;
}

FrontierFeatures FeatureComputer::compute(const OccupancyGrid& map, const OccupancyGrid* coverage,
                                          const OccupancyGrid* terrain,
                                          const DistanceField& clearance,
                                          const std::vector<VictimCuePoint>& cues,
                                          const FrontierCluster& cluster,
                                          const std::vector<int>& path, double path_length_m,
                                          const double* info_gain_cells) {
  FrontierFeatures f;
  f.info_gain_cells = info_gain_cells ? *info_gain_cells : informationGain(map, cluster.goal_m);
  f.observation_deficit_m2 = coverage ? observationDeficit(*coverage, cluster.goal_m) : 0.0;
  f.rescue_relevance = rescueRelevance(cues, cluster.goal_m);
  const TerrainCost t = terrainCost(map, terrain, clearance, path);
  f.terrain_penalty = t.penalty;
  f.terrain_max = t.max_difficulty;
  f.terrain_uncertainty = t.uncertainty;
  f.travel_cost_m = path_length_m;
  return f;
}

}  // namespace go2_frontier
