#include "runner_stages.h"

#include <go2_frontier/frontier_scorer.h>
#include <go2_frontier/scorer_params.h>
#include <go2_sim_bullet/robot_model.h>
#include <go2_sim_bullet/sensor_suite_params.h>

#include <pluginlib/class_loader.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace go2_rescue {
namespace {

double yawOf(const Eigen::Isometry3d& T) {
  const Eigen::Matrix3d R = T.rotation();
  return std::atan2(R(1, 0), R(0, 0));
}

// go2_sim_bullet's own sensor parameter reader takes its SensorParamSource; this
// forwards it to the go2_params tree.
class SensorParams : public go2_sim_bullet::SensorParamSource {
 public:
  explicit SensorParams(const go2_params::ParamSource& p) : p_(p) {}
  bool getDouble(const std::string& n, double& v) const override { return p_.getDouble(n, v); }
  bool getInt(const std::string& n, int& v) const override { return p_.getInt(n, v); }
  bool getBool(const std::string& n, bool& v) const override { return p_.getBool(n, v); }
  bool getString(const std::string& n, std::string& v) const override { return p_.getString(n, v); }

 private:
  const go2_params::ParamSource& p_;
};

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  if (!in)
    throw std::invalid_argument(path + ": cannot read the robot URDF");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

int floorDiv(int a, int b) {
  return a >= 0 ? a / b : -((-a + b - 1) / b);
}

// The octomap_server's published grids grow in chunks of 32 cells.
go2_mapping::CellBox chunked(const go2_mapping::CellBox& b) {
  constexpr int kChunk = 32;
  go2_mapping::CellBox c;
  if (b.empty())
    return c;
  c.min_x = floorDiv(b.min_x, kChunk) * kChunk;
  c.min_y = floorDiv(b.min_y, kChunk) * kChunk;
  c.max_x = (floorDiv(b.max_x, kChunk) + 1) * kChunk - 1;
  c.max_y = (floorDiv(b.max_y, kChunk) + 1) * kChunk - 1;
  return c;
}

template <typename F>
void fill(std::vector<std::int8_t>& data, const go2_mapping::CellBox& grid,
          const go2_mapping::CellBox& region, F value) {
  const go2_mapping::CellBox r = region.intersected(grid);
  if (r.empty())
    return;
  const long w = grid.width();
  for (int y = r.min_y; y <= r.max_y; ++y) {
    std::int8_t* row = &data[std::size_t((y - grid.min_y) * w)];
    for (int x = r.min_x; x <= r.max_x; ++x)
      row[x - grid.min_x] = value(x, y);
  }
}

}  // namespace

// ------------------------------------------------------------------------------ SimStage

SimStage::SimStage(const go2_sim_bullet::Scenario& scenario, const go2_params::ParamSource& p,
                   const std::string& urdf_path) {
  using go2_params::readInRange;
  using go2_params::readPositive;
  go2_sim_bullet::SimulatorConfig c;
  double physics_rate_hz = 1000.0, control_rate_hz = 500.0, fall_tilt_deg = 40.0;
  readPositive(p, "physics_rate_hz", physics_rate_hz);
  readPositive(p, "control_rate_hz", control_rate_hz);
  c.physics_dt_s = 1.0 / physics_rate_hz;
  c.control_decimation = int(std::lround(physics_rate_hz / control_rate_hz));
  if (c.control_decimation < 1 ||
      std::abs(c.control_decimation * control_rate_hz - physics_rate_hz) > 1e-6) {
    go2_params::fail(p, "control_rate_hz", std::to_string(control_rate_hz),
                     "must divide physics_rate_hz");
  }
  readInRange(p, "solver_iterations", c.solver_iterations, 1, 1000);
  go2_params::readBool(p, "auto_recover", c.auto_recover);
  readPositive(p, "recover_delay_s", c.recover_delay_s);
  readInRange(p, "fall_tilt_deg", fall_tilt_deg, 1.0, 89.0);
  c.fall_tilt_rad = fall_tilt_deg * M_PI / 180.0;
  readPositive(p, "max_vx_mps", c.trot.max_vx_mps);
  readPositive(p, "max_vy_mps", c.trot.max_vy_mps);
  readPositive(p, "max_wz_radps", c.trot.max_wz_radps);
  go2_params::readBool(p, "rigid_base", c.rigid_base);
  auto_recover_ = c.auto_recover;
  int spawn_seed = -1;
  p.getInt("spawn_seed", spawn_seed);
  spawn_seed_ = spawn_seed < 0 ? std::int64_t(scenario.seed) : spawn_seed;
  go2_sim_bullet::SensorSuiteConfig sc = go2_sim_bullet::readSensorSuiteConfig(SensorParams(p));

  sim_ = std::make_unique<go2_sim_bullet::Simulator>(
      go2_sim_bullet::RobotModel::fromUrdfString(readFile(urdf_path), urdf_path), scenario.world,
      c);
  spawn_ = go2_sim_bullet::perturbedSpawn(scenario.spawn, std::uint32_t(spawn_seed_));
  sim_->resetRobot(spawn_.x_m, spawn_.y_m, spawn_.yaw_rad);
  suite_ = std::make_unique<go2_sim_bullet::SensorSuite>(scenario.world, sc);
  T_base_lidar_ = sim_->basePose().inverse() * sim_->linkPose("lidar_link");
  mode_.lockstep = true;
  mode_.rtf = 0.0;
  mode_.rigid_base = c.rigid_base;
  mode_.faults = sc.lidar_faults.dropout_probability > 0 ||
                 sc.camera_faults.dropout_probability > 0 ||
                 sc.imu_faults.dropout_probability > 0 || sc.lidar_faults.stall_duration_s > 0 ||
                 sc.camera_faults.stall_duration_s > 0 || sc.imu_faults.stall_duration_s > 0;
  mode_.odom_drift = sc.odom_drift.enabled;
  boundary_.t_s = sim_->timeS();
  fillPose();
  const Eigen::Isometry3d optical = sim_->linkPose("camera_optical_frame");
  optical_ring_.fill(optical);
}

SimStage::~SimStage() = default;

go2_sim_bullet::CameraIntrinsics SimStage::cameraIntrinsics() const {
  return suite_->camera().intrinsics();
}

void SimStage::fillPose() {
  const Eigen::Isometry3d T = sim_->basePose();
  boundary_.base_pose = {T.translation().x(), T.translation().y(), yawOf(T)};
  boundary_.base_xy = T.translation().head<2>();
  const Eigen::Vector3d v = sim_->baseLinearVelocity();
  boundary_.base_twist = {v.x(), v.y(), sim_->baseAngularVelocity().z()};
}

void SimStage::runPeriod(const Twist& cmd, int steps, double& physics_cpu_s,
                         double& sensors_cpu_s) {
  auto cpu = [] {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
  };
  // Recycle the frames the components have read.
  for (DeliveredFrame& f : boundary_.frames)
    frame_pool_.push_back(std::move(f));
  boundary_.frames.clear();
  boundary_.scans.clear();
  sim_->setCmdVel(cmd.vx_mps, cmd.vy_mps, cmd.wz_radps);
  const double dt = sim_->config().physics_dt_s;
  for (int i = 0; i < steps; ++i) {
    const double t0 = cpu();
    sim_->step();
    const double t1 = cpu();
    const go2_sim_bullet::SensorInputs in = inputs_.update(*sim_);
    optical_ring_[sim_->stepCount() % kRing] = in.T_map_camera_optical;
    suite_->step(in, outputs_);
    if (outputs_.lidar_ready) {
      DeliveredScan s;
      s.stamp_s = outputs_.lidar_stamp_s;
      s.T_map_lidar = in.T_map_lidar;
      const Eigen::Isometry3d T = sim_->basePose();
      s.base = {T.translation().x(), T.translation().y(), yawOf(T)};
      s.points = outputs_.scan.points;
      boundary_.scans.push_back(std::move(s));
    }
    if (outputs_.camera_ready) {
      DeliveredFrame f;
      if (!frame_pool_.empty()) {
        f = std::move(frame_pool_.back());
        frame_pool_.pop_back();
      }
      f.stamp_s = outputs_.camera_stamp_s;
      // Rendered at the physics step of its stamp (sample times are multiples of dt).
      const auto step = std::uint64_t(std::llround(f.stamp_s / dt));
      f.T_map_optical = optical_ring_[step % kRing];
      std::swap(f.frame, outputs_.frame);
      boundary_.frames.push_back(std::move(f));
    }
    sensors_cpu_s += cpu() - t1;
    physics_cpu_s += t1 - t0;
  }
  boundary_.t_s = sim_->timeS();
  fillPose();
}

SimReport SimStage::status() const {
  SimReport r;
  const auto s = sim_->state();
  r.fallen = s == go2_sim_bullet::LocomotionState::Fallen ||
             s == go2_sim_bullet::LocomotionState::Recovering;
  r.fallen_without_recovery = s == go2_sim_bullet::LocomotionState::Fallen && !auto_recover_;
  r.fall_count = sim_->fallCount();
  r.collision_count = 0;  // the simulator core has no collision counter
  return r;
}

// --------------------------------------------------------------------------- MapperStage

MapperStage::MapperStage(const go2_params::ParamSource& p) {
  go2_mapping::MapperConfig c;
  go2_mapping::OccupancyConfig& o = c.occupancy;
  p.getDouble("resolution", o.resolution_m);
  p.getDouble("sensor_model/hit", o.prob_hit);
  p.getDouble("sensor_model/miss", o.prob_miss);
  p.getDouble("sensor_model/min", o.clamp_min);
  p.getDouble("sensor_model/max", o.clamp_max);
  p.getDouble("sensor_model/max_range", o.max_range_m);
  p.getDouble("pointcloud_min_z", o.pointcloud_min_z_m);
  p.getDouble("pointcloud_max_z", o.pointcloud_max_z_m);
  p.getDouble("occupancy_min_z", o.occupancy_min_z_m);
  p.getDouble("occupancy_max_z", o.occupancy_max_z_m);
  go2_mapping::TerrainConfig& t = c.terrain;
  p.getDouble("terrain/min_z", t.min_z_m);
  p.getDouble("terrain/max_z", t.max_z_m);
  p.getDouble("terrain/step_free_m", t.step_free_m);
  p.getDouble("terrain/step_max_m", t.step_max_m);
  p.getDouble("terrain/rough_free_m", t.rough_free_m);
  p.getDouble("terrain/rough_max_m", t.rough_max_m);
  p.getDouble("terrain/slope_free_deg", t.slope_free_deg);
  p.getDouble("terrain/slope_max_deg", t.slope_max_deg);
  go2_mapping::CoverageConfig& v = c.coverage;
  p.getDouble("coverage/max_range_m", v.max_range_m);
  p.getDouble("coverage/min_range_m", v.min_range_m);
  p.getInt("coverage/saturation_count", v.saturation_count);
  p.getInt("coverage/pixel_stride", v.pixel_stride);
  p.getBool("coverage/count_ray_cells", v.count_ray_cells);
  bool filter_ground = false;
  p.getBool("filter_ground", filter_ground);
  if (filter_ground)
    go2_params::fail(p, "filter_ground", "true", "is not supported by the in-process runner");
  try {
    c.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(p.fullName("") + e.what());
  }
  mapper_ = std::make_unique<go2_mapping::OccupancyMapper>(c);
}

void MapperStage::setIntrinsics(const go2_sim_bullet::CameraIntrinsics& k) {
  intrinsics_.fx = k.fx;
  intrinsics_.fy = k.fy;
  intrinsics_.cx = k.cx;
  intrinsics_.cy = k.cy;
  intrinsics_.width = k.width;
  intrinsics_.height = k.height;
  have_intrinsics_ = k.fx > 0 && k.fy > 0;
}

void MapperStage::insert(const DeliveredScan& s) {
  // As go2_mapping's octomap_server: points into the map frame (float), the sensor
  // origin, then the mapper's own z band and range handling.
  points_.resize(s.points.size());
  const Eigen::Matrix3f R = s.T_map_lidar.linear().cast<float>();
  const Eigen::Vector3f t = s.T_map_lidar.translation().cast<float>();
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    const go2_sim_bullet::LidarPoint& p = s.points[i];
    const Eigen::Vector3f q = R * Eigen::Vector3f(p.x, p.y, p.z) + t;
    points_[i] = octomap::point3d(q.x(), q.y(), q.z());
  }
  const octomap::point3d origin(t.x(), t.y(), t.z());
  go2_mapping::ScanUpdate update;
  update.insert = mapper_->insertVoxels(origin, points_, nullptr);
  mapper_->updateLayers(&update);
  scan_changed_ = true;
}

void MapperStage::integrate(const DeliveredFrame& f) {
  if (!have_intrinsics_ || f.frame.width != intrinsics_.width ||
      f.frame.height != intrinsics_.height) {
    return;
  }
  mapper_->integrateDepth(f.frame.depth_m.data(), f.frame.width, intrinsics_, f.T_map_optical);
  coverage_changed_ = true;
}

bool MapperStage::process(const std::vector<DeliveredScan>& scans,
                          const std::vector<DeliveredFrame>& frames) {
  // Stamp order; on equal stamps the scan first.
  std::size_t i = 0, j = 0;
  while (i < scans.size() || j < frames.size()) {
    if (j >= frames.size() || (i < scans.size() && scans[i].stamp_s <= frames[j].stamp_s))
      insert(scans[i++]);
    else
      integrate(frames[j++]);
  }
  return !scans.empty() || (!frames.empty() && have_intrinsics_);
}

MapSnapshot MapperStage::snapshot(double t_s) {
  MapSnapshot s;
  const go2_mapping::CellBox grid = chunked(mapper_->extent());
  if (grid.empty()) {
    scan_changed_ = coverage_changed_ = false;
    return s;
  }
  const bool regrid = grid.min_x != grid_box_.min_x || grid.min_y != grid_box_.min_y ||
                      grid.max_x != grid_box_.max_x || grid.max_y != grid_box_.max_y;
  const std::size_t n = std::size_t(grid.width() * grid.height());
  if (regrid) {
    grid_box_ = grid;
    projected_.assign(n, -1);
    coverage_.assign(n, -1);
    terrain_.assign(n, -1);
  }
  const go2_mapping::OccupancyMapper& m = *mapper_;
  if (regrid || scan_changed_) {
    const go2_mapping::CellBox region = regrid ? grid : chunked(m.lastChangedBox());
    fill(projected_, grid, region, [&](int x, int y) { return m.projected(x, y); });
    fill(terrain_, grid, region, [&](int x, int y) { return m.terrain(x, y); });
  }
  // Coverage values depend on the projection (unknown stays -1): refill where either changed.
  fill(coverage_, grid, regrid ? grid : chunked(m.lastCoverageBox()),
       [&](int x, int y) { return m.coverage(x, y); });
  if (!regrid && scan_changed_) {
    fill(coverage_, grid, chunked(m.lastChangedBox()),
         [&](int x, int y) { return m.coverage(x, y); });
  }
  mapper_->clearCoverageBox();
  if (regrid || scan_changed_)
    mapper_->clearChangedBox();
  scan_changed_ = coverage_changed_ = false;

  const double res = m.resolution();
  const Eigen::Vector2d origin(m.keyToCoord(grid.min_x) - 0.5 * res,
                               m.keyToCoord(grid.min_y) - 0.5 * res);
  const int w = int(grid.width()), h = int(grid.height());
  s.version = ++version_;
  s.stamp_s = t_s;
  s.projected = std::make_shared<const go2_frontier::OccupancyGrid>(w, h, res, origin, projected_);
  s.coverage = std::make_shared<const go2_frontier::OccupancyGrid>(w, h, res, origin, coverage_);
  s.terrain = std::make_shared<const go2_frontier::OccupancyGrid>(w, h, res, origin, terrain_);
  s.explored_m2 = knownAreaM2(projected_.data(), projected_.size(), res);
  s.covered_m2 = cameraCoveredAreaM2(coverage_.data(), coverage_.size(), res);
  return s;
}

// --------------------------------------------------------------------------- VictimStage

std::unique_ptr<VictimStage> VictimStage::make(const go2_params::ParamSource&,
                                               const go2_sim_bullet::CameraIntrinsics&) {
  return nullptr;  // the victim core has not landed in this build
}

// -------------------------------------------------------------------------- PlannerStage

PlannerStage::PlannerStage(const go2_params::ParamSource& p) {
  go2_params::readPositive(p, "planner_frequency", planner_frequency_hz_);
  go2_params::readInRange(p, "finished_after_cycles", finished_after_cycles_, 1, 1000);
  go2_params::readNonNegative(p, "goal_replan_shift_m", goal_replan_shift_m_);
  go2_frontier::FrontierPlannerParams core;
  double progress_timeout_s = 30.0;
  go2_params::readNonNegative(p, "progress_timeout", progress_timeout_s);
  core.selector.progress_timeout_s = progress_timeout_s;
  go2_params::readNonNegative(p, "robot_radius_m", core.planner.robot_radius_m);

  std::string scorer_name;
  go2_params::readNonEmpty(p, "scorer", scorer_name);
  loader_ = std::make_unique<pluginlib::ClassLoader<go2_frontier::FrontierScorer>>(
      "go2_frontier", "go2_frontier::FrontierScorer");
  const std::vector<std::string> declared = loader_->getDeclaredClasses();
  if (std::find(declared.begin(), declared.end(), scorer_name) == declared.end()) {
    std::string list;
    for (const std::string& d : declared)
      list += (list.empty() ? "" : ", ") + d;
    throw std::invalid_argument("scorer '" + scorer_name +
                                "' is not a declared go2_frontier scorer; available: " +
                                (list.empty() ? std::string("(none)") : list));
  }
  try {
    scorer_ = loader_->createSharedInstance(scorer_name);
  } catch (const pluginlib::PluginlibException& e) {
    throw std::runtime_error("scorer '" + scorer_name + "' could not be loaded: " + e.what());
  }
  const auto slash = scorer_name.rfind('/');
  const std::string ns = slash == std::string::npos ? scorer_name : scorer_name.substr(slash + 1);
  go2_frontier::ScorerParams sp(p.fullName(ns));
  for (const std::string& key : p.keys(ns)) {
    double v = 0.0;
    if (!p.getDouble(ns + "/" + key, v))
      continue;
    sp.set(key, v);
    weights_[key] = v;
  }
  scorer_->initialize(ns, sp);
  core_ = std::make_unique<go2_frontier::FrontierPlannerCore>(core, scorer_);
}

PlannerStage::~PlannerStage() {
  core_.reset();
  scorer_.reset();  // before the loader that owns its library
}

const char* PlannerStage::stateName() const {
  return state_;
}

bool PlannerStage::onControllerStatus(const ControllerOutputSnapshot& s) {
  if (plan_stamp_ns_ == 0 || s.plan_stamp_ns != plan_stamp_ns_ ||
      handled_stamp_ns_ == plan_stamp_ns_) {
    return false;
  }
  if (s.report.state == ControllerState::Reached) {
    handled_stamp_ns_ = plan_stamp_ns_;
    if (!finished_)
      core_->selector().reportReached();
    force_plan_ = true;
    return true;
  }
  if (s.report.state == ControllerState::Aborted) {
    handled_stamp_ns_ = plan_stamp_ns_;
    if (!finished_)
      core_->selector().reportAborted();
    force_plan_ = true;
    return true;
  }
  return false;
}

void PlannerStage::makePlan(double t_s, const std::vector<Eigen::Vector2d>& poses,
                            const Eigen::Vector2d& look_at, PlanSnapshot& plan) {
  std::int64_t stamp = std::llround(t_s * 1e9);
  if (stamp <= plan_stamp_ns_)
    stamp = plan_stamp_ns_ + 1;
  plan_stamp_ns_ = stamp;
  plan.stamp_ns = stamp;
  plan.seq = plan_count_++;
  plan.poses_m = poses;
  plan.look_at_m = look_at;
}

bool PlannerStage::cycle(double t_s, const MapSnapshot& maps, const VictimOutput& victims,
                         const Eigen::Vector2d& robot_xy, PlanSnapshot& plan,
                         PlannerReport& report) {
  if (!maps.projected)
    return false;
  go2_frontier::CycleInput in;
  in.map = maps.projected.get();
  in.coverage = maps.coverage.get();
  in.terrain = maps.terrain.get();
  in.cues = victims.cues;
  in.robot_m = robot_xy;
  in.now_s = t_s;
  const go2_frontier::CycleResult r = core_->runCycle(in);
  using Status = go2_frontier::CycleResult::Status;
  switch (r.status) {
    case Status::kRobotBlocked:
      state_ = "robot blocked";
      break;
    case Status::kNoFrontier:
      state_ = finished_ ? "finished" : "no frontier";
      if (!finished_ && ++no_frontier_cycles_ >= finished_after_cycles_) {
        finished_ = true;
        state_ = "finished";
        has_goal_plan_ = false;
        makePlan(t_s, {}, robot_xy, plan);  // stop
      }
      break;
    case Status::kGoalSelected: {
      state_ = "exploring";
      no_frontier_cycles_ = 0;
      finished_ = false;
      const go2_frontier::FrontierCandidate& sel = r.candidates[std::size_t(r.selected)];
      const bool moved =
          has_goal_plan_ && (sel.cluster.goal_m - published_goal_m_).norm() > goal_replan_shift_m_;
      if ((force_plan_ || r.goal_changed || !has_goal_plan_ || moved) && !r.plan_m.empty()) {
        makePlan(t_s, r.plan_m, sel.cluster.centroid_m, plan);
        published_goal_m_ = sel.cluster.goal_m;
        has_goal_plan_ = true;
        force_plan_ = false;
      }
      report.has_goal = true;
      report.goal_changed = r.goal_changed;
      report.goal_x_m = sel.cluster.goal_m.x();
      report.goal_y_m = sel.cluster.goal_m.y();
      break;
    }
  }
  report.exploration_finished = finished_;
  return true;
}

// ----------------------------------------------------------------------- ControllerStage
// Placeholder until the go2_control core lands: pure pursuit along the plan at 0.4 m/s.

struct ControllerStage::Impl {
  std::int64_t plan_stamp_ns = 0;
  std::vector<Eigen::Vector2d> path;
  std::size_t progress = 0;
  ControllerState state = ControllerState::Idle;
  double best_remaining_m = 0.0, progress_t_s = 0.0;
};

ControllerStage::ControllerStage(const go2_params::ParamSource&, const Eigen::Isometry3d&)
    : impl_(std::make_unique<Impl>()) {}

ControllerStage::~ControllerStage() = default;

ControllerOutputSnapshot ControllerStage::update(double t_s, const SimBoundary& b,
                                                 const PlanSnapshot& plan, const MapSnapshot&) {
  Impl& c = *impl_;
  ControllerOutputSnapshot out;
  if (plan.stamp_ns != c.plan_stamp_ns) {
    c.plan_stamp_ns = plan.stamp_ns;
    c.path = plan.poses_m;
    c.progress = 0;
    c.state = c.path.empty() ? ControllerState::Idle : ControllerState::Active;
    c.best_remaining_m = 1e9;
    c.progress_t_s = t_s;
  }
  if (c.state == ControllerState::Active) {
    const Eigen::Vector2d p = b.base_xy;
    while (c.progress + 1 < c.path.size() &&
           (c.path[c.progress + 1] - p).norm() <= (c.path[c.progress] - p).norm() + 0.05) {
      ++c.progress;
    }
    const double remaining = (c.path.back() - p).norm();
    if (remaining < c.best_remaining_m - 0.2) {
      c.best_remaining_m = remaining;
      c.progress_t_s = t_s;
    }
    if (remaining < 0.3) {
      c.state = ControllerState::Reached;
    } else if (t_s - c.progress_t_s > 20.0) {
      c.state = ControllerState::Aborted;
    } else {
      std::size_t look = c.progress;
      while (look + 1 < c.path.size() && (c.path[look] - p).norm() < 0.6)
        ++look;
      const Eigen::Vector2d d = c.path[look] - p;
      double err = std::atan2(d.y(), d.x()) - b.base_pose.yaw_rad;
      err = std::atan2(std::sin(err), std::cos(err));
      out.cmd.wz_radps = std::clamp(2.0 * err, -1.0, 1.0);
      out.cmd.vx_mps = std::abs(err) > 0.8 ? 0.0 : 0.4 * std::cos(err);
    }
  }
  out.plan_stamp_ns = c.plan_stamp_ns;
  out.report.state = c.state;
  out.report.plan_id = std::uint64_t(c.plan_stamp_ns);
  return out;
}

}  // namespace go2_rescue
