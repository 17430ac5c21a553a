// Parameters of the local controller, one struct with the defaults of
// config/controller.yaml, read and validated by readControllerConfig() from any
// go2_params::ParamSource (the nodelet's private namespace or a YAML file).
#pragma once

#include <go2_params/param_source.h>

#include <string>
#include <vector>

namespace go2_control {

struct ControllerConfig {
  std::string map_frame = "map";
  // Go2 sport-mode limits and the simulator's acceleration limits.
  double max_vx_mps = 0.8, max_vy_mps = 0.4, max_wz_radps = 1.5;
  double accel_x_mps2 = 1.5, accel_y_mps2 = 1.5, accel_wz_radps2 = 4.0;
  double max_speed_mps = 0.5;   // mission speed cap (forward)
  double min_speed_mps = 0.25;  // regulated speed floor (terrain and approach cap it)
  double nominal_dt_s = 0.02;   // dt of the first step (and the cap on a step's dt x 5)
  // Pure pursuit: lookahead = clamp(speed * lookahead_time_s, min, max).
  double lookahead_time_s = 1.5, min_lookahead_m = 0.4, max_lookahead_m = 1.0;
  double rotate_to_heading_angle_rad = 0.785;  // lookahead further off than this: turn in place
  double rotate_to_heading_wz_radps = 1.2;
  // While turning toward the lookahead, walk toward it at this speed too (the Go2 walks
  // sideways and backwards), when that twist is as free as the turn; 0 = turn in place.
  double turn_walk_speed_mps = 0.2;
  double heading_gain = 2.0;            // wz = gain * heading error while turning in place
  double regulated_min_radius_m = 0.9;  // below: v *= radius / this (curvature regulation)
  // How the curvature, proximity, terrain and approach factors combine: true = the lowest
  // of them (as Nav2's RPP: each is a speed limit of its own), false = their product.
  bool regulate_by_lowest_factor = false;
  // With regulate_by_lowest_factor: the proximity factor still multiplies the lowest of the
  // curvature, terrain and approach factors (a turn near an obstacle stays slow).
  bool lowest_factor_keeps_proximity = false;
  // Proximity: v *= clearance ahead / proximity_slowdown_m (clearance = free distance in
  // the corridor of the footprint widened by proximity_lateral_margin_m).
  double proximity_slowdown_m = 0.6, proximity_lateral_margin_m = 0.1;
  // Collision check of the commanded twist: D = free distance of the padded footprint
  // along the twist's arc (speed measure |v_xy| + half-diagonal * |wz|, checked every
  // collision_step_m up to speed * collision_lookahead_s + stop_distance_m); the twist is
  // scaled by clamp((D - stop_distance_m) / (speed * collision_lookahead_s), 0, 1), so
  // the robot slows down and stops stop_distance_m short of any point.
  double collision_lookahead_s = 1.0, collision_step_m = 0.03, stop_distance_m = 0.10;
  // Reversing along the path (at most backoff_speed_mps) when the path is behind and
  // turning in place all the way to face it is blocked while backing up is not.
  bool allow_reversing = true;
  // Footprint of the Go2 (trunk + legs) centred footprint_offset_x_m ahead of base.
  double footprint_length_m = 0.70, footprint_width_m = 0.36, footprint_offset_x_m = 0.0;
  double footprint_padding_m = 0.05;
  // Padding of the slow recovery moves (back-off, turn in place, reversing along the path).
  double recovery_padding_m = 0.03;
  // Narrow passages: when the check with footprint_padding_m slows the tracking command
  // below this, it may go at this speed with only recovery_padding_m at the footprint's
  // sides (front and back keep footprint_padding_m); 0 = off.
  double narrow_speed_mps = 0.12;
  // Obstacle points: height band above the ground (base is base_height_m above it),
  // range, 2-D cell for de-duplication, scans remembered (fixed in map).
  double base_height_m = 0.322, obstacle_min_height_m = 0.08, obstacle_max_height_m = 1.0;
  double obstacle_max_range_m = 3.0, obstacle_cell_m = 0.04;
  int obstacle_memory_scans = 3;
  // Points of scans older than that are still kept while within this distance of the base
  // (one per cell): a low obstacle near the robot is below the lidar's lowest ray (a lying
  // victim, 0.25 m high, within ~0.7 m of it), out of view, not gone. 0 = off.
  double obstacle_near_memory_m = 1.0;
  // Terrain: v *= 1 - terrain_speed_reduction * max(0, d - free) / (100 - free), d = max
  // difficulty under the next terrain_lookahead_m of path.
  double terrain_lookahead_m = 1.5, terrain_speed_reduction = 0.6;
  int terrain_free_difficulty = 20;
  // Goal.
  double goal_tolerance_m = 0.25;
  double approach_distance_m = 0.6, approach_min_speed_mps = 0.08;
  double same_goal_radius_m = 0.3;      // a new plan this close to the goal continues it
  double detour_reset_m = 1.0;          // ... unless it is this much longer than the best so far
  double goal_obstacle_radius_m = 0.1;  // lidar points this close to the goal: inside
  int goal_obstacle_min_points = 2;
  int occupied_threshold = 65;  // projected_map value counted as obstacle
  // Lateral corrections (doorways): vy = -gain * cross-track error, small errors only.
  double lateral_gain = 1.0, lateral_max_speed_mps = 0.15, lateral_max_error_m = 0.3;
  // Progress and recovery.
  double progress_distance_m = 0.2, progress_timeout_s = 6.0;
  // Blocked: tracking commanded below blocked_speed_mps because the collision check cut
  // it, for blocked_timeout_s: stuck now, without waiting for the progress timeout (Nav2's
  // RPP fails at the first colliding check); the ladder's re-approach is not cut. 0 = off.
  double blocked_timeout_s = 2.0, blocked_speed_mps = 0.02;
  double backoff_distance_m = 0.4, backoff_speed_mps = 0.2, backoff_timeout_s = 4.0;
  double turn_timeout_s = 4.0, turn_tolerance_rad = 0.2, open_direction_range_m = 2.0;
  int open_direction_sectors = 36;
  // Wedged (the recovery turn blocked both ways, back-off not free): a straight step of at
  // most this (any direction, the Go2 walks sideways too) to where the nearest point is
  // farthest, then the turn again; at most twice per ladder. 0 = off.
  double shift_distance_m = 0.15;
  double reapproach_timeout_s = 6.0;
  int max_recoveries = 3;
  double trail_spacing_m = 0.05, trail_length_m = 3.0;  // the way it came (for backing off)

  // Throws std::invalid_argument naming the first bad parameter.
  void validate() const;
};

// Reads every parameter that is set in `source` (names as in config/controller.yaml,
// e.g. "max_speed_mps"), keeps the defaults for the rest, validates the result.
// Throws std::invalid_argument("parameter '<full name>' = <v>: <reason>").
ControllerConfig readControllerConfig(const go2_params::ParamSource& source);
// Names of every parameter readControllerConfig reads (for docs and tests).
std::vector<std::string> controllerParameterNames();

}  // namespace go2_control
