#include "supervisor_ros.h"

#include <go2_params_ros/ros_param_source.h>
#include <go2_sim_bullet/scenario_loader.h>
#include <std_srvs/Trigger.h>

#include <sys/stat.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <future>
#include <limits>
#include <stdexcept>
#include <thread>

namespace go2_rescue {
namespace {

constexpr std::int64_t kAll = std::numeric_limits<std::int64_t>::max();

std::int64_t ns(const ros::Time& t) {
  return static_cast<std::int64_t>(t.toNSec());
}

void makeDirs(const std::string& dir) {
  std::string cur;
  for (std::size_t i = 0; i < dir.size(); ++i) {
    cur += dir[i];
    if ((dir[i] == '/' && i > 0) || i + 1 == dir.size())
      ::mkdir(cur.c_str(), 0755);
  }
}

double yawOf(const geometry_msgs::Quaternion& q) {
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

}  // namespace

SupervisorRos::SupervisorRos(ros::NodeHandle nh, ros::NodeHandle pnh)
    : nh_(nh), pnh_(pnh), wall_start_(ros::WallTime::now()) {
  const go2_params::RosParamSource p(pnh_);
  std::string scenario_file;
  go2_params::readNonEmpty(p, "scenario", scenario_file);
  go2_params::readNonEmpty(p, "output_dir", output_dir_);
  info_.method = "sa";
  p.getString("method", info_.method);
  int seed = 1, spawn_seed = -1;
  p.getInt("seed", seed);
  p.getInt("spawn_seed", spawn_seed);
  if (spawn_seed < -1)
    go2_params::fail(p, "spawn_seed", std::to_string(spawn_seed), "must be >= -1");
  double budget_s = -1.0;
  p.getDouble("budget_s", budget_s);
  if (!std::isfinite(budget_s) || (budget_s <= 0.0 && budget_s != -1.0))
    go2_params::fail(p, "budget_s", std::to_string(budget_s), "must be > 0, or -1 (scenario's)");
  p.getBool("lockstep/enabled", lockstep_);
  go2_params::readNonNegative(p, "lockstep/input_timeout_s", input_timeout_s_);
  double rtf = 0.0;
  p.getDouble("rtf", rtf);
  std::string sim_ns = "sim";
  p.getString("sim_node", sim_ns);
  p.getString("bundle/service", bundle_service_);
  p.getBool("bundle/keep_evidence", keep_evidence_);
  p.getDouble("bundle/timeout_s", bundle_timeout_s_);
  p.getDouble("bundle/wait_s", bundle_wait_s_);
  if (!std::isfinite(bundle_wait_s_) || bundle_wait_s_ < 0.0)
    go2_params::fail(p, "bundle/wait_s", std::to_string(bundle_wait_s_), "must be >= 0 (wall s)");
  if (!std::isfinite(bundle_timeout_s_) || bundle_timeout_s_ <= 0.0)
    go2_params::fail(p, "bundle/timeout_s", std::to_string(bundle_timeout_s_),
                     "must be > 0 (wall s)");

  go2_sim_bullet::Scenario scenario;
  try {
    scenario = go2_sim_bullet::ScenarioLoader::loadFile(scenario_file);
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("supervisor: ") + e.what());
  }
  info_.scenario = scenario.name;
  info_.scenario_file = scenario_file;
  info_.scenario_sha1 = sha1OfFile(scenario_file);
  info_.scorer = scorerOfMethod(info_.method);
  if (info_.scorer.empty())
    info_.scorer = info_.method;  // check_mission has named it before the launch
  info_.seed = seed;
  info_.spawn_seed = spawn_seed < 0 ? scenario.seed : spawn_seed;
  const go2_sim_bullet::Pose2D start =
      go2_sim_bullet::perturbedSpawn(scenario.spawn, static_cast<std::uint32_t>(info_.spawn_seed));
  info_.start_x_m = start.x_m;
  info_.start_y_m = start.y_m;
  info_.start_yaw_rad = start.yaw_rad;
  info_.runner = "ros";
  info_.budget_s = budget_s > 0.0 ? budget_s : scenario.time_budget_s;
  info_.version = codeVersion();
  info_.sim_mode.lockstep = lockstep_;
  info_.sim_mode.rtf = rtf;
  bool flag = false;
  if (nh_.getParam(sim_ns + "/rigid_base", flag))
    info_.sim_mode.rigid_base = flag;
  if (nh_.getParam(sim_ns + "/odom_drift/enabled", flag))
    info_.sim_mode.odom_drift = flag;
  for (const char* s : {"lidar", "camera", "imu"}) {
    double v = 0.0;
    const std::string f = sim_ns + "/faults/" + s + "/";
    if ((nh_.getParam(f + "dropout_probability", v) && v > 0.0) ||
        (nh_.getParam(f + "stall_duration_s", v) && v > 0.0))
      info_.sim_mode.faults = true;
  }
  // The scorer's weights as the planner got them (params.weights of the result).
  std::string planner_ns = "planner";
  p.getString("planner_node", planner_ns);
  const std::string cls = info_.scorer.substr(info_.scorer.find('/') + 1);
  XmlRpc::XmlRpcValue weights;
  if (nh_.getParam(planner_ns + "/" + cls, weights) &&
      weights.getType() == XmlRpc::XmlRpcValue::TypeStruct) {
    for (auto it = weights.begin(); it != weights.end(); ++it) {
      if (it->second.getType() == XmlRpc::XmlRpcValue::TypeDouble)
        info_.scorer_weights[it->first] = static_cast<double>(it->second);
      else if (it->second.getType() == XmlRpc::XmlRpcValue::TypeInt)
        info_.scorer_weights[it->first] = static_cast<int>(it->second);
    }
  }

  // mission.yaml's `supervisor:` section is this node's private namespace (the node must be
  // named `supervisor`): its keys read as "supervisor/<key>" from the parent namespace.
  SupervisorConfig defaults;
  defaults.budget_s = info_.budget_s;
  config_ = readSupervisorConfig(
      go2_params::RosParamSource(ros::NodeHandle(ros::names::parentNamespace(pnh_.getNamespace()))),
      defaults);
  makeDirs(output_dir_);

  mission_pub_ = nh_.advertise<go2_msgs::MissionStatus>("mission/status", 10, true);
  markers_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("mission/markers", 2, true);
  const auto process = [this] { tryProcess(); };
  auto sub = [&](auto* type_tag, auto& inbox, const std::string& topic, std::string& resolved) {
    using Msg = std::remove_pointer_t<decltype(type_tag)>;
    ros::Subscriber s = go2_lockstep::subscribeInbox<Msg>(nh_, topic, inbox, nullptr, process);
    resolved = s.getTopic();
    return s;
  };
  odom_sub_ = sub(static_cast<nav_msgs::Odometry*>(nullptr), odom_, "odom", odom_topic_);
  frontiers_sub_ = sub(static_cast<go2_msgs::FrontierArray*>(nullptr), frontiers_, "frontiers",
                       frontiers_topic_);
  status_sub_ = sub(static_cast<go2_msgs::ControllerStatus*>(nullptr), status_, "controller/status",
                    status_topic_);
  tracks_sub_ =
      sub(static_cast<go2_msgs::VictimArray*>(nullptr), tracks_, "victims/tracks", tracks_topic_);
  map_sub_ = sub(static_cast<nav_msgs::OccupancyGrid*>(nullptr), map_, "projected_map", map_topic_);
  coverage_sub_ = sub(static_cast<nav_msgs::OccupancyGrid*>(nullptr), coverage_, "coverage_map",
                      coverage_topic_);
  sim_status_sub_ = nh_.subscribe("sim/status", 100, &SupervisorRos::onSimStatus, this);
  sim_status_topic_ = sim_status_sub_.getTopic();
  gt_sub_ = nh_.subscribe("sim/ground_truth/victims", 1, &SupervisorRos::onGroundTruth, this);
  if (lockstep_) {
    lockstep_client_ = std::make_unique<go2_lockstep::LockstepClient>(
        nh_, "supervisor", [this](const go2_lockstep::Watermark& w) {
          pending_.push_back(w);
          tryProcess();
        });
    lockstep_client_->expectInputs(
        {frontiers_sub_, status_sub_, tracks_sub_, map_sub_, coverage_sub_}, input_timeout_s_);
    lockstep_client_->start();
  }
  ROS_INFO("supervisor: %s with %s (%s), seed %d, spawn seed %lld, budget %.0f s -> %s/result.json",
           info_.scenario.c_str(), info_.method.c_str(), lockstep_ ? "lockstep" : "free-running",
           seed, static_cast<long long>(info_.spawn_seed), info_.budget_s, output_dir_.c_str());
}

void SupervisorRos::onGroundTruth(const go2_msgs::VictimArray::ConstPtr& msg) {
  if (have_ground_truth_)
    return;
  std::vector<GroundTruthVictim> victims;
  for (const auto& v : msg->victims)
    victims.push_back({v.label, v.position.x, v.position.y});
  core_ = std::make_unique<MissionSupervisor>(config_, victims);
  have_ground_truth_ = true;
  tryProcess();
}

void SupervisorRos::onSimStatus(const go2_msgs::SimStatus::ConstPtr& msg) {
  sim_status_.push(ns(msg->header.stamp), msg);
  if (msg->message.rfind("ERROR", 0) == 0 && core_ && !finished_) {
    // The simulator has stopped (e.g. a consumer never acknowledged): no watermark will come.
    sim_status_.drain(kAll, [&](std::int64_t, const go2_msgs::SimStatus::ConstPtr& s) {
      SimReport r;
      r.fall_count = s->fall_count;
      r.collision_count = s->collision_count;
      r.fallen = s->state == go2_msgs::SimStatus::FALLEN;
      if (s->message.rfind("ERROR", 0) == 0)
        r.lockstep_error = s->message.substr(6);
      core_->onSimStatus(last_t_s_, r);
    });
    core_->step(last_t_s_ + 1e-3, 0.0, 0.0, 0.0);
    finish();
    return;
  }
  tryProcess();
}

bool SupervisorRos::ready(const go2_lockstep::Watermark& w) const {
  return odom_.ready(w.stamp_ns) && frontiers_.ready(w.stampOf(frontiers_topic_)) &&
         status_.ready(w.stampOf(status_topic_)) && tracks_.ready(w.stampOf(tracks_topic_)) &&
         map_.ready(w.stampOf(map_topic_)) && coverage_.ready(w.stampOf(coverage_topic_)) &&
         sim_status_.ready(w.stampOf(sim_status_topic_));
}

void SupervisorRos::tryProcess() {
  if (!have_ground_truth_ || finished_)
    return;
  if (!bundle_waited_ && (!lockstep_ || !pending_.empty()))
    waitForEvidence();
  if (!lockstep_) {
    if (odom_.queued() > 0)
      process(kAll, nullptr);
    return;
  }
  while (!pending_.empty() && !finished_ && ready(pending_.front())) {
    const go2_lockstep::Watermark w = pending_.front();
    pending_.pop_front();
    process(w.stamp_ns, &w);
    // A periodic consumer of every step: the simulator waits for the supervisor, so no
    // step is missed (the first one included) and the judge never falls behind.
    ros::Time t;
    t.fromNSec(static_cast<std::uint64_t>(w.stamp_ns));
    lockstep_client_->acknowledge(t);
  }
}

void SupervisorRos::feedUpTo(std::int64_t lf, std::int64_t ls, std::int64_t lt, std::int64_t lm,
                             std::int64_t lc, std::int64_t lsim) {
  frontiers_.drain(lf, [&](std::int64_t t, const go2_msgs::FrontierArray::ConstPtr& m) {
    PlannerReport r;
    r.exploration_finished = m->exploration_finished;
    for (const auto& f : m->frontiers) {
      if (static_cast<std::int32_t>(f.id) == m->selected_id) {
        r.has_goal = true;
        r.goal_x_m = f.goal.position.x;
        r.goal_y_m = f.goal.position.y;
      }
    }
    // The planner's own decision (a drifting frontier centroid is not a new goal).
    r.goal_changed = r.has_goal && !m->goal_switch_reason.empty();
    core_->onPlannerCycle(t * 1e-9, r);
  });
  status_.drain(ls, [&](std::int64_t t, const go2_msgs::ControllerStatus::ConstPtr& m) {
    ControllerReport r;
    r.state = static_cast<ControllerState>(m->state);
    r.plan_id = m->plan_stamp.toNSec();
    core_->onControllerStatus(t * 1e-9, r);
  });
  tracks_.drain(lt, [&](std::int64_t t, const go2_msgs::VictimArray::ConstPtr& m) {
    std::vector<TrackReport> tracks;
    for (const auto& v : m->victims) {
      TrackReport r;
      r.id = static_cast<int>(v.id);
      r.state = v.state == go2_msgs::Victim::CONFIRMED  ? TrackState::Confirmed
                : v.state == go2_msgs::Victim::REJECTED ? TrackState::Rejected
                                                        : TrackState::Tentative;
      r.x_m = v.position.x;
      r.y_m = v.position.y;
      tracks.push_back(r);
    }
    core_->onVictimTracks(t * 1e-9, tracks);
  });
  bool areas = false;
  map_.drain(lm, [&](std::int64_t, const nav_msgs::OccupancyGrid::ConstPtr& m) {
    explored_m2_ = knownAreaM2(m->data.data(), m->data.size(), m->info.resolution);
    areas = true;
  });
  coverage_.drain(lc, [&](std::int64_t, const nav_msgs::OccupancyGrid::ConstPtr& m) {
    covered_m2_ = cameraCoveredAreaM2(m->data.data(), m->data.size(), m->info.resolution);
    areas = true;
  });
  if (areas)
    core_->onMapAreas(last_t_s_, explored_m2_, covered_m2_);
  sim_status_.drain(lsim, [&](std::int64_t t, const go2_msgs::SimStatus::ConstPtr& s) {
    SimReport r;
    r.fall_count = s->fall_count;
    r.collision_count = s->collision_count;
    r.fallen =
        s->state == go2_msgs::SimStatus::FALLEN || s->state == go2_msgs::SimStatus::RECOVERING;
    if (s->message.rfind("ERROR", 0) == 0)
      r.lockstep_error = s->message.substr(6);
    core_->onSimStatus(t * 1e-9, r);
  });
}

void SupervisorRos::process(std::int64_t t_ns, const go2_lockstep::Watermark* w) {
  // Step k: the components' reports up to the watermark, then the base pose at t_k.
  if (w) {
    feedUpTo(w->stampOf(frontiers_topic_), w->stampOf(status_topic_), w->stampOf(tracks_topic_),
             w->stampOf(map_topic_), w->stampOf(coverage_topic_), w->stampOf(sim_status_topic_));
  } else {
    feedUpTo(kAll, kAll, kAll, kAll, kAll, kAll);
  }
  const nav_msgs::Odometry::ConstPtr* odom = odom_.take(t_ns);
  if (!odom)
    return;
  const auto& pose = (*odom)->pose.pose;
  const double t_s = (*odom)->header.stamp.toSec();
  last_t_s_ = t_s;
  last_x_m_ = pose.position.x;
  last_y_m_ = pose.position.y;
  core_->step(t_s, pose.position.x, pose.position.y, yawOf(pose.orientation));
  publishStatus(t_s, false);
  if (core_->finished())
    finish();
}

void SupervisorRos::publishStatus(double t_s, bool force) {
  const SupervisorStatus s = core_->status();
  const bool changed = s.outcome != last_outcome_ || s.victims_confirmed != last_victims_;
  if (!force && !changed && last_status_pub_s_ >= 0.0 && t_s - last_status_pub_s_ < 1.0 - 1e-6)
    return;
  last_status_pub_s_ = t_s;
  last_outcome_ = s.outcome;
  last_victims_ = s.victims_confirmed;
  auto m = boost::make_shared<go2_msgs::MissionStatus>();
  m->header.stamp = ros::Time(t_s);
  switch (s.outcome) {
    case Outcome::Running:
      m->state = go2_msgs::MissionStatus::RUNNING;
      break;
    case Outcome::Completed:
      m->state = go2_msgs::MissionStatus::COMPLETED;
      break;
    case Outcome::Explored:
      m->state = go2_msgs::MissionStatus::EXPLORED;
      break;
    case Outcome::TimedOut:
      m->state = go2_msgs::MissionStatus::TIMED_OUT;
      break;
    case Outcome::Failed:
      m->state = go2_msgs::MissionStatus::FAILED;
      break;
  }
  m->elapsed_s = s.elapsed_s;
  m->budget_s = info_.budget_s;
  m->victims_confirmed = static_cast<std::uint32_t>(s.victims_confirmed);
  m->victims_total = static_cast<std::uint32_t>(s.victims_total);
  m->first_victim_time_s = s.first_victim_time_s;
  m->path_length_m = s.path_length_m;
  m->method = info_.method;
  m->scenario = info_.scenario;
  m->seed = static_cast<std::uint32_t>(info_.seed);
  m->message = s.reason;
  mission_pub_.publish(m);
  if (markers_pub_.getNumSubscribers() > 0) {  // the status as text above the robot (rviz)
    auto arr = boost::make_shared<visualization_msgs::MarkerArray>();
    visualization_msgs::Marker t;
    t.header.frame_id = "map";
    t.header.stamp = m->header.stamp;
    t.ns = "mission";
    t.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
    t.pose.position.x = last_x_m_;
    t.pose.position.y = last_y_m_;
    t.pose.position.z = 1.6;
    t.pose.orientation.w = 1.0;
    t.scale.z = 0.45;
    t.color.r = t.color.g = t.color.b = t.color.a = 1.0f;
    char buf[256];
    std::snprintf(buf, sizeof(buf), "%s %s | t %.0f/%.0f s | victims %u/%u | %.0f m",
                  toString(s.outcome), info_.method.c_str(), s.elapsed_s, info_.budget_s,
                  m->victims_confirmed, m->victims_total, s.path_length_m);
    t.text = buf;
    arr->markers.push_back(t);
    markers_pub_.publish(arr);
  }
}

void SupervisorRos::finish() {
  if (finished_)
    return;
  finished_ = true;
  const MissionMetrics metrics = core_->metrics();
  const std::string path = output_dir_ + "/result.json";
  publishStatus(last_t_s_, true);
  // Before the result: a reader never sees a complete result whose bundle is unfinished.
  writeBundle(metrics.outcome);
  try {
    writeResultJson(path, info_, metrics, (ros::WallTime::now() - wall_start_).toSec());
    ROS_INFO("supervisor: mission %s (%s) at %.1f s; result %s", toString(metrics.outcome),
             metrics.reason.c_str(), metrics.mission_time_s, path.c_str());
  } catch (const std::exception& e) {
    ROS_FATAL("supervisor: %s", e.what());
  }
  // The mission is over: end the launch (the supervisor is required).
  ros::requestShutdown();
}

void SupervisorRos::waitForEvidence() {
  // Before the first step is judged (in lockstep: acknowledged), so the evidence node's bag
  // starts with the mission. A wall-clock wait at the start only, as LockstepClient's wait
  // for its inputs' publishers: it changes no message of any consumer.
  bundle_waited_ = true;
  if (bundle_service_.empty())
    return;
  const ros::WallTime t0 = ros::WallTime::now();
  while (!ros::service::exists(bundle_service_, false) && ros::ok()) {
    if ((ros::WallTime::now() - t0).toSec() > bundle_wait_s_) {
      ROS_WARN(
          "supervisor: %s not there after %.0f s (bundle/wait_s); a failure bundle will lack "
          "the start of the mission",
          bundle_service_.c_str(), bundle_wait_s_);
      return;
    }
    ros::WallDuration(0.02).sleep();
  }
}

void SupervisorRos::writeBundle(Outcome outcome) {
  if (bundle_service_.empty() || (outcome == Outcome::Completed && !keep_evidence_))
    return;
  const ros::WallTime t0 = ros::WallTime::now();
  auto elapsed = [&] { return (ros::WallTime::now() - t0).toSec(); };
  bool up = false;
  while (!(up = ros::service::exists(bundle_service_, false)) &&
         elapsed() < std::min(10.0, bundle_timeout_s_) && ros::ok())
    ros::WallDuration(0.1).sleep();
  if (!up) {
    ROS_WARN("supervisor: no failure bundle: service %s is not there", bundle_service_.c_str());
    return;
  }
  // The call in its own thread, so a hung evidence node cannot keep the result from being
  // written: after bundle_timeout_s the result lists whatever is there (nothing, as the
  // node renames its folder into place last).
  auto done = std::make_shared<std::promise<std::string>>();  // "" = success, else why not
  std::future<std::string> reply = done->get_future();
  std::thread([done, name = bundle_service_]() {
    std_srvs::Trigger srv;
    if (!ros::service::call(name, srv))
      done->set_value("the call of " + name + " failed");
    else
      done->set_value(srv.response.success ? std::string() : srv.response.message);
  }).detach();
  const double left_s = std::max(0.0, bundle_timeout_s_ - elapsed());
  if (reply.wait_for(std::chrono::duration<double>(left_s)) != std::future_status::ready) {
    ROS_WARN("supervisor: the failure bundle took more than %.0f s (bundle/timeout_s); not waiting",
             bundle_timeout_s_);
  } else {
    const std::string err = reply.get();
    if (!err.empty())
      ROS_WARN("supervisor: failure bundle incomplete: %s", err.c_str());
  }
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(output_dir_) / "bundle";
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    return;
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.is_regular_file(ec))
      files.push_back("bundle/" + e.path().filename().string());
  std::sort(files.begin(), files.end());
  info_.bundle_dir = "bundle";
  info_.bundle_files = files;
  ROS_INFO("supervisor: failure bundle %s (%zu files) in %.1f s wall", dir.c_str(), files.size(),
           elapsed());
}

}  // namespace go2_rescue
