#include "runner_stages.h"

#include <go2_control/controller.h>
#include <go2_control/controller_config.h>
#include <go2_frontier/frontier_planner_config.h>
#include <go2_frontier/frontier_scorer.h>
#include <go2_frontier/scorer_params.h>
#include <go2_mapping/mapper_config.h>
#include <go2_sim_bullet/robot_model.h>
#include <go2_sim_bullet/sim_node_config.h>
#include <go2_victims/victim_config.h>
#include <go2_victims/victim_detector.h>
#include <go2_victims/victim_tracker.h>

#include <pluginlib/class_loader.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace go2_rescue {
namespace {

double yawOf(const Eigen::Matrix3d& R) {
  return std::atan2(R(1, 0), R(0, 0));
}

// The planner writes a path pose's heading with tf2's setRPY(0, 0, yaw), the controller reads
// it back with atan2 over the quaternion: the same arithmetic here.
double yawThroughQuaternion(double yaw) {
  const double half = yaw * 0.5;
  const double z = std::sin(half), w = std::cos(half);
  const double x = 0.0, y = 0.0;
  return std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
}

}  // namespace

Eigen::Matrix3d asPublishedRotation(const Eigen::Isometry3d& T) {
  // go2_sim_bullet's toTransform: Eigen::Quaterniond(R); consumers: normalized, to a matrix.
  const Eigen::Quaterniond q(T.linear());
  return Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized().toRotationMatrix();
}

double asStampS(double t_s) {
  // ros::Time::fromSec, then toSec().
  const double sec = std::floor(t_s);
  const double nsec = std::round((t_s - sec) * 1e9);
  return sec + 1e-9 * nsec;
}

namespace {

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
  // The sim node's own reader: the same names, defaults and checks as the ROS node.
  const go2_sim_bullet::SimNodeConfig nc = go2_sim_bullet::readSimNodeConfig(p);
  const go2_sim_bullet::SimulatorConfig c = go2_sim_bullet::toSimulatorConfig(nc);
  const go2_sim_bullet::SensorSuiteConfig& sc = nc.sensors;
  auto_recover_ = c.auto_recover;
  spawn_seed_ = nc.spawn_seed < 0 ? std::int64_t(scenario.seed) : nc.spawn_seed;
  inputs_ = go2_sim_bullet::SimSensorInputs(nc.sensor_frames);
  lidar_frame_ = nc.sensor_frames.lidar;
  optical_frame_ = nc.sensor_frames.camera_optical;
  sensors_enabled_ = nc.sensors_enabled;

  sim_ = std::make_unique<go2_sim_bullet::Simulator>(
      go2_sim_bullet::RobotModel::fromUrdfString(readFile(urdf_path), urdf_path), scenario.world,
      c);
  spawn_ = go2_sim_bullet::perturbedSpawn(scenario.spawn, std::uint32_t(spawn_seed_));
  sim_->resetRobot(spawn_.x_m, spawn_.y_m, spawn_.yaw_rad);
  suite_ = std::make_unique<go2_sim_bullet::SensorSuite>(scenario.world, sc);
  T_base_lidar_ = sim_->basePose().inverse() * sim_->linkPose(lidar_frame_);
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
  const Eigen::Isometry3d optical = sim_->linkPose(optical_frame_);
  optical_ring_.fill(optical);
}

SimStage::~SimStage() = default;

go2_sim_bullet::CameraIntrinsics SimStage::cameraIntrinsics() const {
  return suite_->camera().intrinsics();
}

void SimStage::fillPose() {
  const Eigen::Isometry3d T = sim_->basePose();
  boundary_.base_pose = {T.translation().x(), T.translation().y(), yawOf(asPublishedRotation(T))};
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
    if (!sensors_enabled_) {
      physics_cpu_s += t1 - t0;
      continue;
    }
    const go2_sim_bullet::SensorInputs in = inputs_.update(*sim_);
    optical_ring_[sim_->stepCount() % kRing] = in.T_map_camera_optical;
    suite_->step(in, outputs_);
    if (outputs_.lidar_ready) {
      DeliveredScan s;
      s.stamp_s = outputs_.lidar_stamp_s;
      s.T_map_lidar = in.T_map_lidar;
      const Eigen::Isometry3d T = sim_->basePose();
      s.R_map_base = asPublishedRotation(T);
      s.base = {T.translation().x(), T.translation().y(), yawOf(s.R_map_base)};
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
  r.collision_count = sim_->collisionCount();
  return r;
}

// --------------------------------------------------------------------------- MapperStage

MapperStage::MapperStage(const go2_params::ParamSource& p) {
  // The node's own reader (go2_mapping::readMapperConfig), so both read the same keys.
  bool filter_ground = false;
  p.getBool("filter_ground", filter_ground);
  if (filter_ground)
    go2_params::fail(p, "filter_ground", "true", "is not supported by the in-process runner");
  const go2_mapping::MapperConfig c = go2_mapping::readMapperConfig(p);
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
  // As the octomap_server in lockstep: projection and terrain go out with scans,
  // coverage with depth frames (all three when the grid grows). A layer that did not
  // change is handed out again (the same grid, no copy).
  const go2_mapping::OccupancyMapper& m = *mapper_;
  const double res = m.resolution();
  const Eigen::Vector2d origin(m.keyToCoord(grid.min_x) - 0.5 * res,
                               m.keyToCoord(grid.min_y) - 0.5 * res);
  // nav_msgs/MapMetaData.resolution is a float32: the graph's consumers read that value.
  const double res_msg = double(float(res));
  const int w = int(grid.width()), h = int(grid.height());
  if (regrid || scan_changed_) {
    maps_stamp_s_ = t_s;
    const go2_mapping::CellBox region = regrid ? grid : chunked(m.lastChangedBox());
    fill(projected_, grid, region, [&](int x, int y) { return m.projected(x, y); });
    fill(terrain_, grid, region, [&](int x, int y) { return m.terrain(x, y); });
    mapper_->clearChangedBox();
    projected_grid_ =
        std::make_shared<const go2_frontier::OccupancyGrid>(w, h, res_msg, origin, projected_);
    terrain_grid_ =
        std::make_shared<const go2_frontier::OccupancyGrid>(w, h, res_msg, origin, terrain_);
    explored_m2_ = knownAreaM2(projected_.data(), projected_.size(), res);
  }
  if (regrid || coverage_changed_) {
    coverage_stamp_s_ = t_s;
    fill(coverage_, grid, regrid ? grid : chunked(m.lastCoverageBox()),
         [&](int x, int y) { return m.coverage(x, y); });
    mapper_->clearCoverageBox();
    coverage_grid_ =
        std::make_shared<const go2_frontier::OccupancyGrid>(w, h, res_msg, origin, coverage_);
    covered_m2_ = cameraCoveredAreaM2(coverage_.data(), coverage_.size(), res);
  }
  scan_changed_ = coverage_changed_ = false;

  s.version = ++version_;
  s.stamp_s = t_s;
  s.maps_stamp_s = maps_stamp_s_;
  s.coverage_stamp_s = coverage_stamp_s_;
  s.projected = projected_grid_;
  s.coverage = coverage_grid_;
  s.terrain = terrain_grid_;
  s.explored_m2 = explored_m2_;
  s.covered_m2 = covered_m2_;
  return s;
}

// --------------------------------------------------------------------------- VictimStage
// go2_victims' detector and tracker, per frame as the victim node: detect, then update
// the tracker with the frame's view; tracks (all) and cues (TENTATIVE tracks with
// their confidence) after every frame.

namespace {

class CoreVictimStage : public VictimStage {
 public:
  CoreVictimStage(const go2_victims::VictimConfig& c, const go2_sim_bullet::CameraIntrinsics& k)
      : detector_(c.detector), tracker_(c.tracker) {
    K_.fx = k.fx;
    K_.fy = k.fy;
    K_.cx = k.cx;
    K_.cy = k.cy;
  }

  VictimOutput process(const std::vector<DeliveredFrame>& frames, double) override {
    for (const DeliveredFrame& f : frames) {
      const int w = f.frame.width, h = f.frame.height;
      const go2_victims::RgbView rgb{f.frame.rgb.data(), std::size_t(3 * w), w, h};
      const go2_victims::DepthView depth{f.frame.depth_m.data(), std::size_t(4 * w), w, h};
      if (detector_.detect(rgb, depth, K_, f.T_map_optical, f.stamp_s, cues_) !=
          go2_victims::FrameStatus::Ok) {
        continue;  // skipped, as the node does (tracks unchanged)
      }
      go2_victims::CameraView view;
      view.depth = depth;
      view.intrinsics = K_;
      view.T_map_camera = f.T_map_optical;
      tracker_.update(cues_, view, f.stamp_s);
    }
    VictimOutput out;
    for (const go2_victims::Track& t : tracker_.tracks()) {
      TrackReport r;
      r.id = t.id;
      r.state = t.state == go2_victims::TrackState::Confirmed  ? TrackState::Confirmed
                : t.state == go2_victims::TrackState::Rejected ? TrackState::Rejected
                                                               : TrackState::Tentative;
      r.x_m = t.position_m.x();
      r.y_m = t.position_m.y();
      out.tracks.push_back(r);
      if (t.state == go2_victims::TrackState::Tentative) {
        go2_frontier::VictimCuePoint c;
        // As the node publishes it (float32 confidence) and the planner reads it.
        c.position_m = t.position_m.head<2>();
        c.confidence = std::clamp(double(float(t.confidence)), 0.0, 1.0);
        out.cues.push_back(c);
      }
    }
    return out;
  }

 private:
  go2_victims::VictimDetector detector_;
  go2_victims::VictimTracker tracker_;
  go2_victims::PinholeIntrinsics K_;
  std::vector<go2_victims::Cue> cues_;
};

}  // namespace

std::unique_ptr<VictimStage> VictimStage::make(const go2_params::ParamSource& p,
                                               const go2_sim_bullet::CameraIntrinsics& k) {
  return std::make_unique<CoreVictimStage>(go2_victims::readVictimConfig(p), k);
}

// -------------------------------------------------------------------------- PlannerStage
// go2_frontier's FrontierMission as the planner node runs it in lockstep: a cycle at every
// multiple of the planning period; the plan in force (ensurePlan) goes out every cycle;
// controller feedback is taken as it comes, replanning waits for the next cycle.

PlannerStage::PlannerStage(const go2_params::ParamSource& p) {
  const go2_frontier::FrontierPlannerConfig c = go2_frontier::readFrontierPlannerConfig(p);
  planner_frequency_hz_ = c.planner_frequency_hz;
  loader_ = std::make_unique<pluginlib::ClassLoader<go2_frontier::FrontierScorer>>(
      "go2_frontier", "go2_frontier::FrontierScorer");
  const std::vector<std::string> declared = loader_->getDeclaredClasses();
  if (std::find(declared.begin(), declared.end(), c.scorer) == declared.end()) {
    std::string list;
    for (const std::string& d : declared)
      list += (list.empty() ? "" : ", ") + d;
    throw std::invalid_argument("scorer '" + c.scorer +
                                "' is not a declared go2_frontier scorer; available: " +
                                (list.empty() ? std::string("(none)") : list));
  }
  try {
    scorer_ = loader_->createSharedInstance(c.scorer);
  } catch (const pluginlib::PluginlibException& e) {
    throw std::runtime_error("scorer '" + c.scorer + "' could not be loaded: " + e.what());
  }
  const std::vector<std::string> unused = go2_frontier::initializeScorer(*scorer_, c.scorer, p);
  if (!unused.empty()) {
    std::string list;
    for (const std::string& u : unused)
      list += (list.empty() ? "" : ", ") + u;
    throw std::invalid_argument("parameters not used by " + c.scorer + " (typo?): " + list);
  }
  const std::string ns = go2_frontier::scorerNamespace(c.scorer);
  for (const std::string& key : p.keys(ns)) {
    double v = 0.0;
    if (p.getDouble(ns + "/" + key, v))
      weights_[key] = v;
  }
  mission_ = std::make_unique<go2_frontier::FrontierMission>(c.core, c.mission, scorer_);
}

PlannerStage::~PlannerStage() {
  mission_.reset();
  scorer_.reset();  // before the loader that owns its library
}

const char* PlannerStage::stateName() const {
  return go2_frontier::toString(mission_->state());
}

void PlannerStage::onControllerStatus(const ControllerOutputSnapshot& s) {
  mission_->onControllerStatus(go2_frontier::ControllerState(int(s.report.state)), s.plan_stamp_ns);
}

void PlannerStage::cycle(double t_s, const MapSnapshot& maps, const VictimOutput& victims,
                         const Eigen::Vector2d& robot_xy, PlanSnapshot& plan,
                         PlannerReport& report) {
  report = PlannerReport();
  if (maps.projected) {
    go2_frontier::CycleInput in;
    in.map = maps.projected.get();
    in.coverage = maps.coverage.get();
    in.terrain = maps.terrain.get();
    in.cues = victims.cues;
    in.robot_m = robot_xy;
    in.now_s = t_s;
    const go2_frontier::MissionStep step = mission_->step(in);
    if (trace_)
      writeTrace(t_s, robot_xy, step);
    report.exploration_finished = step.exploration_finished;
    if (step.cycle.selected >= 0) {
      const auto& g = step.cycle.candidates[std::size_t(step.cycle.selected)].cluster.goal_m;
      report.has_goal = true;
      report.goal_changed = step.switch_reason != go2_frontier::GoalSwitchReason::kNone;
      report.goal_x_m = g.x();
      report.goal_y_m = g.y();
    }
  }
  const go2_frontier::Plan& p = mission_->ensurePlan(t_s);
  if (p.stamp_ns != plan.stamp_ns) {
    plan.stamp_ns = p.stamp_ns;
    plan.poses_m = p.poses_m;
    plan.look_at_m = p.look_at_m;
  }
}

void PlannerStage::writeTrace(double t_s, const Eigen::Vector2d& robot_xy,
                              const go2_frontier::MissionStep& step) {
  const go2_frontier::CycleResult& c = step.cycle;
  std::fprintf(
      trace_,
      "{\"t\": %.2f, \"planner\": \"%s\", \"robot\": [%.2f, %.2f], \"clusters\": %d, "
      "\"unreachable_dropped\": %d, \"open_unreachable\": %d, \"held\": %d, "
      "\"switch\": \"%s\", \"new_plan\": %s, \"astar_failed\": %s, \"plan_length_m\": %.2f",
      t_s, go2_frontier::toString(step.state), robot_xy.x(), robot_xy.y(), c.clusters_found,
      c.unreachable_dropped, c.open_unreachable, c.held, go2_frontier::toString(step.switch_reason),
      step.new_plan ? "true" : "false", step.astar_failed ? "true" : "false", step.plan.length_m);
  if (c.selected >= 0) {
    const auto& g = c.candidates[std::size_t(c.selected)].cluster.goal_m;
    std::fprintf(trace_, ", \"goal\": [%.2f, %.2f]", g.x(), g.y());
  }
  if (c.blacklist_cleared)
    std::fputs(", \"blacklist_cleared\": true", trace_);
  if (c.abort_withdrawn)
    std::fputs(", \"abort_withdrawn\": true", trace_);
  if (step.blocked_lifted > 0)
    std::fprintf(trace_, ", \"blocked_lifted\": %d", step.blocked_lifted);
  if (step.unreachable_left > 0)
    std::fprintf(trace_, ", \"unreachable_left\": %d", step.unreachable_left);
  std::fputs(", \"candidates\": [", trace_);
  for (std::size_t i = 0; i < c.candidates.size(); ++i) {
    const go2_frontier::FrontierCandidate& f = c.candidates[i];
    std::fprintf(trace_, "%s[%.2f, %.2f, %.3f, %.1f, %d, %.2f, %.2f, %zu%s%s%s]", i ? ", " : "",
                 f.cluster.goal_m.x(), f.cluster.goal_m.y(), f.score, f.features.travel_cost_m,
                 f.unreachable_cycles, f.cluster.centroid_m.x(), f.cluster.centroid_m.y(),
                 f.cluster.cells.size(), f.reachable ? "" : ", \"unreachable\"",
                 f.blacklisted ? ", \"blacklisted\"" : "", f.suppressed ? ", \"suppressed\"" : "");
  }
  std::fputs("], \"blocked\": [", trace_);
  const std::vector<go2_frontier::BlockedSpot>& bl = mission_->blockedSpots();
  for (std::size_t i = 0; i < bl.size(); ++i)
    std::fprintf(trace_, "%s[%.2f, %.2f, %.0f]", i ? ", " : "", bl[i].centre_m.x(),
                 bl[i].centre_m.y(), bl[i].until_s);
  std::fputs("]}\n", trace_);
}

// ----------------------------------------------------------------------- ControllerStage
// The go2_control core, fed what the ROS controller node receives: odom (pose, twist),
// `points` in the base frame with the base pose of their stamp, projected_map,
// terrain_map and the plan (stamp = id, poses with the planner's headings).

namespace {

std::shared_ptr<const go2_control::Grid2D> toGrid2D(const go2_frontier::OccupancyGrid& g,
                                                    double stamp_s) {
  auto out = std::make_shared<go2_control::Grid2D>();
  out->stamp_ns = std::llround(stamp_s * 1e9);
  out->frame_id = "map";
  out->origin_x_m = g.origin_m().x();
  out->origin_y_m = g.origin_m().y();
  out->resolution_m = g.resolution_m();
  out->width = g.width();
  out->height = g.height();
  out->data = g.data();
  return out;
}

}  // namespace

struct ControllerStage::Impl {
  explicit Impl(const go2_control::ControllerConfig& c) : controller(c) {}
  go2_control::Controller controller;
  Eigen::Isometry3d T_base_lidar = Eigen::Isometry3d::Identity();
  std::shared_ptr<const go2_control::ObstacleScan> scan;
  std::shared_ptr<const go2_control::Grid2D> occupancy, terrain;
  // The mapper's grids the controller's were made from (a snapshot of depth frames
  // alone hands out the same projection and terrain: nothing to convert). Held, so
  // that a new grid cannot reuse the address.
  std::shared_ptr<const go2_frontier::OccupancyGrid> occupancy_src, terrain_src;
  std::shared_ptr<const go2_control::Plan> plan;
};

ControllerStage::ControllerStage(const go2_params::ParamSource& p,
                                 const Eigen::Isometry3d& T_base_lidar)
    : impl_(std::make_unique<Impl>(go2_control::readControllerConfig(p))) {
  impl_->T_base_lidar = T_base_lidar;
}

ControllerStage::~ControllerStage() = default;

ControllerOutputSnapshot ControllerStage::update(double t_s, const SimBoundary& b,
                                                 const PlanSnapshot& plan,
                                                 const MapSnapshot& maps) {
  Impl& c = *impl_;
  if (!b.scans.empty()) {  // the latest scan delivered up to t_k
    const DeliveredScan& s = b.scans.back();
    auto scan = std::make_shared<go2_control::ObstacleScan>();
    scan->stamp_ns = std::llround(s.stamp_s * 1e9);
    scan->base_pose = {s.base.x_m, s.base.y_m, s.base.yaw_rad};
    scan->points.resize(s.points.size());
    // The base frame levelled (roll and pitch of the trunk removed), as the controller node
    // does (and with its arithmetic): a pitching trunk must not see the floor as an obstacle.
    const Eigen::Matrix3d tilt =
        Eigen::AngleAxisd(-s.base.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
        s.R_map_base;
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();  // base -> lidar, as tf carries it
    T.translation() = c.T_base_lidar.translation();
    T.linear() = asPublishedRotation(c.T_base_lidar);
    T.linear() = tilt * T.linear();
    T.translation() = tilt * T.translation();
    for (std::size_t i = 0; i < s.points.size(); ++i) {
      const go2_sim_bullet::LidarPoint& p = s.points[i];
      const Eigen::Vector3d q = T * Eigen::Vector3d(p.x, p.y, p.z);
      scan->points[i] = {static_cast<float>(q.x()), static_cast<float>(q.y()),
                         static_cast<float>(q.z()), p.intensity};
    }
    c.scan = std::move(scan);
  }
  if (maps.projected != c.occupancy_src) {
    c.occupancy_src = maps.projected;
    c.occupancy = maps.projected ? toGrid2D(*maps.projected, maps.maps_stamp_s) : nullptr;
  }
  if (maps.terrain != c.terrain_src) {
    c.terrain_src = maps.terrain;
    c.terrain = maps.terrain ? toGrid2D(*maps.terrain, maps.maps_stamp_s) : nullptr;
  }
  if (plan.stamp_ns != 0 && (!c.plan || c.plan->stamp_ns != plan.stamp_ns)) {
    auto p = std::make_shared<go2_control::Plan>();
    p->stamp_ns = plan.stamp_ns;
    p->seq = 0;  // the stamp is the plan's id
    p->frame_id = "map";
    p->poses.resize(plan.poses_m.size());
    for (std::size_t i = 0; i < plan.poses_m.size(); ++i) {
      // Along the path; the last pose faces the frontier (as the planner node writes it).
      const Eigen::Vector2d d = i + 1 < plan.poses_m.size()
                                    ? Eigen::Vector2d(plan.poses_m[i + 1] - plan.poses_m[i])
                                    : Eigen::Vector2d(plan.look_at_m - plan.poses_m[i]);
      p->poses[i] = {plan.poses_m[i].x(), plan.poses_m[i].y(),
                     yawThroughQuaternion(d.squaredNorm() > 0.0 ? std::atan2(d.y(), d.x()) : 0.0)};
    }
    c.plan = std::move(p);
  }
  go2_control::ControllerInput in;
  in.time_s = asStampS(t_s);
  in.pose = {b.base_pose.x_m, b.base_pose.y_m, b.base_pose.yaw_rad};
  in.velocity = {b.base_twist.vx_mps, b.base_twist.vy_mps, b.base_twist.wz_radps};
  in.scan = c.scan;
  in.occupancy = c.occupancy;
  in.terrain = c.terrain;
  in.plan = c.plan;
  const go2_control::ControllerOutput o = c.controller.update(in);
  ControllerOutputSnapshot out;
  out.cmd = {o.cmd.vx_mps, o.cmd.vy_mps, o.cmd.wz_radps};
  out.plan_stamp_ns = o.status.plan_stamp_ns;
  out.report.state = ControllerState(int(o.status.state));
  out.report.plan_id = std::uint64_t(o.status.plan_stamp_ns);
  out.message = o.status.message;
  out.diag = o.diag;
  return out;
}

}  // namespace go2_rescue
