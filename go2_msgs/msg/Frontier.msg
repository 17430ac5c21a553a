# One frontier cluster with every term of J(f), raw and normalised, so that an
# evaluator can recompute or audit any scorer's choice.
uint32 id
uint32 size_cells               # number of frontier cells in the cluster
geometry_msgs/Point[] cells     # cell centres in map [m]
geometry_msgs/Point centroid    # cluster centroid in map [m]
geometry_msgs/Pose goal         # reachable goal pose chosen for the cluster

# raw feature values (units in go2_frontier/README.md)
float64 info_gain               # I(f): expected unknown cells visible from the goal
float64 observation_deficit     # O(f): camera observation deficit around f
float64 rescue_relevance        # R(f): sum_v s_v exp(-|p_f - p_v|^2 / 2 sigma_R^2)
float64 terrain_penalty         # T(f): traversal difficulty along the path
float64 travel_cost             # D(f): path length from the robot [m]
float64 terrain_uncertainty     # U(f): share of the path over unknown terrain, [0, 1] (risk-aware)
float64 terrain_max             # worst terrain difficulty on the path, [0, 1] (risk-aware veto)

# normalised across the candidates of one cycle, in [0, 1]
float64 info_gain_norm
float64 observation_deficit_norm
float64 rescue_relevance_norm
float64 terrain_penalty_norm
float64 terrain_uncertainty_norm
float64 travel_cost_norm

float64 score                   # total score of the active scorer (J for SituationAware)
float64 path_length_m           # A* path length to the goal [m]
bool blacklisted                # goal was aborted by the controller before
