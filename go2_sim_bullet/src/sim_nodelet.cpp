#include "go2_sim_bullet/sim_nodelet.h"

#include "go2_sim_bullet/scenario_loader.h"

#include <go2_msgs/SimStatus.h>
#include <go2_msgs/VictimArray.h>
#include <nav_msgs/Odometry.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/JointState.h>
#include <pluginlib/class_list_macros.hpp>

#include <boost/make_shared.hpp>

#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace go2_sim_bullet {
namespace {

// Reads ~name (default def) and checks it; throws naming the parameter.
template <typename T, typename Check>
T param(ros::NodeHandle& pnh, const std::string& name, const T& def, Check ok,
        const std::string& rule) {
  T v = def;
  pnh.param(name, v, def);
  if (!ok(v)) {
    std::ostringstream s;
    s << "parameter ~" << name << " = " << v << ": " << rule;
    throw std::runtime_error(s.str());
  }
  return v;
}

bool positive(double v) {
  return std::isfinite(v) && v > 0.0;
}

geometry_msgs::Transform toTransform(const Eigen::Isometry3d& p) {
  geometry_msgs::Transform t;
  t.translation.x = p.translation().x();
  t.translation.y = p.translation().y();
  t.translation.z = p.translation().z();
  const Eigen::Quaterniond q(p.linear());
  t.rotation.x = q.x();
  t.rotation.y = q.y();
  t.rotation.z = q.z();
  t.rotation.w = q.w();
  return t;
}

uint8_t toMsgState(LocomotionState s) {
  switch (s) {
    case LocomotionState::Standing:
      return go2_msgs::SimStatus::STANDING;
    case LocomotionState::Walking:
      return go2_msgs::SimStatus::WALKING;
    case LocomotionState::Sitting:
      return go2_msgs::SimStatus::SITTING;
    case LocomotionState::Fallen:
      return go2_msgs::SimStatus::FALLEN;
    case LocomotionState::Recovering:
      return go2_msgs::SimStatus::RECOVERING;
  }
  return go2_msgs::SimStatus::STANDING;
}

}  // namespace

SimNodelet::~SimNodelet() {
  running_ = false;
  if (thread_.joinable()) {
    thread_.join();
  }
}

void SimNodelet::addHook(std::shared_ptr<SimStepHook> hook) {
  std::lock_guard<std::mutex> lock(mutex_);
  hooks_.push_back(std::move(hook));
}

SimNodeParams SimNodelet::readParams(ros::NodeHandle& pnh) const {
  SimNodeParams p;
  if (!pnh.getParam("scenario", p.scenario_path) || p.scenario_path.empty()) {
    throw std::runtime_error("parameter ~scenario (path of the scenario YAML file) is required");
  }
  p.physics_rate_hz = param(
      pnh, "physics_rate_hz", p.physics_rate_hz,
      [](double v) { return v >= 100.0 && v <= 10000.0; }, "must be in [100, 10000]");
  p.control_rate_hz = param(pnh, "control_rate_hz", p.control_rate_hz, positive, "must be > 0");
  const double ratio = p.physics_rate_hz / p.control_rate_hz;
  if (ratio < 1.0 || std::abs(ratio - std::round(ratio)) > 1e-6) {
    throw std::runtime_error("parameter ~control_rate_hz must divide ~physics_rate_hz");
  }
  p.solver_iterations = param(
      pnh, "solver_iterations", p.solver_iterations, [](int v) { return v >= 1 && v <= 200; },
      "must be in [1, 200]");
  p.real_time_factor = param(
      pnh, "real_time_factor", p.real_time_factor,
      [](double v) { return std::isfinite(v) && v >= 0.0; },
      "must be >= 0 (0 = as fast as possible)");
  p.clock_rate_hz = param(pnh, "clock_rate_hz", p.clock_rate_hz, positive, "must be > 0");
  p.state_rate_hz = param(pnh, "state_rate_hz", p.state_rate_hz, positive, "must be > 0");
  p.status_rate_hz = param(pnh, "status_rate_hz", p.status_rate_hz, positive, "must be > 0");
  p.cmd_timeout_s = param(pnh, "cmd_timeout_s", p.cmd_timeout_s, positive, "must be > 0");
  p.auto_recover = param(
      pnh, "auto_recover", p.auto_recover, [](bool) { return true; }, "");
  p.recover_delay_s = param(
      pnh, "recover_delay_s", p.recover_delay_s,
      [](double v) { return std::isfinite(v) && v >= 0.0; }, "must be >= 0");
  p.fall_tilt_deg = param(
      pnh, "fall_tilt_deg", p.fall_tilt_deg, [](double v) { return v > 5.0 && v < 90.0; },
      "must be in (5, 90)");
  p.max_vx_mps = param(
      pnh, "max_vx", p.max_vx_mps, [](double v) { return v > 0.0 && v <= 1.5; },
      "must be in (0, 1.5]");
  p.max_vy_mps = param(
      pnh, "max_vy", p.max_vy_mps, [](double v) { return v > 0.0 && v <= 0.8; },
      "must be in (0, 0.8]");
  p.max_wz_radps = param(
      pnh, "max_wz", p.max_wz_radps, [](double v) { return v > 0.0 && v <= 3.0; },
      "must be in (0, 3]");
  p.spawn_seed = param(
      pnh, "spawn_seed", p.spawn_seed, [](int v) { return v >= -1; },
      "must be >= 0, or -1 for the scenario's seed");
  p.rigid_base = param(
      pnh, "rigid_base", p.rigid_base, [](bool) { return true; }, "");
  p.map_frame = param(
      pnh, "map_frame", p.map_frame, [](const std::string& s) { return !s.empty(); },
      "must not be empty");
  p.odom_frame = param(
      pnh, "odom_frame", p.odom_frame, [](const std::string& s) { return !s.empty(); },
      "must not be empty");
  p.base_frame = param(
      pnh, "base_frame", p.base_frame, [](const std::string& s) { return !s.empty(); },
      "must not be empty");
  return p;
}

void SimNodelet::onInit() {
  ros::NodeHandle& nh = getNodeHandle();
  ros::NodeHandle& pnh = getPrivateNodeHandle();
  params_ = readParams(pnh);
  scenario_ = ScenarioLoader::loadFile(params_.scenario_path);  // throws file: field: reason
  std::string urdf;
  if (!nh.getParam("robot_description", urdf) || urdf.empty()) {
    throw std::runtime_error("parameter robot_description (the Go2 URDF) is not set");
  }
  SimulatorConfig c;
  c.physics_dt_s = 1.0 / params_.physics_rate_hz;
  c.control_decimation =
      static_cast<int>(std::lround(params_.physics_rate_hz / params_.control_rate_hz));
  c.solver_iterations = params_.solver_iterations;
  c.auto_recover = params_.auto_recover;
  c.recover_delay_s = params_.recover_delay_s;
  c.fall_tilt_rad = params_.fall_tilt_deg * M_PI / 180.0;
  c.trot.max_vx_mps = params_.max_vx_mps;
  c.trot.max_vy_mps = params_.max_vy_mps;
  c.trot.max_wz_radps = params_.max_wz_radps;
  c.rigid_base = params_.rigid_base;
  sim_ = std::make_unique<Simulator>(RobotModel::fromUrdfString(urdf, "robot_description"),
                                     scenario_.world, c);
  const Pose2D spawn = perturbedSpawn(
      scenario_.spawn,
      params_.spawn_seed < 0 ? scenario_.seed : static_cast<std::uint32_t>(params_.spawn_seed));
  sim_->resetRobot(spawn.x_m, spawn.y_m, spawn.yaw_rad);

  clock_pub_ = nh.advertise<rosgraph_msgs::Clock>("/clock", 10);
  joint_pub_ = nh.advertise<sensor_msgs::JointState>("joint_states", 10);
  odom_pub_ = nh.advertise<nav_msgs::Odometry>("odom", 10);
  status_pub_ = nh.advertise<go2_msgs::SimStatus>("sim/status", 10);
  victims_pub_ = nh.advertise<go2_msgs::VictimArray>("sim/ground_truth/victims", 1, true);
  cmd_sub_ = nh.subscribe("cmd_vel", 10, &SimNodelet::onCmdVel, this);
  reset_srv_ = nh.advertiseService("sim/reset", &SimNodelet::onReset, this);
  tf_ = std::make_unique<tf2_ros::TransformBroadcaster>();
  static_tf_ = std::make_unique<tf2_ros::StaticTransformBroadcaster>();
  geometry_msgs::TransformStamped map_odom;
  map_odom.header.stamp = ros::Time(sim_->timeS());
  map_odom.header.frame_id = params_.map_frame;
  map_odom.child_frame_id = params_.odom_frame;
  map_odom.transform = toTransform(Eigen::Isometry3d::Identity());
  static_tf_->sendTransform(map_odom);
  publishGroundTruth(sim_->timeS());
  NODELET_INFO("go2 sim: scenario '%s' (%zu objects, %zu victims), spawn (%.2f, %.2f, %.2f), %s",
               scenario_.name.c_str(), scenario_.world.objects.size(), scenario_.victims.size(),
               spawn.x_m, spawn.y_m, spawn.yaw_rad,
               params_.rigid_base ? "rigid base" : "multibody");
  running_ = true;
  thread_ = std::thread(&SimNodelet::loop, this);
}

void SimNodelet::onCmdVel(const geometry_msgs::Twist::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  cmd_ = *msg;
  cmd_stamp_s_ = sim_->timeS();
}

bool SimNodelet::onReset(go2_msgs::Reset::Request& req, go2_msgs::Reset::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (req.seed != 0) {
    params_.spawn_seed = static_cast<int>(req.seed);
  }
  const Pose2D spawn = perturbedSpawn(
      scenario_.spawn,
      params_.spawn_seed < 0 ? scenario_.seed : static_cast<std::uint32_t>(params_.spawn_seed));
  sim_->resetRobot(spawn.x_m, spawn.y_m, spawn.yaw_rad);
  cmd_ = geometry_msgs::Twist();
  res.success = true;
  res.message = "robot placed at the spawn pose";
  return true;
}

// The simulation loop: one physics step, then the hooks, then the publishers that are due.
// Sensor publishers plug in as SimStepHooks (addHook) and run right after sim_->step().
void SimNodelet::loop() {
  using Clock = std::chrono::steady_clock;
  const auto wall0 = Clock::now();
  const double sim0 = sim_->timeS();
  double next_clock = sim0, next_state = sim0, next_status = sim0, next_gt = sim0 + 1.0;
  auto status_wall = wall0;
  double status_sim = sim0;
  while (running_ && ros::ok()) {
    double t = 0.0;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (sim_->timeS() - cmd_stamp_s_ > params_.cmd_timeout_s) {
        sim_->setCmdVel(0.0, 0.0, 0.0);
      } else {
        sim_->setCmdVel(cmd_.linear.x, cmd_.linear.y, cmd_.angular.z);
      }
      sim_->step();
      for (auto& h : hooks_) {
        h->afterStep(*sim_);
      }
      t = sim_->timeS();
      if (t >= next_clock - 1e-9) {
        auto c = boost::make_shared<rosgraph_msgs::Clock>();
        c->clock = ros::Time(t);
        clock_pub_.publish(c);
        next_clock += 1.0 / params_.clock_rate_hz;
      }
      if (t >= next_state - 1e-9) {
        publishState(t);
        next_state += 1.0 / params_.state_rate_hz;
      }
      if (t >= next_status - 1e-9) {
        const auto now = Clock::now();
        const double wall = std::chrono::duration<double>(now - status_wall).count();
        publishStatus(t, wall > 0.0 ? (t - status_sim) / wall : 0.0);
        status_wall = now;
        status_sim = t;
        next_status += 1.0 / params_.status_rate_hz;
      }
      if (t >= next_gt - 1e-9) {
        publishGroundTruth(t);
        next_gt += 1.0;
      }
    }
    if (params_.real_time_factor > 0.0) {
      const auto due =
          wall0 + std::chrono::duration_cast<Clock::duration>(
                      std::chrono::duration<double>((t - sim0) / params_.real_time_factor));
      if (due > Clock::now() + std::chrono::microseconds(500)) {
        std::this_thread::sleep_until(due);
      }
    }
  }
}

void SimNodelet::publishState(double t) {
  const ros::Time stamp(t);
  auto js = boost::make_shared<sensor_msgs::JointState>();
  js->header.stamp = stamp;
  js->name = sim_->jointNames();
  const Eigen::VectorXd q = sim_->jointPositions(), qd = sim_->jointVelocities(),
                        tau = sim_->jointEfforts();
  js->position.assign(q.data(), q.data() + q.size());
  js->velocity.assign(qd.data(), qd.data() + qd.size());
  js->effort.assign(tau.data(), tau.data() + tau.size());
  joint_pub_.publish(js);

  const Eigen::Isometry3d base = sim_->basePose();  // map == odom (no drift here)
  const Eigen::Vector3d v = sim_->baseLinearVelocity(), w = sim_->baseAngularVelocity();
  auto odom = boost::make_shared<nav_msgs::Odometry>();
  odom->header.stamp = stamp;
  odom->header.frame_id = params_.odom_frame;
  odom->child_frame_id = params_.base_frame;
  const geometry_msgs::Transform tr = toTransform(base);
  odom->pose.pose.position.x = tr.translation.x;
  odom->pose.pose.position.y = tr.translation.y;
  odom->pose.pose.position.z = tr.translation.z;
  odom->pose.pose.orientation = tr.rotation;
  odom->twist.twist.linear.x = v.x();
  odom->twist.twist.linear.y = v.y();
  odom->twist.twist.linear.z = v.z();
  odom->twist.twist.angular.x = w.x();
  odom->twist.twist.angular.y = w.y();
  odom->twist.twist.angular.z = w.z();
  for (int i = 0; i < 36; i += 7) {
    odom->pose.covariance[i] = 1e-6;
    odom->twist.covariance[i] = 1e-4;
  }
  odom_pub_.publish(odom);

  geometry_msgs::TransformStamped ts;
  ts.header.stamp = stamp;
  ts.header.frame_id = params_.odom_frame;
  ts.child_frame_id = params_.base_frame;
  ts.transform = tr;
  tf_->sendTransform(ts);
}

void SimNodelet::publishStatus(double t, double rtf) {
  auto s = boost::make_shared<go2_msgs::SimStatus>();
  s->header.stamp = ros::Time(t);
  s->header.frame_id = params_.map_frame;
  s->state = toMsgState(sim_->state());
  s->fall_count = sim_->fallCount();
  s->sim_time_s = t;
  s->real_time_factor = rtf;
  s->message = toString(sim_->state());
  status_pub_.publish(s);
}

void SimNodelet::publishGroundTruth(double t) {
  auto a = boost::make_shared<go2_msgs::VictimArray>();
  a->header.stamp = ros::Time(t);
  a->header.frame_id = params_.map_frame;
  for (const VictimSpec& v : scenario_.victims) {
    go2_msgs::Victim m;
    m.id = static_cast<uint32_t>(v.id);
    m.state = go2_msgs::Victim::CONFIRMED;
    const WorldObject& o = scenario_.world.objects[v.object_index];
    m.position.x = o.centre_m.x();
    m.position.y = o.centre_m.y();
    m.position.z = o.centre_m.z();
    m.confidence = 1.0f;
    m.label = v.name;
    a->victims.push_back(m);
  }
  victims_pub_.publish(a);
}

}  // namespace go2_sim_bullet

PLUGINLIB_EXPORT_CLASS(go2_sim_bullet::SimNodelet, nodelet::Nodelet)
