// Grid path planning on a footprint-aware cost grid (costmap_2d's inscribed /
// circumscribed / inflation scheme, our own code): cells within
// robot_radius_m (the inscribed radius: half the Go2's width plus a margin) of
// an obstacle are lethal; beyond it a step costs its length times
// 1 + inflation_cost_weight * penalty(clearance), the penalty falling linearly
// from 1 at the inscribed radius to 0.5 at circumscribed_radius_m and then
// quadratically to 0 at inflation_radius_m. So a narrow gap is passable but
// dear. One Dijkstra from the robot per cycle orders cells by that cost and
// reports D(f) as the *length* [m] of the cheapest path (and a path tree); A*
// (octile heuristic, admissible since every multiplier is >= 1) gives the plan to
// the chosen goal, with its own weight path_inflation_cost_weight (a plan that keeps
// off obstacles where there is room; D keeps the stable weight). 8-connected, no
// corner cutting.
// inflation_cost_weight 0 is the old binary planner (cost = length).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "go2_frontier/distance_field.h"
#include "go2_frontier/occupancy_grid.h"

namespace go2_frontier {

struct GridPlannerParams {
  // Inscribed (lethal) radius: a cell is traversable only when its clearance
  // (distance from its centre to the nearest occupied cell's centre) is > this.
  // Go2: feet about 0.33 m apart outside to outside -> 0.165 + 0.015 margin.
  double robot_radius_m = 0.18;
  double circumscribed_radius_m = 0.34;  // Go2 ~0.60 x 0.33 m with legs: sqrt(0.3^2 + 0.165^2)
  double inflation_radius_m = 0.6;       // no extra cost at or beyond this clearance
  // Extra cost factor at the lethal edge (0 = binary). It bounds the detour
  // bought to avoid a narrow stretch; larger values let the cheapest route (and
  // its length D) switch between alternatives on small map changes (docs/frontier.md).
  double inflation_cost_weight = 1.0;
  // The same for the A* plan to the chosen goal (what the controller follows): a path
  // that keeps off obstacles where there is room, while D (the score's travel cost) keeps
  // the weight above. 1 = the plan is the cheapest path of the scoring.
  double path_inflation_cost_weight = 3.0;
  int occupied_threshold = 50;         // map value >= this is an obstacle
  bool allow_unknown = false;          // plan through unknown cells
  double start_search_radius_m = 1.0;  // robot inside inflation: start from the nearest free cell
};

class GridPlanner {
 public:
  // Throws std::invalid_argument naming a bad parameter.
  explicit GridPlanner(const GridPlannerParams& params);

  // Rebuilds the distance field and the traversability mask.
  // The map must outlive the planner's use of it (it is not copied).
  void setMap(const OccupancyGrid& map);
  bool hasMap() const { return map_ != nullptr; }
  const OccupancyGrid& map() const { return *map_; }
  bool traversable(int idx) const { return traversable_[idx] != 0; }
  // Step cost multiplier of a cell (>= 1; 1 beyond inflation_radius_m).
  double costFactor(int idx) const { return 1.0 + factor_[idx]; }
  const DistanceField& distanceField() const { return distance_field_; }
  const GridPlannerParams& params() const { return params_; }
  // After setMap: cells within radius_m of each centre are not traversable (places the
  // robot got stuck at although the map shows them free). Call again after each setMap.
  void blockDiscs(const std::vector<Eigen::Vector2d>& centres_m, double radius_m);

  // Dijkstra from the robot position. False when no traversable cell lies
  // within start_search_radius_m of it (then every distance is infinite).
  bool computeDistancesFrom(const Eigen::Vector2d& robot_m);
  int startCell() const { return start_cell_; }
  // Length [m] of the cheapest path from the robot to the cell; +inf when unreachable.
  double distance_m(int idx) const;
  // Its cost [m-equivalents: length weighted by the cost factors]; +inf when unreachable.
  double cost_m(int idx) const;
  // Start cell .. idx along the Dijkstra tree; empty when unreachable.
  std::vector<int> treePath(int idx) const;

  // A* between two cells over the cost with path_inflation_cost_weight; empty when
  // unreachable. length_m gets the path length [m], cost_m (optional) its cost.
  std::vector<int> planAStar(int start_idx, int goal_idx, double* length_m,
                             double* cost_m = nullptr) const;
  // Length [m] of a cell sequence (sum of centre-to-centre steps).
  double pathLength_m(const std::vector<int>& cells) const;

 private:
  int nearestTraversable(const Eigen::Vector2d& p_m) const;
  double penalty(double clearance_m) const;  // in [0, 1]

  GridPlannerParams params_;
  const OccupancyGrid* map_ = nullptr;
  DistanceField distance_field_;
  std::vector<uint8_t> traversable_;
  std::vector<float> factor_;       // cost factor - 1 per cell
  std::vector<float> path_factor_;  // the same with path_inflation_cost_weight (A*)
  std::vector<double> cost_cells_;  // Dijkstra cost in cells
  std::vector<double> dist_cells_;  // length in cells of the cheapest path
  std::vector<int> parent_;
  std::vector<std::vector<int>> buckets_;  // Dijkstra bucket queue (Dial), cyclic
  std::vector<uint8_t> closed_;
  int start_cell_ = -1;
  double start_offset_m_ = 0.0;
};

}  // namespace go2_frontier
