#include "go2_sim_bullet/sim_nodelet.h"

#include "go2_sim_bullet/scenario_loader.h"
#include "go2_sim_bullet/sensor_params_ros.h"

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

// ~lockstep/required_consumers: a list of {name: str, period_s: double} or
// {name: str, trigger: points|camera}. Throws naming the entry and field.
std::vector<LockstepConsumerSpec> readConsumers(ros::NodeHandle& pnh, double period_s) {
  const std::string p = "~lockstep/required_consumers";
  XmlRpc::XmlRpcValue list;
  if (!pnh.getParam("lockstep/required_consumers", list)) {
    return {LockstepConsumerSpec{"controller", period_s, ""}};
  }
  if (list.getType() != XmlRpc::XmlRpcValue::TypeArray) {
    throw std::runtime_error("parameter " + p +
                             " must be a list of {name, period_s} or {name, trigger}");
  }
  std::vector<LockstepConsumerSpec> out;
  for (int i = 0; i < list.size(); ++i) {
    const std::string at = p + "[" + std::to_string(i) + "]";
    XmlRpc::XmlRpcValue& e = list[i];
    if (e.getType() != XmlRpc::XmlRpcValue::TypeStruct || !e.hasMember("name") ||
        e["name"].getType() != XmlRpc::XmlRpcValue::TypeString) {
      throw std::runtime_error("parameter " + at + " must be a map with a string 'name'");
    }
    LockstepConsumerSpec c;
    c.name = static_cast<std::string>(e["name"]);
    if (c.name.empty())
      throw std::runtime_error("parameter " + at + "/name must not be empty");
    for (const LockstepConsumerSpec& o : out) {
      if (o.name == c.name)
        throw std::runtime_error("parameter " + at + "/name '" + c.name + "' is a duplicate");
    }
    const bool has_period = e.hasMember("period_s"), has_trigger = e.hasMember("trigger");
    if (has_period == has_trigger) {
      throw std::runtime_error("parameter " + at + " ('" + c.name +
                               "') needs exactly one of period_s, trigger");
    }
    if (has_period) {
      XmlRpc::XmlRpcValue& v = e["period_s"];
      if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble) {
        c.period_s = static_cast<double>(v);
      } else if (v.getType() == XmlRpc::XmlRpcValue::TypeInt) {
        c.period_s = static_cast<int>(v);
      } else {
        throw std::runtime_error("parameter " + at + "/period_s must be a number");
      }
      const double ratio = c.period_s / period_s;
      if (!(c.period_s > 0.0) || !std::isfinite(c.period_s) || ratio < 1.0 - 1e-9 ||
          std::abs(ratio - std::round(ratio)) > 1e-6) {
        std::ostringstream s;
        s << "parameter " << at << "/period_s = " << c.period_s
          << ": must be a positive multiple of ~lockstep/period_s (" << period_s << ")";
        throw std::runtime_error(s.str());
      }
    } else {
      if (e["trigger"].getType() != XmlRpc::XmlRpcValue::TypeString) {
        throw std::runtime_error("parameter " + at + "/trigger must be 'points' or 'camera'");
      }
      c.trigger = static_cast<std::string>(e["trigger"]);
      if (c.trigger != "points" && c.trigger != "camera") {
        throw std::runtime_error("parameter " + at + "/trigger = '" + c.trigger +
                                 "': must be 'points' or 'camera'");
      }
    }
    out.push_back(c);
  }
  return out;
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
  if (barrier_) {
    barrier_->shutdown();  // wakes the loop if it waits for a consumer
  }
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
  p.sensors_enabled = param(
      pnh, "sensors/enabled", p.sensors_enabled, [](bool) { return true; }, "");
  p.odom_drift_correct_map_to_odom = param(
      pnh, "odom_drift/correct_map_to_odom", p.odom_drift_correct_map_to_odom,
      [](bool) { return true; }, "");
  p.lockstep = param(
      pnh, "lockstep/enabled", p.lockstep, [](bool) { return true; }, "");
  const double dt = 1.0 / p.physics_rate_hz;
  p.lockstep_period_s = param(
      pnh, "lockstep/period_s", p.lockstep_period_s,
      [dt](double v) {
        return std::isfinite(v) && v >= dt - 1e-12 && v <= 10.0 &&
               std::abs(v / dt - std::round(v / dt)) < 1e-6;
      },
      "must be a multiple of the physics step (1 / ~physics_rate_hz) in [dt, 10] s");
  p.lockstep_timeout_s =
      param(pnh, "lockstep/timeout_s", p.lockstep_timeout_s, positive, "must be > 0 (wall s)");
  p.lockstep_startup_timeout_s =
      param(pnh, "lockstep/startup_timeout_s", p.lockstep_startup_timeout_s, positive,
            "must be > 0 (wall s)");
  p.lockstep_exit_on_timeout = param(
      pnh, "lockstep/exit_on_timeout", p.lockstep_exit_on_timeout, [](bool) { return true; }, "");
  if (p.lockstep) {
    p.lockstep_consumers = readConsumers(pnh, p.lockstep_period_s);
  }
  return p;
}

void SimNodelet::onInit() {
  // The nodelet loader does not print why a nodelet failed to load: say it here.
  try {
    init();
  } catch (const std::exception& e) {
    NODELET_FATAL("go2 sim: %s", e.what());
    throw;
  }
}

void SimNodelet::init() {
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

  // Sensors and the odometry drift (parameters read and validated by the sensor code; its
  // std::invalid_argument naming the parameter becomes the nodelet's runtime_error).
  try {
    const SensorSuiteConfig sc = readSensorSuiteConfig(RosSensorParamSource(pnh));
    drift_ = OdometryDriftModel(sc.odom_drift);
    if (params_.sensors_enabled) {
      sensors_ = std::make_shared<SensorPublisherHook>(nh, pnh, sim_->world());
      addHook(sensors_);
    }
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(e.what());
  }
  drift_on_ = readSensorSuiteConfig(RosSensorParamSource(pnh)).odom_drift.enabled;

  // In lockstep the boundary messages are latched so that a consumer that connects late
  // still gets the data of the step the simulation waits at.
  const bool latch = params_.lockstep;
  clock_pub_ = nh.advertise<rosgraph_msgs::Clock>("/clock", 10, latch);
  joint_pub_ = nh.advertise<sensor_msgs::JointState>("joint_states", 10);
  odom_pub_ = nh.advertise<nav_msgs::Odometry>("odom", 10, latch);
  status_pub_ = nh.advertise<go2_msgs::SimStatus>("sim/status", 10, true);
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
  if (!(drift_on_ && params_.odom_drift_correct_map_to_odom)) {
    static_tf_->sendTransform(map_odom);  // else map->odom is sent with every state
  }
  publishGroundTruth(sim_->timeS());

  if (params_.lockstep) {
    barrier_ = std::make_unique<LockstepBarrier>(params_.lockstep_timeout_s);
    for (const LockstepConsumerSpec& c : params_.lockstep_consumers) {
      if (c.trigger.empty()) {
        barrier_->registerConsumer(
            c.name,
            static_cast<std::uint64_t>(std::llround(c.period_s / params_.lockstep_period_s)));
      } else {
        if (!sensors_) {
          throw std::runtime_error("parameter ~lockstep/required_consumers: consumer '" + c.name +
                                   "' is triggered by " + c.trigger +
                                   " but ~sensors/enabled is false");
        }
        barrier_->registerTriggeredConsumer(c.name);
        (c.trigger == "points" ? points_consumers_ : camera_consumers_).push_back(c.name);
      }
    }
    ack_listener_ = std::make_unique<LockstepAckListener>(nh, *barrier_, params_.lockstep_period_s);
    lockstep_cmd_sub_ = nh.subscribe("sim/lockstep_cmd_vel", 10, &SimNodelet::onLockstepCmd, this,
                                     ros::TransportHints().tcpNoDelay());
    std::string names;
    for (const LockstepConsumerSpec& c : params_.lockstep_consumers) {
      names += (names.empty() ? "" : ", ") + c.name;
    }
    NODELET_INFO("go2 sim: lockstep, period %.4f s, required consumers: %s (timeout %.1f s wall)",
                 params_.lockstep_period_s, names.c_str(), params_.lockstep_timeout_s);
  }
  NODELET_INFO("go2 sim: scenario '%s' (%zu objects, %zu victims), spawn (%.2f, %.2f, %.2f), %s",
               scenario_.name.c_str(), scenario_.world.objects.size(), scenario_.victims.size(),
               spawn.x_m, spawn.y_m, spawn.yaw_rad,
               params_.rigid_base ? "rigid base" : "multibody");
  running_ = true;
  thread_ = std::thread(&SimNodelet::loop, this);
}

void SimNodelet::onCmdVel(const geometry_msgs::Twist::ConstPtr& msg) {
  if (params_.lockstep) {
    ++ignored_cmd_vel_;
    NODELET_WARN_THROTTLE(5.0,
                          "go2 sim: lockstep: cmd_vel ignored (%llu so far); send "
                          "sim/lockstep_cmd_vel (TwistStamped) instead",
                          static_cast<unsigned long long>(ignored_cmd_vel_.load()));
    return;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  cmd_ = *msg;
  cmd_stamp_s_ = sim_->timeS();
}

// Lockstep command: the command for the step at header.stamp from the consumer named in
// header.frame_id, which is also that consumer's acknowledgement of the step.
void SimNodelet::onLockstepCmd(const geometry_msgs::TwistStamped::ConstPtr& msg) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    cmd_ = msg->twist;
    cmd_stamp_s_ = sim_->timeS();
  }
  try {
    barrier_->acknowledge(msg->header.frame_id,
                          lockstepStepOf(msg->header.stamp.toSec(), params_.lockstep_period_s));
  } catch (const std::invalid_argument& e) {
    NODELET_WARN_THROTTLE(5.0, "go2 sim: sim/lockstep_cmd_vel: %s", e.what());
  }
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
  drift_ = OdometryDriftModel(
      readSensorSuiteConfig(RosSensorParamSource(getPrivateNodeHandle())).odom_drift);
  cmd_ = geometry_msgs::Twist();
  res.success = true;
  res.message = "robot placed at the spawn pose";
  return true;
}

// The simulation loop: one physics step, then the hooks, then the publishers that are due.
// Sensor publishers plug in as SimStepHooks (addHook) and run right after sim_->step().
// In lockstep the loop waits at every step boundary (multiples of ~lockstep/period_s) for
// the acknowledgements of the required consumers before simulating the next period.
void SimNodelet::loop() {
  try {
    runLoop();
  } catch (const LockstepTimeout& e) {
    reportLockstepFailure(e.what());
  } catch (const std::exception& e) {
    reportLockstepFailure(std::string("simulation loop failed: ") + e.what());
  }
}

void SimNodelet::reportLockstepFailure(const std::string& what) {
  NODELET_FATAL("go2 sim: %s", what.c_str());
  {
    std::lock_guard<std::mutex> lock(mutex_);
    publishStatus(sim_->timeS(), 0.0, "ERROR " + what);
  }
  if (params_.lockstep_exit_on_timeout) {
    std::this_thread::sleep_for(std::chrono::seconds(1));  // let sim/status go out
    NODELET_FATAL("go2 sim: shutting down (~lockstep/exit_on_timeout)");
    ros::shutdown();
  }
}

void SimNodelet::publishClock(double t) {
  if (t == last_clock_t_)
    return;
  auto c = boost::make_shared<rosgraph_msgs::Clock>();
  c->clock = ros::Time(t);
  clock_pub_.publish(c);
  last_clock_t_ = t;
}

void SimNodelet::physicsStepLocked() {
  if (sim_->timeS() - cmd_stamp_s_ > params_.cmd_timeout_s) {
    sim_->setCmdVel(0.0, 0.0, 0.0);
  } else {
    sim_->setCmdVel(cmd_.linear.x, cmd_.linear.y, cmd_.angular.z);
  }
  sim_->step();
  for (auto& h : hooks_) {
    h->afterStep(*sim_);
  }
  if (barrier_ && sensors_) {
    const SensorOutputs& o = sensors_->lastOutputs();
    if (o.lidar_ready) {
      for (const std::string& n : points_consumers_) {
        barrier_->expect(n, lockstepStepOf(o.lidar_stamp_s, params_.lockstep_period_s));
      }
    }
    if (o.camera_ready) {
      for (const std::string& n : camera_consumers_) {
        barrier_->expect(n, lockstepStepOf(o.camera_stamp_s, params_.lockstep_period_s));
      }
    }
  }
  const double t = sim_->timeS();
  if (t >= next_clock_ - 1e-9) {
    publishClock(t);
    next_clock_ += 1.0 / params_.clock_rate_hz;
  }
  if (!params_.lockstep && t >= next_state_ - 1e-9) {  // lockstep: at every boundary instead
    publishState(t);
    next_state_ += 1.0 / params_.state_rate_hz;
  }
  if (t >= next_status_ - 1e-9) {
    const auto now = std::chrono::steady_clock::now();
    const double wall = std::chrono::duration<double>(now - status_wall_).count();
    publishStatus(t, wall > 0.0 ? (t - status_sim_) / wall : 0.0);
    status_wall_ = now;
    status_sim_ = t;
    next_status_ += 1.0 / params_.status_rate_hz;
  }
  if (t >= next_gt_ - 1e-9) {
    publishGroundTruth(t);
    next_gt_ += 1.0;
  }
}

void SimNodelet::runLoop() {
  using Clock = std::chrono::steady_clock;
  const auto wall0 = Clock::now();
  const double sim0 = sim_->timeS();
  next_clock_ = next_state_ = next_status_ = sim0;
  next_gt_ = sim0 + 1.0;
  status_wall_ = wall0;
  status_sim_ = sim0;
  const long steps_per_period =
      params_.lockstep ? std::lround(params_.lockstep_period_s * params_.physics_rate_hz) : 1;
  bool first_wait = true;
  while (running_ && ros::ok()) {
    if (params_.lockstep) {
      std::uint64_t k = 0;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        const double t = sim_->timeS();
        k = lockstepStepOf(t, params_.lockstep_period_s);
        publishClock(t);
        publishState(t);  // odom of the boundary: what the controller answers
      }
      const bool go =
          barrier_->waitFor(k, first_wait ? params_.lockstep_startup_timeout_s
                                          : params_.lockstep_timeout_s);  // throws on timeout
      first_wait = false;
      if (!go || !running_)
        break;
    }
    double t = 0.0;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      for (long i = 0; i < steps_per_period; ++i) {
        physicsStepLocked();
      }
      t = sim_->timeS();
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
  if (t == last_state_t_)
    return;
  last_state_t_ = t;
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

  // odom -> base: the ground truth, or drifted (odom_drift/enabled; the drift model is the
  // identity when off). map -> odom: identity (static, the stack sees the drift) or, with
  // odom_drift/correct_map_to_odom, the transform that keeps map -> base exact.
  const Eigen::Isometry3d truth = sim_->basePose();
  const Eigen::Isometry3d base = drift_.update(truth);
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
  if (params_.odom_drift_correct_map_to_odom && drift_on_) {
    geometry_msgs::TransformStamped mo;
    mo.header.stamp = stamp;
    mo.header.frame_id = params_.map_frame;
    mo.child_frame_id = params_.odom_frame;
    mo.transform = toTransform(drift_.correctingMapToOdom(truth));
    tf_->sendTransform(mo);
  }
}

void SimNodelet::publishStatus(double t, double rtf, const std::string& message) {
  auto s = boost::make_shared<go2_msgs::SimStatus>();
  s->header.stamp = ros::Time(t);
  s->header.frame_id = params_.map_frame;
  s->state = toMsgState(sim_->state());
  s->fall_count = sim_->fallCount();
  s->collision_count = sim_->collisionCount();
  s->sim_time_s = t;
  s->real_time_factor = rtf;
  s->message = message.empty() ? std::string(toString(sim_->state())) : message;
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
