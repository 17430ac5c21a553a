// Plain ROS-free inputs and outputs of the local controller, so that the nodelet and
// the in-process mission runner drive the same core: poses in map, plans with their
// stamp as id, lidar points in the base frame, occupancy/terrain grids as int8 arrays.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace go2_control {

struct Pose2D {
  double x_m = 0.0, y_m = 0.0, yaw_rad = 0.0;
};

// Base twist in the base frame.
struct Twist2D {
  double vx_mps = 0.0, vy_mps = 0.0, wz_radps = 0.0;
};

// A plan from the planner (nav_msgs/Path): poses in `frame_id`; stamp_ns (the
// header.stamp in nanoseconds) is the plan's id; seq is copied to the status too.
struct Plan {
  std::int64_t stamp_ns = 0;
  std::uint32_t seq = 0;
  std::string frame_id = "map";
  std::vector<Pose2D> poses;
};

// One lidar return in the levelled base frame (the trunk's roll and pitch removed by the caller) (x
// forward, z up; z = 0 is the base origin, about base_height_m above the ground). intensity 0 = a
// miss (dropped by the controller).
struct ObstaclePoint {
  float x = 0.f, y = 0.f, z = 0.f;
  float intensity = 1.f;
};

// A scan: the points in the base frame at the scan's time, and the base pose in map
// at that time (so the controller can keep the points fixed in map while it moves).
struct ObstacleScan {
  std::int64_t stamp_ns = 0;
  Pose2D base_pose;
  std::vector<ObstaclePoint> points;
};

// An occupancy or terrain grid (nav_msgs/OccupancyGrid without ROS): row-major from
// the origin (cell (0, 0) has its corner at origin), origin yaw must be 0.
struct Grid2D {
  std::int64_t stamp_ns = 0;
  std::string frame_id = "map";
  double origin_x_m = 0.0, origin_y_m = 0.0;
  double resolution_m = 0.05;
  int width = 0, height = 0;
  std::vector<std::int8_t> data;  // -1 unknown, 0..100
  // Value at a map point, -1 outside the grid or unknown.
  int valueAt(double x_m, double y_m) const;
};

// Matches go2_msgs/ControllerStatus (numeric values equal).
enum class ControllerState : std::uint8_t {
  Idle = 0,
  Active = 1,
  Reached = 2,
  Aborted = 3,
  Preempted = 4,
  Recovering = 5
};
const char* toString(ControllerState s);

struct ControllerStatus {
  ControllerState state = ControllerState::Idle;
  std::int64_t plan_stamp_ns = 0;  // the plan this status refers to
  std::uint32_t plan_seq = 0;
  Pose2D goal;
  double distance_to_goal_m = 0.0;  // along the remaining path
  double path_length_m = 0.0;       // odometer since construction / reset()
  std::string message;              // reason for ABORTED, free text otherwise
  int failed_recoveries = 0;        // failed ladders for this goal so far
};

struct ControllerInput {
  double time_s = 0.0;  // sim time of this control step
  Pose2D pose;          // base in map
  Twist2D velocity;     // base twist in base (measured)
  // Latest of each (nullptr = none yet). A scan is used once, when its stamp is newer
  // than the last one used; a plan is new when its (stamp_ns, seq) differ from the
  // current plan's.
  std::shared_ptr<const ObstacleScan> scan;
  std::shared_ptr<const Grid2D> occupancy;  // projected_map: >= occupied_threshold = obstacle
  std::shared_ptr<const Grid2D> terrain;    // terrain_map: difficulty 0..100
  std::shared_ptr<const Plan> plan;
};

// What the command was made of (tests, rviz, tuning).
struct ControllerDiagnostics {
  Twist2D desired;  // the command before the acceleration limits
  bool rotating_to_heading = false;
  bool turn_walking = false;    // walking toward the lookahead while turning (turn_walk_speed_mps)
  bool reversing = false;       // backing up along the path (turning in place blocked)
  bool narrow_passage = false;  // creeping with the smaller side padding (narrow_speed_mps)
  double lookahead_m = 0.0;
  Eigen::Vector2d lookahead_point_map = Eigen::Vector2d::Zero();
  double curvature_1pm = 0.0;
  double cross_track_m = 0.0;  // signed: + = robot left of the path
  double progress_m = 0.0;     // arc length of the robot's projection on the path
  double clearance_ahead_m = 0.0;
  double curvature_factor = 1.0, proximity_factor = 1.0, terrain_factor = 1.0;
  double approach_factor = 1.0, collision_factor = 1.0;
  std::string recovery_step;  // "" outside a ladder, else back_off / turn / reapproach
};

struct ControllerOutput {
  Twist2D cmd;
  ControllerStatus status;
  // The final status of a plan replaced by this step's new plan (PREEMPTED): publish it
  // before `status`.
  bool has_preempted = false;
  ControllerStatus preempted;
  ControllerDiagnostics diag;
};

// Bad inputs seen (counted and skipped; the node publishes them on ~stats).
struct ControllerStats {
  std::uint64_t updates = 0;
  std::uint64_t non_finite_pose = 0;
  std::uint64_t non_finite_points = 0;
  std::uint64_t non_finite_command = 0;  // a computed command was not finite: zero sent (a bug)
  std::uint64_t misses_dropped = 0;
  std::uint64_t plans_received = 0;
  std::uint64_t plans_rejected = 0;
  std::uint64_t grids_rejected = 0;
};

}  // namespace go2_control
