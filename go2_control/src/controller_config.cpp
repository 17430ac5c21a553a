#include "go2_control/controller_config.h"

#include <cmath>
#include <functional>
#include <sstream>
#include <stdexcept>

namespace go2_control {
namespace {

// Every numeric parameter with its valid range, in one place for reading and validating.
template <class Config, class F>
void visitRanges(Config& c, F&& f) {
  f("max_vx_mps", c.max_vx_mps, 1e-3, 0.8);
  f("max_vy_mps", c.max_vy_mps, 0.0, 0.4);
  f("max_wz_radps", c.max_wz_radps, 1e-3, 1.5);
  f("accel_x_mps2", c.accel_x_mps2, 1e-3, 20.0);
  f("accel_y_mps2", c.accel_y_mps2, 1e-3, 20.0);
  f("accel_wz_radps2", c.accel_wz_radps2, 1e-3, 50.0);
  f("max_speed_mps", c.max_speed_mps, 1e-3, 0.8);
  f("min_speed_mps", c.min_speed_mps, 0.0, 0.8);
  f("nominal_dt_s", c.nominal_dt_s, 1e-4, 1.0);
  f("lookahead_time_s", c.lookahead_time_s, 0.0, 10.0);
  f("min_lookahead_m", c.min_lookahead_m, 0.05, 10.0);
  f("max_lookahead_m", c.max_lookahead_m, 0.05, 10.0);
  f("rotate_to_heading_angle_rad", c.rotate_to_heading_angle_rad, 0.05, M_PI);
  f("rotate_to_heading_wz_radps", c.rotate_to_heading_wz_radps, 1e-3, 1.5);
  f("turn_walk_speed_mps", c.turn_walk_speed_mps, 0.0, 0.4);
  f("heading_gain", c.heading_gain, 1e-3, 100.0);
  f("regulated_min_radius_m", c.regulated_min_radius_m, 0.0, 100.0);
  f("proximity_slowdown_m", c.proximity_slowdown_m, 0.0, 10.0);
  f("proximity_lateral_margin_m", c.proximity_lateral_margin_m, 0.0, 2.0);
  f("collision_lookahead_s", c.collision_lookahead_s, 0.05, 10.0);
  f("collision_step_m", c.collision_step_m, 0.005, 0.5);
  f("stop_distance_m", c.stop_distance_m, 0.0, 2.0);
  f("footprint_length_m", c.footprint_length_m, 0.05, 3.0);
  f("footprint_width_m", c.footprint_width_m, 0.05, 3.0);
  f("footprint_offset_x_m", c.footprint_offset_x_m, -1.0, 1.0);
  f("footprint_padding_m", c.footprint_padding_m, 0.0, 1.0);
  f("recovery_padding_m", c.recovery_padding_m, 0.0, 1.0);
  f("narrow_speed_mps", c.narrow_speed_mps, 0.0, 1.0);
  f("base_height_m", c.base_height_m, 0.0, 2.0);
  f("obstacle_min_height_m", c.obstacle_min_height_m, -1.0, 3.0);
  f("obstacle_max_height_m", c.obstacle_max_height_m, -1.0, 5.0);
  f("obstacle_max_range_m", c.obstacle_max_range_m, 0.5, 50.0);
  f("obstacle_cell_m", c.obstacle_cell_m, 0.0, 0.5);
  f("obstacle_memory_scans", c.obstacle_memory_scans, 1, 50);
  f("obstacle_near_memory_m", c.obstacle_near_memory_m, 0.0, 3.0);
  f("terrain_lookahead_m", c.terrain_lookahead_m, 0.0, 20.0);
  f("terrain_speed_reduction", c.terrain_speed_reduction, 0.0, 1.0);
  f("terrain_free_difficulty", c.terrain_free_difficulty, 0, 99);
  f("goal_tolerance_m", c.goal_tolerance_m, 0.01, 5.0);
  f("approach_distance_m", c.approach_distance_m, 0.0, 10.0);
  f("approach_min_speed_mps", c.approach_min_speed_mps, 0.0, 0.8);
  f("same_goal_radius_m", c.same_goal_radius_m, 0.0, 10.0);
  f("detour_reset_m", c.detour_reset_m, 0.0, 1000.0);
  f("goal_obstacle_radius_m", c.goal_obstacle_radius_m, 0.0, 2.0);
  f("goal_obstacle_min_points", c.goal_obstacle_min_points, 1, 100000);
  f("occupied_threshold", c.occupied_threshold, 1, 100);
  f("lateral_gain", c.lateral_gain, 0.0, 20.0);
  f("lateral_max_speed_mps", c.lateral_max_speed_mps, 0.0, 0.4);
  f("lateral_max_error_m", c.lateral_max_error_m, 0.0, 5.0);
  f("progress_distance_m", c.progress_distance_m, 0.01, 10.0);
  f("progress_timeout_s", c.progress_timeout_s, 0.1, 1000.0);
  f("blocked_timeout_s", c.blocked_timeout_s, 0.0, 1000.0);
  f("blocked_speed_mps", c.blocked_speed_mps, 0.0, 0.5);
  f("backoff_distance_m", c.backoff_distance_m, 0.0, 5.0);
  f("backoff_speed_mps", c.backoff_speed_mps, 0.01, 0.8);
  f("backoff_timeout_s", c.backoff_timeout_s, 0.0, 100.0);
  f("turn_timeout_s", c.turn_timeout_s, 0.0, 100.0);
  f("turn_tolerance_rad", c.turn_tolerance_rad, 0.01, M_PI);
  f("shift_distance_m", c.shift_distance_m, 0.0, 1.0);
  f("open_direction_range_m", c.open_direction_range_m, 0.1, 50.0);
  f("open_direction_sectors", c.open_direction_sectors, 4, 720);
  f("reapproach_timeout_s", c.reapproach_timeout_s, 0.1, 1000.0);
  f("max_recoveries", c.max_recoveries, 0, 100);
  f("trail_spacing_m", c.trail_spacing_m, 0.001, 1.0);
  f("trail_length_m", c.trail_length_m, 0.0, 100.0);
}

std::string str(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

// Relations between parameters; `bad(name, value, reason)` throws.
void crossChecks(const ControllerConfig& c,
                 const std::function<void(const std::string&, double, const std::string&)>& bad) {
  if (c.map_frame.empty()) {
    bad("map_frame", 0, "must be a non-empty frame id");
  }
  if (c.max_speed_mps > c.max_vx_mps) {
    bad("max_speed_mps", c.max_speed_mps, "must be <= max_vx_mps (" + str(c.max_vx_mps) + ")");
  }
  if (c.min_speed_mps > c.max_speed_mps) {
    bad("min_speed_mps", c.min_speed_mps, "must be <= max_speed_mps");
  }
  if (c.approach_min_speed_mps > c.max_speed_mps) {
    bad("approach_min_speed_mps", c.approach_min_speed_mps, "must be <= max_speed_mps");
  }
  if (c.min_lookahead_m > c.max_lookahead_m) {
    bad("min_lookahead_m", c.min_lookahead_m, "must be <= max_lookahead_m");
  }
  if (c.rotate_to_heading_wz_radps > c.max_wz_radps) {
    bad("rotate_to_heading_wz_radps", c.rotate_to_heading_wz_radps, "must be <= max_wz_radps");
  }
  if (c.turn_walk_speed_mps > c.max_vx_mps) {
    bad("turn_walk_speed_mps", c.turn_walk_speed_mps, "must be <= max_vx_mps");
  }
  if (c.obstacle_min_height_m >= c.obstacle_max_height_m) {
    bad("obstacle_min_height_m", c.obstacle_min_height_m, "must be < obstacle_max_height_m");
  }
  if (c.lateral_max_speed_mps > c.max_vy_mps) {
    bad("lateral_max_speed_mps", c.lateral_max_speed_mps, "must be <= max_vy_mps");
  }
  if (c.backoff_speed_mps > c.max_vx_mps) {
    bad("backoff_speed_mps", c.backoff_speed_mps, "must be <= max_vx_mps");
  }
}

}  // namespace

void ControllerConfig::validate() const {
  ControllerConfig c = *this;
  visitRanges(c, [](const char* name, auto& v, auto lo, auto hi) {
    const double d = static_cast<double>(v);
    if (!std::isfinite(d) || d < static_cast<double>(lo) || d > static_cast<double>(hi)) {
      throw std::invalid_argument("parameter '" + std::string(name) + "' = " + str(d) +
                                  ": must be finite and in [" + str(lo) + ", " + str(hi) + "]");
    }
  });
  crossChecks(c, [](const std::string& name, double v, const std::string& reason) {
    throw std::invalid_argument("parameter '" + name + "' = " + str(v) + ": " + reason);
  });
}

ControllerConfig readControllerConfig(const go2_params::ParamSource& source) {
  ControllerConfig c;
  if (source.has("map_frame")) {
    go2_params::readNonEmpty(source, "map_frame", c.map_frame);
  }
  visitRanges(c, [&](const char* name, auto& v, auto lo, auto hi) {
    go2_params::readInRange(source, name, v, lo, hi);
  });
  go2_params::readBool(source, "allow_reversing", c.allow_reversing);
  go2_params::readBool(source, "regulate_by_lowest_factor", c.regulate_by_lowest_factor);
  go2_params::readBool(source, "lowest_factor_keeps_proximity", c.lowest_factor_keeps_proximity);
  crossChecks(c, [&](const std::string& name, double v, const std::string& reason) {
    go2_params::fail(source, name, name == "map_frame" ? c.map_frame : str(v), reason);
  });
  return c;
}

std::vector<std::string> controllerParameterNames() {
  std::vector<std::string> names{"map_frame", "allow_reversing", "regulate_by_lowest_factor",
                                 "lowest_factor_keeps_proximity"};
  ControllerConfig c;
  visitRanges(c, [&](const char* name, auto&, auto, auto) { names.emplace_back(name); });
  return names;
}

}  // namespace go2_control
