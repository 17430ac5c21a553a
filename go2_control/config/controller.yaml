# go2_control: every parameter of the local controller with its default
# (go2_control::ControllerConfig; read by readControllerConfig from the nodelet's
# private namespace and by the in-process mission runner from this file).
map_frame: map
# Go2 sport-mode limits and the simulator's acceleration limits
max_vx_mps: 0.8
max_vy_mps: 0.4
max_wz_radps: 1.5
accel_x_mps2: 1.5
accel_y_mps2: 1.5
accel_wz_radps2: 4.0
max_speed_mps: 0.5              # mission speed cap
min_speed_mps: 0.25             # regulated speed floor while tracking (Nav2 RPP regulated_linear_scaling_min_speed); terrain and approach cap it
nominal_dt_s: 0.02              # dt of the first step; a step's dt is capped at 5x this
# pure pursuit
lookahead_time_s: 1.5           # lookahead = clamp(speed * this, min, max)
min_lookahead_m: 0.4
max_lookahead_m: 1.0
rotate_to_heading_angle_rad: 0.785
rotate_to_heading_wz_radps: 1.2
turn_walk_speed_mps: 0.2       # while turning toward the lookahead, walk toward it too (when as free as the turn); 0 = turn in place
heading_gain: 2.0
regulated_min_radius_m: 0.9     # curvature regulation: v *= radius / this below it
regulate_by_lowest_factor: false  # speed = max_speed x the lowest of the curvature, proximity, terrain, approach factors (Nav2 RPP); false = their product
lowest_factor_keeps_proximity: false  # with regulate_by_lowest_factor: proximity x the lowest of the other three
# obstacle-aware speed and collision check
proximity_slowdown_m: 0.6       # v *= clearance ahead / this
proximity_lateral_margin_m: 0.1
collision_lookahead_s: 1.0      # swept footprint of the commanded twist over this time
collision_step_m: 0.03         # check spacing along the arc
stop_distance_m: 0.10          # twist *= (free distance - this) / (speed * lookahead)
allow_reversing: true          # back up along the path when turning in place is blocked
footprint_length_m: 0.70
footprint_width_m: 0.36
footprint_offset_x_m: 0.0
footprint_padding_m: 0.05
recovery_padding_m: 0.03        # padding of the slow recovery moves and of reversing
narrow_speed_mps: 0.12          # collision-slowed tracking below this: creep at this speed with recovery_padding_m at the sides; 0 = off
base_height_m: 0.322            # base origin above the ground when standing
obstacle_min_height_m: 0.08     # lidar points in this band above the ground are obstacles
obstacle_max_height_m: 1.0
obstacle_max_range_m: 3.0
obstacle_cell_m: 0.04           # one point per 2-D cell
obstacle_memory_scans: 3
obstacle_near_memory_m: 1.0     # older points kept while this near the base (low obstacles below the lidar's lowest ray); 0 = off
# terrain
terrain_lookahead_m: 1.5
terrain_speed_reduction: 0.6    # at difficulty 100: v *= 0.4
terrain_free_difficulty: 20
# goal
goal_tolerance_m: 0.25
approach_distance_m: 0.6
approach_min_speed_mps: 0.08
same_goal_radius_m: 0.3         # a new plan with its goal this close continues the goal
detour_reset_m: 1.0             # ... its remaining length this much above the best so far: a detour, progress measured from it
goal_obstacle_radius_m: 0.1
goal_obstacle_min_points: 2
occupied_threshold: 65
# lateral corrections (doorways)
lateral_gain: 1.0
lateral_max_speed_mps: 0.15
lateral_max_error_m: 0.3
# progress and recovery
progress_distance_m: 0.2
progress_timeout_s: 6.0
blocked_timeout_s: 2.0          # tracking held below blocked_speed_mps by the collision check this long: stuck now, the ladder starts (Nav2 RPP fails at once); 0 = off
blocked_speed_mps: 0.02
backoff_distance_m: 0.4
backoff_speed_mps: 0.2
backoff_timeout_s: 4.0
turn_timeout_s: 4.0
turn_tolerance_rad: 0.2
shift_distance_m: 0.15          # wedged (turn blocked both ways): step this far to where the nearest point is farthest, then turn; 0 = off
open_direction_range_m: 2.0
open_direction_sectors: 36
reapproach_timeout_s: 6.0
max_recoveries: 3
trail_spacing_m: 0.05
trail_length_m: 3.0
