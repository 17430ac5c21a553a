#include "sim_nodelet.h"

#include <go2_params_ros/ros_param_source.h>
#include <go2_sim_bullet/scenario_loader.h>
#include <pluginlib/class_list_macros.hpp>

#include <stdexcept>

namespace go2_sim_bullet {

SimNodelet::~SimNodelet() {
  running_ = false;
  if (scheduler_) {
    scheduler_->shutdown();  // wakes the loop if it waits for a consumer
  }
  if (thread_.joinable()) {
    thread_.join();
  }
}

void SimNodelet::addHook(std::shared_ptr<SimStepHook> hook) {
  std::lock_guard<std::mutex> lock(mutex_);
  hooks_.push_back(std::move(hook));
}

void SimNodelet::onInit() {
  // The nodelet loader does not print why a nodelet failed to load: say it here.
  try {
    init();
  } catch (const std::exception& e) {
    NODELET_FATAL("go2 sim: %s", e.what());
    throw std::runtime_error(e.what());
  }
}

void SimNodelet::init() {
  ros::NodeHandle& nh = getNodeHandle();
  ros::NodeHandle& pnh = getPrivateNodeHandle();
  config_ = readSimNodeConfig(go2_params::RosParamSource(pnh));  // every parameter, once
  scenario_ = ScenarioLoader::loadFile(config_.scenario_path);   // throws file: field: reason
  std::string urdf;
  if (!nh.getParam("robot_description", urdf) || urdf.empty()) {
    throw std::runtime_error("parameter robot_description (the Go2 URDF) is not set");
  }
  sim_ = std::make_unique<Simulator>(RobotModel::fromUrdfString(urdf, "robot_description"),
                                     scenario_.world, toSimulatorConfig(config_));
  const Pose2D spawn = perturbedSpawn(
      scenario_.spawn,
      config_.spawn_seed < 0 ? scenario_.seed : static_cast<std::uint32_t>(config_.spawn_seed));
  sim_->resetRobot(spawn.x_m, spawn.y_m, spawn.yaw_rad);
  scheduler_ = std::make_unique<SimStepScheduler>(toSchedulerConfig(config_));

  drift_ = OdometryDriftModel(config_.sensors.odom_drift);
  if (config_.sensors_enabled) {
    sensors_ = std::make_shared<SensorPublisherHook>(nh, sim_->world(), config_.sensors,
                                                     config_.sensor_frames, config_.lockstep);
    addHook(sensors_);
  }
  pub_ = std::make_unique<SimPublishers>(nh, config_);
  pub_->publishFixedFrames(sim_->model());
  cmd_sub_ = nh.subscribe("cmd_vel", 10, &SimNodelet::onCmdVel, this);
  reset_srv_ = nh.advertiseService("sim/reset", &SimNodelet::onReset, this);
  pub_->publishGroundTruth(sim_->timeS(), scenario_);

  if (config_.lockstep) {
    for (const LockstepConsumerSpec& c : config_.lockstep_consumers) {
      if (c.trigger.empty()) {
        scheduler_->addPeriodicConsumer(c.name, c.period_s);
      } else {
        scheduler_->addTriggeredConsumer(
            c.name, c.trigger == "points" ? LockstepTrigger::Points : LockstepTrigger::Camera);
      }
    }
    ack_listener_ =
        std::make_unique<LockstepAckListener>(nh, scheduler_->barrier(), config_.lockstep_period_s);
    for (const LockstepConsumerSpec& c : config_.lockstep_consumers) {
      for (const std::string& t : c.outputs)
        consumer_outputs_[c.name].push_back(nh.resolveName(t));
    }
    points_topic_ = nh.resolveName("points");
    odom_topic_ = nh.resolveName("odom");
    status_topic_ = nh.resolveName("sim/status");
    camera_topics_ = {
        nh.resolveName("camera/color/image_raw"), nh.resolveName("camera/color/camera_info"),
        nh.resolveName("camera/depth/image_raw"), nh.resolveName("camera/depth/camera_info")};
    lockstep_cmd_sub_ = nh.subscribe("sim/lockstep_cmd_vel", 10, &SimNodelet::onLockstepCmd, this,
                                     ros::TransportHints().tcpNoDelay());
    std::string names;
    for (const LockstepConsumerSpec& c : config_.lockstep_consumers) {
      names += (names.empty() ? "" : ", ") + c.name;
    }
    NODELET_INFO("go2 sim: lockstep, period %.4f s, required consumers: %s (timeout %.1f s wall)",
                 config_.lockstep_period_s, names.c_str(), config_.lockstep_timeout_s);
  }
  NODELET_INFO("go2 sim: scenario '%s' (%zu objects, %zu victims), spawn (%.2f, %.2f, %.2f), %s",
               scenario_.name.c_str(), scenario_.world.objects.size(), scenario_.victims.size(),
               spawn.x_m, spawn.y_m, spawn.yaw_rad,
               config_.rigid_base ? "rigid base" : "multibody");
  running_ = true;
  thread_ = std::thread(&SimNodelet::loop, this);
}

void SimNodelet::onCmdVel(const geometry_msgs::Twist::ConstPtr& msg) {
  if (config_.lockstep) {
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
    const auto outputs = consumer_outputs_.find(msg->header.frame_id);
    if (outputs != consumer_outputs_.end())
      ack_listener_->acknowledgedOutputs(outputs->second, msg->header.stamp);
    scheduler_->acknowledge(msg->header.frame_id, msg->header.stamp.toSec());
  } catch (const std::invalid_argument& e) {
    NODELET_WARN_THROTTLE(5.0, "go2 sim: sim/lockstep_cmd_vel: %s", e.what());
  }
}

bool SimNodelet::onReset(go2_msgs::Reset::Request& req, go2_msgs::Reset::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (req.seed != 0) {
    config_.spawn_seed = static_cast<int>(req.seed);
  }
  const Pose2D spawn = perturbedSpawn(
      scenario_.spawn,
      config_.spawn_seed < 0 ? scenario_.seed : static_cast<std::uint32_t>(config_.spawn_seed));
  sim_->resetRobot(spawn.x_m, spawn.y_m, spawn.yaw_rad);
  drift_ = OdometryDriftModel(config_.sensors.odom_drift);
  cmd_ = geometry_msgs::Twist();
  res.success = true;
  res.message = "robot placed at the spawn pose";
  return true;
}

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
    pub_->publishStatus(*sim_, 0.0, "ERROR " + what);
  }
  if (config_.lockstep_exit_on_timeout) {
    std::this_thread::sleep_for(std::chrono::seconds(1));  // let sim/status go out
    NODELET_FATAL("go2 sim: shutting down (~lockstep/exit_on_timeout)");
    ros::shutdown();
  }
}

// Per physics step: the command (zero after cmd_timeout_s), the step, the hooks (the
// SensorPublisherHook publishes the sensors due here; their stamps become lockstep
// requirements of the triggered consumers), then what the scheduler says is due.
void SimNodelet::physicsStepLocked() {
  if (sim_->timeS() - cmd_stamp_s_ > config_.cmd_timeout_s) {
    sim_->setCmdVel(0.0, 0.0, 0.0);
  } else {
    sim_->setCmdVel(cmd_.linear.x, cmd_.linear.y, cmd_.angular.z);
  }
  sim_->step();
  for (auto& h : hooks_) {
    h->afterStep(*sim_);
  }
  if (sensors_) {
    const SensorOutputs& o = sensors_->lastOutputs();
    if (o.lidar_ready) {
      scheduler_->sensorPublished(LockstepTrigger::Points, o.lidar_stamp_s);
      if (ack_listener_)
        own_stamps_[points_topic_] = ros::Time(o.lidar_stamp_s);
    }
    if (o.camera_ready) {
      scheduler_->sensorPublished(LockstepTrigger::Camera, o.camera_stamp_s);
      if (ack_listener_) {
        for (const std::string& c : camera_topics_)
          own_stamps_[c] = ros::Time(o.camera_stamp_s);
      }
    }
  }
  const double t = sim_->timeS();
  const StepPublications due = scheduler_->afterStep(t);
  if (due.clock)
    pub_->publishClock(t);
  if (due.state)
    pub_->publishState(*sim_, drift_);
  if (due.status) {
    const auto now = std::chrono::steady_clock::now();
    const double wall = std::chrono::duration<double>(now - status_wall_).count();
    pub_->publishStatus(*sim_, wall > 0.0 ? (t - status_sim_) / wall : 0.0);
    if (ack_listener_)
      own_stamps_[status_topic_] = ros::Time(t);
    status_wall_ = now;
    status_sim_ = t;
  }
  if (due.ground_truth)
    pub_->publishGroundTruth(t, scenario_);
}

// The lockstep step boundary k (multiples of ~lockstep/period_s): the watermark of k (what
// every consumer may use: README "Watermark"), /clock and the odom of the boundary (what the
// controller answers), then wait for every required consumer; once they have answered,
// freeze what they acknowledged for the watermark of k+1, before any data of k+1 exists.
bool SimNodelet::lockstepBoundary() {
  double t = 0.0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    t = sim_->timeS();
    own_stamps_[odom_topic_] = ros::Time(t);
    ack_listener_->publishWatermark(scheduler_->stepOf(t), ros::Time(t), own_stamps_);
    pub_->publishClock(t);
    pub_->publishState(*sim_, drift_);
  }
  if (!scheduler_->awaitBoundary(t) || !running_)  // throws LockstepTimeout
    return false;
  ack_listener_->freeze();
  return true;
}

// The only place that advances time: per iteration (one physics step, or one lockstep
// period after its boundary) the steps, then the pacing sleep for real_time_factor.
void SimNodelet::runLoop() {
  using Clock = std::chrono::steady_clock;
  const auto wall0 = Clock::now();
  const double sim0 = sim_->timeS();
  scheduler_->start(sim0);
  status_wall_ = wall0;
  status_sim_ = sim0;
  while (running_ && ros::ok()) {
    if (scheduler_->lockstep() && !lockstepBoundary())
      break;
    double t = 0.0;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      for (long i = 0; i < scheduler_->stepsPerIteration(); ++i) {
        physicsStepLocked();
      }
      t = sim_->timeS();
    }
    double sleep_until_s = 0.0;
    if (scheduler_->pace(t, std::chrono::duration<double>(Clock::now() - wall0).count(),
                         sleep_until_s)) {
      std::this_thread::sleep_until(wall0 + std::chrono::duration_cast<Clock::duration>(
                                                std::chrono::duration<double>(sleep_until_s)));
    }
  }
}

}  // namespace go2_sim_bullet

PLUGINLIB_EXPORT_CLASS(go2_sim_bullet::SimNodelet, nodelet::Nodelet)
