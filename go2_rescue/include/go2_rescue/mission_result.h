// The mission result file (schema go2_rescue/mission_result/1,
// go2_rescue/docs/result_format.md): what the run was (MissionInfo, set by the
// runner or the ROS node), what the supervisor measured (MissionMetrics), and
// one writer for both, atomic (temporary file in the same folder, then rename).
// ROS-free.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace go2_rescue {

enum class Outcome { Running, Completed, TimedOut, Explored, Failed };
// "RUNNING", "COMPLETED", "TIMED_OUT", "EXPLORED", "FAILED".
const char* toString(Outcome o);

struct SimMode {
  bool lockstep = true;
  double rtf = 0.0;  // 0 = as fast as possible
  bool rigid_base = false;
  bool faults = false;      // any sensor fault injection on
  bool odom_drift = false;  // odometry drift model on
  // False when rigid_base, faults or odom_drift: the evaluator refuses the file.
  bool studyValid() const { return !rigid_base && !faults && !odom_drift; }
};

struct MissionInfo {
  std::string scenario;       // scenario `name`
  std::string scenario_file;  // absolute path
  std::string scenario_sha1;  // sha1Hex of the file's bytes
  std::string method;         // sa | ig | nf | ra | plugin name
  std::string scorer;         // pluginlib class
  std::int64_t seed = 0;
  std::int64_t spawn_seed = 0;
  double start_x_m = 0.0, start_y_m = 0.0, start_yaw_rad = 0.0;
  std::string runner = "inprocess";  // inprocess | ros
  double budget_s = 1000.0;
  SimMode sim_mode;
  std::string version = "unknown";
  std::map<std::string, double> scorer_weights;  // params.weights
  std::vector<std::string> overrides;            // params.overrides ("key=value")
  // Failure bundle (issue 14) beside the result file: its folder relative to the result's
  // folder and its files relative to the result's folder. Written as "bundle" only when
  // bundle_dir is not empty.
  std::string bundle_dir;
  std::vector<std::string> bundle_files;
};

struct Confirmation {
  double t_s = 0.0;
  int track_id = 0;
  double x_m = 0.0, y_m = 0.0;
  std::optional<std::string> victim;  // matched ground-truth name, none = false confirmation
};

struct MissionMetrics {
  Outcome outcome = Outcome::Running;
  std::string reason;
  int victims_total = 0;
  int victims_confirmed = 0;
  int false_confirmations = 0;
  std::optional<double> first_victim_time_s;
  double mission_time_s = 0.0;
  double sim_time_s = 0.0;
  double path_length_m = 0.0;
  int falls = 0, collisions = 0, recoveries = 0, aborted_goals = 0;
  int frontier_decisions = 0, goal_switches = 0;
  int flip_flops = 0;         // switches back to a goal abandoned within the window
  double standstill_s = 0.0;  // controller ACTIVE or RECOVERING, the base moved < min per sample
  double standstill_active_s = 0.0;  // the part with the controller ACTIVE (before 2026-12-24: all)
  double stalled_s = 0.0;            // ... and neither moved 2 cm nor turned 0.1 rad (not creeping)
  std::vector<std::vector<double>> trajectory;  // [t, x, y, yaw] at 1 Hz
  std::vector<Confirmation> confirmations;
  struct Curves {
    std::vector<double> t_s, explored_m2, covered_m2, path_m, victims;
  } curves;
};

// The result as JSON text (keys in the order of result_format.md, then a newline).
std::string resultJson(const MissionInfo& info, const MissionMetrics& metrics, double wall_time_s);

// Writes resultJson() to `path` atomically: `<path>.tmp.<pid>` in the same
// folder, flushed and fsync'ed, then renamed over `path`. Throws
// std::runtime_error naming the path on an I/O error (no partial file is left).
void writeResultJson(const std::string& path, const MissionInfo& info,
                     const MissionMetrics& metrics, double wall_time_s);

// SHA-1 of `bytes`, 40 lower-case hex digits.
std::string sha1Hex(const std::string& bytes);
// sha1Hex of a file's bytes; throws std::runtime_error naming it when unreadable.
std::string sha1OfFile(const std::string& path);

// `git describe --always --dirty` of the source tree this was built from, or "unknown".
std::string codeVersion();
// The machine a result was made on (result field `host`): lockstep missions are the same
// bit for bit on one CPU type, not across types (Embree picks its ray kernels per SIMD
// level at run time; docs/mission.md, "Determinism"). /proc/cpuinfo's model name, and the
// highest of avx512f, avx2+fma, avx, sse4.2 the CPU has.
std::string hostCpuModel();
std::string hostSimdLevel();

// Areas of nav_msgs/OccupancyGrid-like data (row-major int8, -1 unknown) [m^2]:
// known cells (projected_map: explored), and cells the camera has seen
// (coverage_map value in [0, 100), i.e. seen at least once within range).
double knownAreaM2(const std::int8_t* data, std::size_t n, double resolution_m);
double cameraCoveredAreaM2(const std::int8_t* data, std::size_t n, double resolution_m);

// The paper's methods and their pluginlib scorers (the one table; interfaces.md):
// sa, ig, nf, ra -> go2_frontier/...Scorer; a name with a '/' is a plugin name itself;
// anything else -> "" (the callers name the bad input).
std::string scorerOfMethod(const std::string& method);

}  // namespace go2_rescue
