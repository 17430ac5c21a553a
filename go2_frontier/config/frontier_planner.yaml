# frontier_planner defaults (go2_frontier/README.md "Parameters"), loaded by
# launch/frontier_planner.launch into the planner's private namespace; the
# bring-up loads go2_rescue/config/methods.yaml on top (the study's weights).
# readFrontierPlannerConfig() has the same defaults (a gtest checks that this
# file and the code agree), so the in-process mission runner can read this file.

planner_frequency: 1.0        # Hz (sim time); lockstep: a cycle at every multiple of 1/f
lockstep: false               # periodic lockstep consumer "planner" instead of the ROS timer
lockstep_input_timeout_s: 10.0  # wall s; lockstep: first ack waits for a publisher on every input (0: no wait)
robot_base_frame: base
global_frame: map
visualize: true
scorer: go2_frontier/SituationAwareScorer
label_top_n: 3
tf_timeout_s: 0.2

# mission
return_to_start: false
finished_after_cycles: 3
goal_replan_shift_m: 0.5
# blocked spots: the controller aborted (or, with blocked_spot_on_timeout, progress_timeout
# blacklisted the goal) with the robot stuck (moved < stuck_max_move_m in stuck_window_s):
# the plan's point blocked_spot_ahead_m ahead is lethal within
# blocked_spot_radius_m for blocked_spot_s (0 = off)
blocked_spot_s: 300.0
blocked_spot_radius_m: 0.3
blocked_spot_ahead_m: 0.5
stuck_window_s: 30.0
stuck_max_move_m: 0.75
blocked_spot_on_timeout: true   # also when progress_timeout blacklists the goal, robot stuck
blocked_spot_lift: true       # no reachable frontier but open ones left: lift every blocked spot
replan_while_recovering: true    # controller RECOVERING: each cycle a fresh path to the same goal
recovery_replan_max_shift_m: 0.25  # ... if the goal moved at most this (the controller continues it)
unreachable_finish_s: 30.0    # only frontiers behind too narrow passages left this long (sim s), no blocked spot: finished, they are given up (0 = never)

# footprint-aware cost grid (Go2: trunk 0.376 x 0.094 m, feet ~0.33 m apart
# outside to outside, ~0.60 m long with the legs)
robot_radius_m: 0.18          # inscribed = lethal radius: half the feet width + 0.015 margin
circumscribed_radius_m: 0.34  # sqrt(0.30^2 + 0.165^2)
inflation_radius_m: 0.6       # extra step cost falls to 0 here
inflation_cost_weight: 1.0    # a step at the lethal edge costs twice its length (Dijkstra: D of the score)
path_inflation_cost_weight: 3.0  # the same for the A* plan the controller follows (4x at the lethal edge: keeps off boxes where there is room)
occupied_threshold: 50
allow_unknown: false
start_search_radius_m: 1.0
footprint_free_radius_m: 0.4

# extraction
min_frontier_size: 0.5
max_frontier_length_m: 3.0
incremental_extraction: true
goal_search_radius_m: 1.0
goal_search_min_clearance_m: 0.15  # the goal search passes only cells farther than this from obstacles (no leaking through wall holes)
goal_turn_clearance_m: 0.45   # goal cells this far from obstacles preferred (the controller's footprint turns in place there); 0 = off
min_goal_distance_m: 0.5
goal_keep_radius_m: 0.9       # the followed goal stays while its frontier reaches it and its own goal is this near (< same_goal_radius_m)
goal_left_memory_cycles: 10   # ... and, however far its own goal, while that goal is a cell the followed goal left within this many cycles (0 = off)
goal_left_memory_lost_only: true  # ... a cell it left because no frontier's search reached it (false: every cell it left)

# features
sensor_range_m: 4.0
ray_count: 0
observation_radius_m: 3.0
sigma_r_m: 2.0
clearance_margin_m: 0.3
clearance_weight: 0.5
unknown_terrain_difficulty: 0.5
info_gain_ref_cells: 1.0
observation_deficit_ref_m2: 1.0
rescue_relevance_ref: 1.0
terrain_penalty_ref: 1.0
terrain_uncertainty_ref: 1.0
travel_cost_ref_m: 1.0

# goal stability
hysteresis_abs: 0.05
hysteresis_rel: 0.1
switch_confirm_cycles: 2      # a challenger must beat the goal by the margin this many cycles in a row
abandoned_memory: 5           # the last 5 abandoned goals are not chosen again while others exist
avoid_recent_goals: false     # a reached goal counts as abandoned; a followed goal moving onto an abandoned one is dropped
abandon_goal_trail: false     # ... nor the cells each had before its goal cell jumped (> same_goal_radius_m)
unreachable_hold_cycles: 3    # a reachable frontier stays a candidate this many unreachable cycles
same_goal_radius_m: 1.0
same_frontier_radius_m: 0.3   # no goal cell that near: the candidate whose frontier centroid is this near the goal's
blacklist_radius_m: 0.5
blacklist_retries: 0          # only blacklisted frontiers left: clear the blacklist and try them again, this many times per mission (1 measured: longer missions, no victim gained)
blacklist_occupied_aborts: false  # an aborted goal the next map shows in or beside an obstacle is dropped, not blacklisted (its frontier moved)
progress_timeout: 30.0        # s without progress toward any goal: blacklist the goal (0 = off)
progress_min_m: 0.2

# Scorer weights (the bring-up overrides them with go2_rescue/config/methods.yaml).
NearestFrontierScorer:
  w_distance: 1.0
InformationGainScorer:
  w_info: 1.0
  distance_offset_m: 1.0
RiskAwareScorer:
  w_info: 0.5
  w_distance: 1.0
  w_terrain: 4.0
  w_uncertainty: 2.0
  max_difficulty: 0.6
  veto_penalty: 10.0
SituationAwareScorer:
  w_info: 1.0
  w_observation: 0.5
  w_rescue: 2.0
  w_terrain: 0.5
  w_distance: 1.0
