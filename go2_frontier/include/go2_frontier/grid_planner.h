// Grid path planning on the projected map inflated by the robot radius:
// one Dijkstra from the robot per cycle gives the path length D(f) to every
// candidate (and a path tree); A* gives the plan to the chosen goal.
// 8-connected, no corner cutting, step costs 1 and sqrt(2) cells, lengths in metres.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "go2_frontier/distance_field.h"
#include "go2_frontier/occupancy_grid.h"

namespace go2_frontier {

struct GridPlannerParams {
  double robot_radius_m = 0.3;         // cells closer than this to an obstacle are blocked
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
  const DistanceField& distanceField() const { return distance_field_; }
  const GridPlannerParams& params() const { return params_; }

  // Dijkstra from the robot position. False when no traversable cell lies
  // within start_search_radius_m of it (then every distance is infinite).
  bool computeDistancesFrom(const Eigen::Vector2d& robot_m);
  int startCell() const { return start_cell_; }
  // Path length [m] from the robot to the cell; +inf when unreachable.
  double distance_m(int idx) const;
  // Start cell .. idx along the Dijkstra tree; empty when unreachable.
  std::vector<int> treePath(int idx) const;

  // A* between two cells; empty when unreachable. length_m gets the path length.
  std::vector<int> planAStar(int start_idx, int goal_idx, double* length_m) const;
  // Length [m] of a cell sequence (sum of centre-to-centre steps).
  double pathLength_m(const std::vector<int>& cells) const;

 private:
  int nearestTraversable(const Eigen::Vector2d& p_m) const;

  GridPlannerParams params_;
  const OccupancyGrid* map_ = nullptr;
  DistanceField distance_field_;
  std::vector<uint8_t> traversable_;
  std::vector<double> dist_cells_;  // Dijkstra distance in cells
  std::vector<int> parent_;
  std::vector<int> buckets_[3];  // Dijkstra bucket queue
  std::vector<uint8_t> closed_;
  int start_cell_ = -1;
  double start_offset_m_ = 0.0;
};

}  // namespace go2_frontier
