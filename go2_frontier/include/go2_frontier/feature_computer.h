// Features of one frontier candidate from the projected, coverage and terrain
// grids and the victim cues: I (ray casting), O, R, T/U (along the path), D.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "go2_frontier/distance_field.h"
#include "go2_frontier/frontier_cluster.h"
#include "go2_frontier/frontier_features.h"
#include "go2_frontier/occupancy_grid.h"
#include "go2_frontier/victim_cue_point.h"

namespace go2_frontier {

struct FeatureComputerParams {
  double sensor_range_m = 4.0;              // I: ray length from the goal
  int ray_count = 0;                        // I: rays per goal; 0 = ceil(2 pi range / resolution)
  double observation_radius_m = 3.0;        // O: disk around the goal
  double sigma_r_m = 2.0;                   // R: cue kernel width
  double clearance_margin_m = 0.3;          // T: clearance below robot_radius + margin is penalised
  double clearance_weight = 0.5;            // T: weight of the clearance term
  double unknown_terrain_difficulty = 0.5;  // T: difficulty assumed where terrain is unknown [0, 1]
  double robot_radius_m = 0.3;
  int occupied_threshold = 50;
};

// Terrain terms of one path.
struct TerrainCost {
  double penalty = 0.0;  // T
  double max_difficulty = 0.0;
  double uncertainty = 0.0;  // U
};

class FeatureComputer {
 public:
  // Throws std::invalid_argument naming a bad parameter.
  explicit FeatureComputer(const FeatureComputerParams& params);

  // I: distinct unknown cells hit by ray_count rays of sensor_range_m from the
  // goal; rays stop after an occupied cell; outside the grid counts as unknown,
  // weighted by the ray's sector width (area estimate in cells).
  double informationGain(const OccupancyGrid& map, const Eigen::Vector2d& goal_m);
  // O: sum over coverage cells within observation_radius_m of value/100 * cell area [m^2].
  double observationDeficit(const OccupancyGrid& coverage, const Eigen::Vector2d& goal_m) const;
  // R: sum_v s_v exp(-|p - p_v|^2 / (2 sigma_R^2)).
  double rescueRelevance(const std::vector<VictimCuePoint>& cues, const Eigen::Vector2d& p_m) const;
  // T, max difficulty and U along a cell path of the projected map; terrain may be null.
  TerrainCost terrainCost(const OccupancyGrid& map, const OccupancyGrid* terrain,
                          const DistanceField& clearance, const std::vector<int>& path) const;

  // Every raw feature of one candidate (coverage/terrain may be null: O = 0,
  // terrain difficulty 0 and U = 0). travel_cost_m is set to `path_length_m`.
  // A non-null `info_gain_cells` is used as I instead of ray casting (cache).
  FrontierFeatures compute(const OccupancyGrid& map, const OccupancyGrid* coverage,
                           const OccupancyGrid* terrain, const DistanceField& clearance,
                           const std::vector<VictimCuePoint>& cues, const FrontierCluster& cluster,
                           const std::vector<int>& path, double path_length_m,
                           const double* info_gain_cells = nullptr);

  const FeatureComputerParams& params() const { return params_; }

 private:
  FeatureComputerParams params_;
  std::vector<int> seen_;
  int stamp_ = 0;
};

}  // namespace go2_frontier
