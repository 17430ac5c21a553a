# Default weights of the four frontier scorers (method:=sa|ig|nf|ra). The
# bring-up loads this file into the frontier_planner's private namespace, so
# each scorer reads ~<ClassName>/<weight> (go2_frontier/README.md has the
# formulas; normalised terms are in [0, 1], see "Normalisation" there).
# Everything else (extraction, features, planner, controller) is shared.

NearestFrontierScorer:
  # score = -w_distance * D [m]; only the ranking matters, so the weight just
  # sets the units of the logged score (1 = metres).
  w_distance: 1.0

InformationGainScorer:
  # score = w_info * I [cells] / (D [m] + distance_offset_m): map gain per metre.
  w_info: 1.0               # scale only (ranking is independent of it)
  distance_offset_m: 1.0    # ~ two robot lengths: stops 0.5 m goals from dominating by 1/D

RiskAwareScorer:
  # score = w_info I_n - w_distance D_n - w_terrain T_n - w_uncertainty U_n - veto
  w_info: 0.5               # exploration still matters, but half as much as safety
  w_distance: 1.0           # same travel weight as SA so the comparison isolates risk
  w_terrain: 4.0            # strong: a path of mean difficulty 0.25 costs as much as the farthest frontier
  w_uncertainty: 2.0        # unknown terrain on the path is treated as a risk too
  max_difficulty: 0.6       # rubble (terrain >= 60 in terrain_map) on the path vetoes the goal
  veto_penalty: 10.0        # larger than any sum of the other terms: a vetoed goal is a last resort

SituationAwareScorer:
  # J = wI I_n + wO O_n + wR R_n - wT T_n - wD D_n
  w_info: 1.0               # exploration gain is the baseline drive
  w_observation: 0.5        # camera coverage deficit: secondary, the camera must see what lidar mapped
  w_rescue: 2.0             # a confident cue (R_n ~ 1) outweighs a full-range D/I trade-off
  w_terrain: 0.5            # mild terrain aversion (RA is the strongly risk-averse baseline)
  w_distance: 1.0           # travel cost on the same scale as the gain
