// The components of the in-process mission runner, each a thin adapter from
// the runner's lockstep loop (mission_runner.cpp) to a real core: what the
// component reads at a boundary is a snapshot of version k-1 (maps, cues,
// plan, controller status), what it writes is version k. ROS-free.
#pragma once

#include <go2_rescue/mission_result.h>
#include <go2_rescue/mission_supervisor.h>

#include <go2_control/controller_types.h>
#include <go2_frontier/frontier_mission.h>
#include <go2_frontier/frontier_planner_core.h>
#include <go2_frontier/occupancy_grid.h>
#include <go2_frontier/victim_cue_point.h>
#include <go2_mapping/occupancy_mapper.h>
#include <go2_params/param_source.h>
#include <go2_sim_bullet/scenario.h>
#include <go2_sim_bullet/sensor_sim_inputs.h>
#include <go2_sim_bullet/sensor_suite.h>
#include <go2_sim_bullet/simulator.h>

#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace pluginlib {
template <class T>
class ClassLoader;
}

namespace go2_rescue {

struct Twist {
  double vx_mps = 0.0, vy_mps = 0.0, wz_radps = 0.0;
};

struct BasePose {
  double x_m = 0.0, y_m = 0.0, yaw_rad = 0.0;
};

// The ROS graph's consumers see poses and times through messages: a pose's rotation as the
// quaternion the simulator publishes, read back into a matrix; a time as ros::Time (whole
// nanoseconds). The runner feeds every core the same numbers, bit for bit, or the two
// missions would part at the first rounding difference (the closed loop amplifies it).
// Rotation of `T` as a consumer of the simulator's odom/tf sees it.
Eigen::Matrix3d asPublishedRotation(const Eigen::Isometry3d& T);
// `t_s` through ros::Time (rounded to ns) and back with toSec().
double asStampS(double t_s);

struct DeliveredScan {
  double stamp_s = 0.0;
  Eigen::Isometry3d T_map_lidar = Eigen::Isometry3d::Identity();
  BasePose base;  // base pose at the scan's time, as published
  Eigen::Matrix3d R_map_base = Eigen::Matrix3d::Identity();  // the same, as published
  std::vector<go2_sim_bullet::LidarPoint> points;            // lidar frame
};

struct DeliveredFrame {
  double stamp_s = 0.0;
  Eigen::Isometry3d T_map_optical = Eigen::Isometry3d::Identity();  // at the frame's stamp
  go2_sim_bullet::CameraFrame frame;
};

// What the simulator delivered in [t_{k-1}, t_k) and its state at t_k.
struct SimBoundary {
  double t_s = 0.0;
  std::vector<DeliveredScan> scans;
  std::vector<DeliveredFrame> frames;
  BasePose base_pose;  // as published (asPublishedRotation)
  Eigen::Vector2d base_xy = Eigen::Vector2d::Zero();
  Twist base_twist;  // measured, base frame
};

class SimStage {
 public:
  // `sim` = the sim node's private parameters. Throws std::invalid_argument naming one.
  SimStage(const go2_sim_bullet::Scenario& scenario, const go2_params::ParamSource& sim,
           const std::string& urdf_path);
  ~SimStage();
  double physicsDtS() const { return sim_->config().physics_dt_s; }
  SimBoundary& boundary() { return boundary_; }
  // Applies `cmd` and runs `steps` physics steps (SensorSuite::step after each).
  void runPeriod(const Twist& cmd, int steps, double& physics_cpu_s, double& sensors_cpu_s);
  SimReport status() const;
  const std::vector<go2_sim_bullet::CollisionEvent>& collisionEvents() const {
    return sim_->collisionEvents();
  }
  SimMode mode() const { return mode_; }
  std::int64_t spawnSeed() const { return spawn_seed_; }
  const go2_sim_bullet::Pose2D& spawn() const { return spawn_; }
  Eigen::Isometry3d lidarInBase() const { return T_base_lidar_; }
  go2_sim_bullet::CameraIntrinsics cameraIntrinsics() const;

 private:
  void fillPose();
  std::unique_ptr<go2_sim_bullet::Simulator> sim_;
  std::unique_ptr<go2_sim_bullet::SensorSuite> suite_;
  go2_sim_bullet::SimSensorInputs inputs_;
  go2_sim_bullet::SensorOutputs outputs_;
  SimBoundary boundary_;
  std::vector<DeliveredFrame> frame_pool_;
  SimMode mode_;
  bool auto_recover_ = true;
  std::int64_t spawn_seed_ = 0;
  std::string lidar_frame_, optical_frame_;
  bool sensors_enabled_ = true;
  go2_sim_bullet::Pose2D spawn_;
  Eigen::Isometry3d T_base_lidar_ = Eigen::Isometry3d::Identity();
  // Camera pose of the last physics steps (a frame is delivered after its stamp).
  static constexpr std::size_t kRing = 512;
  std::array<Eigen::Isometry3d, kRing> optical_ring_;
};

// The three layers of one map version, as the planner and the controller receive them
// (the octomap_server's published grids: chunked extent, the same cell values).
struct MapSnapshot {
  std::uint64_t version = 0;  // 0 = no map yet
  double stamp_s = 0.0;
  // As the mapper node stamps its messages: the boundary at which the layer last changed.
  double maps_stamp_s = 0.0, coverage_stamp_s = 0.0;
  std::shared_ptr<const go2_frontier::OccupancyGrid> projected, coverage, terrain;
  double explored_m2 = 0.0, covered_m2 = 0.0;
};

class MapperStage {
 public:
  explicit MapperStage(const go2_params::ParamSource& mapper);
  // Inserts the scans and integrates the depth frames (stamp order); true when a
  // layer changed.
  bool process(const std::vector<DeliveredScan>& scans, const std::vector<DeliveredFrame>& frames);
  MapSnapshot snapshot(double t_s);
  // The camera_info the node would receive (depth frames are ignored until set).
  void setIntrinsics(const go2_sim_bullet::CameraIntrinsics& k);
  const go2_mapping::OccupancyMapper& mapper() const { return *mapper_; }

 private:
  void insert(const DeliveredScan& s);
  void integrate(const DeliveredFrame& f);
  std::unique_ptr<go2_mapping::OccupancyMapper> mapper_;
  go2_mapping::PinholeIntrinsics intrinsics_;
  bool have_intrinsics_ = false;
  std::vector<octomap::point3d> points_;
  go2_mapping::CellBox grid_box_;
  bool scan_changed_ = false, coverage_changed_ = false;
  std::vector<std::int8_t> projected_, coverage_, terrain_;
  // The layers as last handed out, shared again while a layer does not change.
  std::shared_ptr<const go2_frontier::OccupancyGrid> projected_grid_, coverage_grid_, terrain_grid_;
  double explored_m2_ = 0.0, covered_m2_ = 0.0;
  std::uint64_t version_ = 0;
  double maps_stamp_s_ = 0.0, coverage_stamp_s_ = 0.0;
};

struct VictimOutput {
  std::vector<TrackReport> tracks;
  std::vector<go2_frontier::VictimCuePoint> cues;
};

class VictimStage {
 public:
  virtual ~VictimStage() = default;
  // go2_victims' detector + tracker over `victims` (victims.yaml names).
  static std::unique_ptr<VictimStage> make(const go2_params::ParamSource& victims,
                                           const go2_sim_bullet::CameraIntrinsics& k);
  virtual VictimOutput process(const std::vector<DeliveredFrame>& frames, double t_s) = 0;
};

// A plan as the controller receives it; stamp_ns is its id.
struct PlanSnapshot {
  std::int64_t stamp_ns = 0;             // 0 = no plan yet
  std::vector<Eigen::Vector2d> poses_m;  // empty = stop
  Eigen::Vector2d look_at_m = Eigen::Vector2d::Zero();
};

struct ControllerOutputSnapshot {
  Twist cmd;
  ControllerReport report;  // plan_id = the plan's stamp_ns
  std::int64_t plan_stamp_ns = 0;
  std::string message;  // the status message (what the controller is doing, why it aborted)
  go2_control::ControllerDiagnostics diag;  // how the command came about (--trace)
};

class PlannerStage {
 public:
  explicit PlannerStage(const go2_params::ParamSource& planner);
  ~PlannerStage();
  double periodS() const { return 1.0 / planner_frequency_hz_; }
  std::map<std::string, double> scorerWeights() const { return weights_; }
  const char* stateName() const;
  // The controller status of k-1 (terminal states of the plan in force count once).
  void onControllerStatus(const ControllerOutputSnapshot& s);
  // One planning cycle at t_s (a `frontiers` message): `plan` becomes the plan in force.
  // Without a map yet no frontiers are computed, but the cycle still reports.
  void cycle(double t_s, const MapSnapshot& maps, const VictimOutput& victims,
             const Eigen::Vector2d& robot_xy, PlanSnapshot& plan, PlannerReport& report);
  // Each cycle then writes one JSON line to `trace` (not owned; nullptr = none).
  void setTrace(std::FILE* trace) { trace_ = trace; }

 private:
  void writeTrace(double t_s, const Eigen::Vector2d& robot_xy,
                  const go2_frontier::MissionStep& step);
  std::FILE* trace_ = nullptr;
  double planner_frequency_hz_ = 1.0;
  std::unique_ptr<pluginlib::ClassLoader<go2_frontier::FrontierScorer>> loader_;
  std::shared_ptr<go2_frontier::FrontierScorer> scorer_;
  std::unique_ptr<go2_frontier::FrontierMission> mission_;
  std::map<std::string, double> weights_;
};

class ControllerStage {
 public:
  ControllerStage(const go2_params::ParamSource& controller, const Eigen::Isometry3d& T_base_lidar);
  ~ControllerStage();
  ControllerOutputSnapshot update(double t_s, const SimBoundary& b, const PlanSnapshot& plan,
                                  const MapSnapshot& maps);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace go2_rescue
