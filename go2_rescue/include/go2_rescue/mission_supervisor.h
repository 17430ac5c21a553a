// The ROS-free mission supervisor: fed once per lockstep period with the sim
// time, the ground-truth base pose and whatever the components reported, it
// decides the outcome with the rules of go2_rescue/docs/result_format.md
// (COMPLETED, FAILED, EXPLORED, TIMED_OUT: first that applies) and accumulates
// every metric of the result file. The ROS supervisor node and the in-process
// mission runner both drive this class, so they cannot drift apart.
#pragma once

#include <go2_rescue/mission_result.h>

#include <cstdint>
#include <deque>
#include <map>
#include <string>
#include <vector>

namespace go2_params {
class ParamSource;
}

namespace go2_rescue {

struct SupervisorConfig {
  double budget_s = 1000.0;            // scenario time_budget_s (the runner/node sets it)
  double silence_timeout_s = 10.0;     // supervisor/silence_timeout_s
  double explored_confirm_s = 5.0;     // supervisor/explored_confirm_s
  double match_radius_m = 1.0;         // supervisor/match_radius_m
  double fall_timeout_s = 10.0;        // supervisor/fall_timeout_s: fallen this long = no recovery
  double sample_period_s = 1.0;        // supervisor/sample_period_s: trajectory and curves
  int flip_flop_window = 5;            // supervisor/flip_flop_window [decisions]
  double same_goal_radius_m = 0.5;     // supervisor/same_goal_radius_m
  double standstill_min_move_m = 0.1;  // supervisor/standstill_min_move_m per sample period
  // supervisor/stalled_max_move_m, stalled_max_turn_rad: a sample period with the
  // controller ACTIVE throughout in which the base moved less than this AND turned less
  // than this is stalled (standstill also counts slow creeping and turning in place).
  double stalled_max_move_m = 0.02;
  double stalled_max_turn_rad = 0.1;
  // supervisor/end_when_all_confirmed: false keeps the mission going after the last
  // victim (exploration benchmarks); the rule order is otherwise unchanged.
  bool end_when_all_confirmed = true;
  // Components whose silence fails the mission (any of planner, controller, victims).
  std::vector<std::string> watched = {"planner", "controller", "victims"};
};

// Reads the `supervisor/...` keys above (budget_s excluded: it comes from the
// scenario) from `s`, validated; throws std::invalid_argument naming the parameter.
SupervisorConfig readSupervisorConfig(const go2_params::ParamSource& s,
                                      SupervisorConfig defaults = SupervisorConfig());

struct GroundTruthVictim {
  std::string name;
  double x_m = 0.0, y_m = 0.0;
};

enum class TrackState { Tentative, Confirmed, Rejected };

struct TrackReport {
  int id = 0;
  TrackState state = TrackState::Tentative;
  double x_m = 0.0, y_m = 0.0;
};

// One planning cycle (one `frontiers` message).
struct PlannerReport {
  bool exploration_finished = false;
  bool has_goal = false;      // a goal is selected after this cycle
  bool goal_changed = false;  // the planner switched to a different goal this cycle
  double goal_x_m = 0.0, goal_y_m = 0.0;
};

// go2_msgs/ControllerStatus states (same numbers).
enum class ControllerState : int {
  Idle = 0,
  Active = 1,
  Reached = 2,
  Aborted = 3,
  Preempted = 4,
  Recovering = 5
};

struct ControllerReport {
  ControllerState state = ControllerState::Idle;
  std::uint64_t plan_id = 0;  // which plan the state refers to (plan_seq / plan_stamp)
};

// go2_msgs/SimStatus and what the simulator knows.
struct SimReport {
  bool fallen = false;                   // locomotion state FALLEN (or RECOVERING)
  bool fallen_without_recovery = false;  // fallen and the simulator will not recover it
  std::uint32_t fall_count = 0;          // cumulative
  std::uint32_t collision_count = 0;     // cumulative
  std::string lockstep_error;            // non-empty: the lockstep stopped (FAILED)
};

// The mission status at one time (go2_msgs/MissionStatus fields).
struct SupervisorStatus {
  Outcome outcome = Outcome::Running;
  std::string reason;
  double elapsed_s = 0.0;
  int victims_confirmed = 0;
  int victims_total = 0;
  double first_victim_time_s = -1.0;
  double path_length_m = 0.0;
};

class MissionSupervisor {
 public:
  // Throws std::invalid_argument on a bad config (names the field).
  MissionSupervisor(const SupervisorConfig& config, std::vector<GroundTruthVictim> victims);

  // Reports of the components (each call is also that component's heartbeat).
  // `t_s` is the sim time the report belongs to.
  void onPlannerCycle(double t_s, const PlannerReport& report);
  void onControllerStatus(double t_s, const ControllerReport& report);
  void onVictimTracks(double t_s, const std::vector<TrackReport>& tracks);
  void onSimStatus(double t_s, const SimReport& report);
  // Explored area (known cells of projected_map) and camera-covered area [m^2].
  void onMapAreas(double t_s, double explored_m2, double covered_m2);

  // Once per lockstep period, after the reports of that period: ground-truth
  // base pose at t_s. Applies the outcome rules; returns true once the mission
  // has ended (further calls change nothing).
  bool step(double t_s, double x_m, double y_m, double yaw_rad);

  bool finished() const { return status_.outcome != Outcome::Running; }
  SupervisorStatus status() const { return status_; }
  // Everything the result file holds that the supervisor measured.
  MissionMetrics metrics() const;
  const SupervisorConfig& config() const { return config_; }

 private:
  void finish(Outcome outcome, const std::string& reason, double t_s);
  void sample(double t_s, double x_m, double y_m, double yaw_rad);

  SupervisorConfig config_;
  std::vector<GroundTruthVictim> victims_;
  SupervisorStatus status_;
  MissionMetrics m_;

  bool started_ = false;
  double start_t_s_ = 0.0;
  double last_x_m_ = 0.0, last_y_m_ = 0.0;
  std::uint64_t next_sample_ = 0;
  double sample_x_m_ = 0.0, sample_y_m_ = 0.0;  // pose at the last sample (standstill)
  double sample_yaw_rad_ = 0.0;
  bool active_whole_sample_ = false;  // controller ACTIVE since the last sample
  bool goal_whole_sample_ = false;    // ... ACTIVE or RECOVERING (a goal in force)

  std::map<std::string, double> last_heard_s_;  // watched component -> last report time
  std::vector<char> victim_matched_;
  std::map<int, bool> confirmed_tracks_;  // track id -> already recorded

  bool exploration_finished_ = false;
  double finished_since_s_ = 0.0;

  bool has_controller_ = false;
  ControllerReport last_controller_;

  SimReport sim_;
  bool fallen_ = false;
  double fallen_since_s_ = 0.0;

  double explored_m2_ = 0.0, covered_m2_ = 0.0;

  // Goal history for goal switches and flip-flops.
  bool has_goal_ = false;
  double goal_x_m_ = 0.0, goal_y_m_ = 0.0;
  std::uint64_t decisions_ = 0;
  struct Abandoned {
    std::uint64_t decision;
    double x_m, y_m;
  };
  std::deque<Abandoned> abandoned_;
};

}  // namespace go2_rescue
