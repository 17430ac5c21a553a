// Frontier extraction: known-free cells with an unknown 4-neighbour, grown into
// 8-connected clusters; clusters shorter than min_frontier_size_m are dropped and
// longer than max_frontier_length_m are split into near-equal pieces along their
// length; each cluster then gets a reachable goal cell.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <map>
#include <vector>

#include "go2_frontier/frontier_cluster.h"
#include "go2_frontier/grid_planner.h"
#include "go2_frontier/occupancy_grid.h"

namespace go2_frontier {

struct FrontierExtractorParams {
  double min_frontier_size_m = 0.5;    // cluster size = cells * resolution (explore_lite)
  double max_frontier_length_m = 3.0;  // longer clusters are split
  double goal_search_radius_m = 1.0;   // goal cells searched this far from the cluster
  // The search enters a free cell only when it is farther than this from every
  // occupied cell: it does not leak through a wall's one-cell holes (0 = any free cell).
  double goal_search_min_clearance_m = 0.15;
  // Of the cells the search reaches, those at least this far from every obstacle are
  // preferred as the goal (where the robot can turn in place: the controller's 0.70 x 0.36 m
  // footprint sweeps a 0.394 m radius, 0.444 m with its 0.05 m padding); the nearest cell
  // as before when the search reaches none (0 = off).
  double goal_turn_clearance_m = 0.45;
  double min_goal_distance_m = 0.5;  // no goal this close to the robot
  // The followed goal's cell stays its frontier's goal while the frontier's search reaches
  // it and it is within this of the frontier's own goal cell (0 = only that cell); below
  // the selector's same_goal_radius_m, so the goal's move when it lets go is still "the same goal".
  double goal_keep_radius_m = 0.9;
  // ... and, however far the frontier's own goal cell is, while that cell is one the followed
  // goal left within the last goal_left_memory_cycles calls (0 = off): a cell whose
  // reachability flickers (in a 0.4 m gap, 0.20 m from both sides, the lethal radius 0.18 m)
  // took the goal away and gave it back every cycle or two (hard:22 nf: 7 flip-flops in 12 s).
  int goal_left_memory_cycles = 10;
  // Remember only a cell the followed goal lost because no frontier's search reached it as a
  // reachable choice in the call before it moved (the flicker above), not every cell it left
  // (a reached goal, a centroid that moved on); a call without a goal starts afresh.
  // false: every cell it left (the rule of a0eca5b).
  bool goal_left_memory_lost_only = true;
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
  // Same result as extract(), but only re-extracts around the cells that changed
  // since the previous call (FUEL-style): frontier flags are recomputed in the
  // changed box grown by one cell, the connected components touching it are
  // dropped and regrown, all others (and their split pieces) are reused. A
  // change of geometry, or the first call, rebuilds everything.
  std::vector<FrontierCluster> extractIncremental(const OccupancyGrid& map);
  // Cells whose frontier flag was recomputed by the last extractIncremental().
  int lastUpdatedCells() const { return last_updated_cells_; }
  // Whether a cell of the last map that extractIncremental() compared with its
  // predecessor changed within radius_cells (Chebyshev) of (x, y); true after
  // a full rebuild or extract(), so callers may cache per-cell results safely.
  bool changedNear(int x, int y, int radius_cells) const;
  // Gives each cluster the reachable goal cell (finite Dijkstra distance in
  // `planner`, at least min_goal_distance_m from the robot, reached from the
  // cluster through known-free cells within goal_search_radius_m, each farther than
  // goal_search_min_clearance_m from an obstacle, the cluster's own excepted) closest to its
  // centroid, preferring cells at least goal_turn_clearance_m from every obstacle
  // when there are any; clusters without one are removed (moved to `unreachable` when
  // given, goal_cell -1). Returns how many were removed. `current_goal_cell` (the
  // goal being followed, -1 = none) is exempt from min_goal_distance_m: a robot
  // approaching its goal must be able to reach it (goal_tolerance < min distance
  // moved the goal away every time the robot came near, to another cell and back),
  // and stays the goal of the one frontier whose search still reaches it and whose own
  // goal cell is within goal_keep_radius_m of it (of several, the one whose goal is
  // nearest): centroids move as the map grows and jump when frontiers merge and split,
  // and the nearest cell moved with them A-B-A. It also stays, whatever the distance,
  // while the frontier's own goal cell is one the followed goal left in the last
  // goal_left_memory_cycles calls (the extractor remembers them across calls).
  int assignGoals(const GridPlanner& planner, const Eigen::Vector2d& robot_m,
                  std::vector<FrontierCluster>& clusters,
                  std::vector<FrontierCluster>* unreachable = nullptr, int current_goal_cell = -1);

  const FrontierExtractorParams& params() const { return params_; }

 private:
  struct Component {
    std::vector<int> cells;               // sorted
    std::vector<FrontierCluster> pieces;  // after the size filter and the split
  };
  bool isFree(const OccupancyGrid& map, int idx) const;
  void resizeBuffers(int n);
  std::vector<FrontierCluster> assemble() const;
  void splitCluster(const OccupancyGrid& map, const std::vector<int>& cells,
                    std::vector<FrontierCluster>& out);

  FrontierExtractorParams params_;
  std::vector<int> label_;   // per cell: stamp of the pass that visited it
  std::vector<int> geo_;     // per cell: geodesic steps inside a cluster
  std::vector<int> band_;    // per cell: split band
  std::vector<int> search_;  // per cell: stamp of the goal search
  int stamp_ = 0;
  // incremental state
  bool inc_valid_ = false;
  OccupancyGrid prev_map_;
  std::vector<uint8_t> flags_;  // frontier cell flags of prev_map_
  std::vector<int> comp_of_;    // component id per cell, -1 none
  std::map<int, Component> comps_;
  int next_comp_id_ = 0;
  int last_updated_cells_ = 0;
  // assignGoals(): the followed goal's last position and the positions it left, with the
  // call they were left at (metres: cell indices change when the map grows).
  int goal_calls_ = 0;
  bool have_followed_ = false;
  bool followed_lost_ = false;  // no frontier's search reached the followed cell in the last call
  Eigen::Vector2d followed_m_ = Eigen::Vector2d::Zero();
  std::vector<std::pair<Eigen::Vector2d, int>> left_goals_;
  bool last_incremental_ = false;
  std::array<int, 4> changed_box_{{0, 0, -1, -1}};  // x0, y0, x1, y1; x1 < 0: no change
};

}  // namespace go2_frontier
