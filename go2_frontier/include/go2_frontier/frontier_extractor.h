// Frontier extraction: known-free cells with an unknown 4-neighbour, grown into
// 8-connected clusters; clusters shorter than min_frontier_size_m are dropped and
// longer than max_frontier_length_m are split into near-equal pieces along their
// length; each cluster then gets a reachable goal cell.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "go2_frontier/frontier_cluster.h"
#include "go2_frontier/grid_planner.h"
#include "go2_frontier/occupancy_grid.h"

namespace go2_frontier {

struct FrontierExtractorParams {
  double min_frontier_size_m = 0.5;    // cluster size = cells * resolution (explore_lite)
  double max_frontier_length_m = 3.0;  // longer clusters are split
  double goal_search_radius_m = 1.0;   // goal cells searched this far from the cluster
  double min_goal_distance_m = 0.5;    // no goal this close to the robot
  int occupied_threshold = 50;
  bool outside_is_unknown = true;  // the grid's outside counts as unknown
};

class FrontierExtractor {
 public:
  // Throws std::invalid_argument naming a bad parameter.
  explicit FrontierExtractor(const FrontierExtractorParams& params);

  bool isFrontierCell(const OccupancyGrid& map, int x, int y) const;
  // Clusters in deterministic order (raster order of their first cell).
  std::vector<FrontierCluster> extract(const OccupancyGrid& map);
  // Gives each cluster the reachable goal cell (finite Dijkstra distance in
  // `planner`, at least min_goal_distance_m from the robot, reached from the
  // cluster through known-free cells within goal_search_radius_m) closest to its
  // centroid; clusters without one are removed. Returns how many were removed.
  int assignGoals(const GridPlanner& planner, const Eigen::Vector2d& robot_m,
                  std::vector<FrontierCluster>& clusters);

  const FrontierExtractorParams& params() const { return params_; }

 private:
  bool isFree(const OccupancyGrid& map, int idx) const;
  void splitCluster(const OccupancyGrid& map, const std::vector<int>& cells,
                    std::vector<FrontierCluster>& out);

  FrontierExtractorParams params_;
  std::vector<int> label_;   // per cell: stamp of the pass that visited it
  std::vector<int> geo_;     // per cell: geodesic steps inside a cluster
  std::vector<int> band_;    // per cell: split band
  std::vector<int> search_;  // per cell: stamp of the goal search
  int stamp_ = 0;
};

}  // namespace go2_frontier
