// Raw and normalised features of one frontier candidate (formulas and units in
// go2_frontier/README.md).
#pragma once

namespace go2_frontier {

struct FrontierFeatures {
  // raw
  double info_gain_cells = 0.0;         // I: expected unknown cells visible from the goal
  double observation_deficit_m2 = 0.0;  // O: camera-unseen known area around the goal [m^2]
  double rescue_relevance = 0.0;        // R: sum_v s_v exp(-d^2 / 2 sigma_R^2) [-]
  double terrain_penalty = 0.0;         // T: mean difficulty+clearance penalty along the path [-]
  double terrain_max = 0.0;             // worst terrain difficulty on the path, in [0, 1]
  double terrain_uncertainty = 0.0;     // U: fraction of the path over unknown terrain, [0, 1]
  double travel_cost_m = 0.0;           // D: path length from the robot [m]
  // normalised across the candidates of one cycle, in [0, 1]
  double info_gain_norm = 0.0;
  double observation_deficit_norm = 0.0;
  double rescue_relevance_norm = 0.0;
  double terrain_penalty_norm = 0.0;
  double terrain_uncertainty_norm = 0.0;
  double travel_cost_norm = 0.0;
};

}  // namespace go2_frontier
