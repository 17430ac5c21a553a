// The shared local controller of go2_rescue: a regulated pure pursuit for the Go2 in
// sport mode (after Nav2's Regulated Pure Pursuit, written anew): lookahead growing
// with speed, curvature-, proximity-, terrain- and goal-approach-regulated speed under
// the mission cap, rotate-in-place when the path turns behind, small lateral
// corrections, acceleration limits, and a collision check of the commanded twist's
// swept footprint that slows the twist down to a stop short of any lidar point. Stuck
// (no progress_distance_m along the path within progress_timeout_s of sim time) starts a
// recovery ladder: back off along the way it came if free behind, turn in place toward
// the most open direction, re-approach; after max_recoveries failed ladders: ABORTED
// with the reason. ROS-free; one update() per control step, deterministic.
//
// Plans: a new plan (different stamp or seq) whose goal is within same_goal_radius_m of
// the current goal continues it (no PREEMPTED, recovery count kept); another goal
// PREEMPTs the current plan; an empty plan cancels (IDLE); a plan in another frame, with
// non-finite poses or with its goal inside an obstacle is ABORTED at once with the reason
// (the goal is checked again on every new scan and projected_map).
// Until the first lidar scan arrives an ACTIVE plan is held (zero command): no driving blind.
#pragma once

#include "go2_control/controller_config.h"
#include "go2_control/controller_types.h"
#include "go2_control/obstacle_field.h"
#include "go2_control/path_geometry.h"

#include <Eigen/Core>

#include <deque>
#include <memory>
#include <string>

namespace go2_control {

class Controller {
 public:
  // Validates `config` (throws std::invalid_argument naming the parameter).
  explicit Controller(const ControllerConfig& config);

  ControllerOutput update(const ControllerInput& in);
  // Back to IDLE with no plan, no obstacles, odometer 0.
  void reset();

  ControllerState state() const { return state_; }
  const ControllerStats& stats() const { return stats_; }
  const ControllerConfig& config() const { return config_; }
  const ObstacleField& obstacles() const { return obstacles_; }
  int failedRecoveries() const { return failed_ladders_; }

 private:
  enum class Step { None, BackOff, Turn, Shift, Reapproach };

  void handlePlan(const std::shared_ptr<const Plan>& plan, const Pose2D& pose, double now,
                  ControllerOutput& out);
  std::string rejectReason(const Plan& plan, const std::shared_ptr<const Grid2D>& occupancy) const;
  void abort(const std::string& reason);
  // Pure pursuit toward the path; sets diag; may switch to REACHED.
  Twist2D track(const ControllerInput& in, ControllerDiagnostics& diag);
  Twist2D recover(const ControllerInput& in, ControllerDiagnostics& diag);
  void startLadder(double now, const Pose2D& pose);
  // Tracking held below blocked_speed_mps by the collision check for blocked_timeout_s
  // (updates blocked_since_s_).
  bool blockedTooLong(double now, const Twist2D& t, const ControllerDiagnostics& d);
  void startTurn(double now, const Pose2D& pose);
  // Wedged: picks the shift (none if no direction makes the nearest point farther).
  bool startShift(double now, const Pose2D& pose);
  // "recovery k/N" (+ ": step"): the status message of the ladder in progress.
  std::string ladderMessage(const char* step) const;
  // The slow recovery moves' blocked timer: started when a step's command is fully
  // blocked, cleared when it is not; blockedLongerThan = blocked for more than that.
  void noteBlocked(double now, double collision_factor);
  bool blockedLongerThan(double now, double duration_s) const;
  Twist2D collisionScaled(const Twist2D& t, ControllerDiagnostics& diag, double padding_m,
                          double side_padding_m = -1.0) const;
  Twist2D narrowPassage(const Twist2D& desired, const Twist2D& scaled,
                        ControllerDiagnostics& diag) const;
  double terrainFactor(const Grid2D* terrain, double from_arc_m) const;
  Twist2D rateLimited(const Twist2D& desired, double dt) const;
  ControllerStatus makeStatus() const;
  const char* stepName() const;

  ControllerConfig config_;
  ObstacleField obstacles_;
  ControllerStats stats_;

  // Current plan.
  ControllerState state_ = ControllerState::Idle;
  std::string message_ = "no plan yet";
  bool have_plan_id_ = false;
  std::int64_t plan_stamp_ns_ = 0;
  std::uint32_t plan_seq_ = 0;
  Pose2D goal_;
  PathGeometry path_;
  bool project_whole_path_ = true;
  PathProjection proj_;
  double remaining_m_ = 0.0;
  // Progress and recovery.
  // Progress: the best (smallest) remaining path distance to the goal and when it last
  // improved by progress_distance_m.
  double best_remaining_m_ = 0.0, progress_time_s_ = 0.0;
  int failed_ladders_ = 0;
  Step step_ = Step::None;
  double step_start_s_ = 0.0, ladder_best_remaining_m_ = 0.0;
  Eigen::Vector2d backoff_start_ = Eigen::Vector2d::Zero(),
                  backoff_target_ = Eigen::Vector2d::Zero();
  double backoff_blocked_since_s_ = -1.0;
  double blocked_since_s_ = -1.0;  // tracking held by the collision check since (-1: not)
  double turn_target_yaw_ = 0.0;
  Eigen::Vector2d shift_start_ = Eigen::Vector2d::Zero(), shift_target_ = Eigen::Vector2d::Zero();
  int shifts_in_ladder_ = 0;
  std::string ladder_log_;
  // Motion history.
  bool have_last_ = false;
  double last_time_s_ = 0.0;
  Pose2D last_pose_;
  double odometer_m_ = 0.0;
  Eigen::Vector2d odometer_anchor_ = Eigen::Vector2d::Zero();
  std::deque<Eigen::Vector2d> trail_;  // past positions, newest last
  std::int64_t last_scan_stamp_ns_ = 0;
  bool have_scan_ = false;
  bool reversing_ = false;
  const Grid2D* last_occupancy_ = nullptr;  // identity of the last projected_map seen  // backing
                                            // up along the path (sticky, see track())
  Twist2D last_cmd_;
  double now_s_ = 0.0;
};

}  // namespace go2_control
