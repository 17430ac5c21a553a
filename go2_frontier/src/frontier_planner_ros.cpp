#include "frontier_planner_ros.h"

#include <geometry_msgs/PointStamped.h>
#include <go2_params_ros/ros_param_source.h>
#include <std_msgs/Header.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace go2_frontier {

namespace {

geometry_msgs::Quaternion yawQuaternion(double yaw) {
  tf2::Quaternion q;
  q.setRPY(0.0, 0.0, yaw);
  return tf2::toMsg(q);
}

ros::Time fromNs(int64_t ns) {
  ros::Time t;
  t.fromNSec(static_cast<uint64_t>(std::max<int64_t>(ns, 0)));
  return t;
}

}  // namespace

FrontierPlannerRos::FrontierPlannerRos(ros::NodeHandle nh, ros::NodeHandle pnh)
    : nh_(nh),
      pnh_(pnh),
      loader_("go2_frontier", "go2_frontier::FrontierScorer"),
      tf_listener_(tf_buffer_, nh) {
  const go2_params::RosParamSource params(pnh_);
  try {
    config_ = readFrontierPlannerConfig(params);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(std::string("frontier_planner: ") + e.what());
  }
  loadScorer();
  try {
    mission_ = std::make_unique<FrontierMission>(config_.core, config_.mission, scorer_);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(std::string("frontier_planner: parameter ") + e.what());
  }
  period_ns_ = std::max<int64_t>(1, std::llround(1e9 / config_.planner_frequency_hz));
  frontiers_pub_ = nh_.advertise<go2_msgs::FrontierArray>("frontiers", 2, true);
  plan_pub_ = nh_.advertise<nav_msgs::Path>("plan", 2, true);
  markers_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("frontier_markers", 2, true);
  stats_pub_ = pnh_.advertise<diagnostic_msgs::DiagnosticStatus>("stats", 1, true);
  if (config_.lockstep) {
    // Periodic lockstep consumer "planner": inputs wait in inboxes for the watermark of
    // the step that may use them; cycles run at multiples of the period (sim time).
    ls_queue_ = std::make_unique<go2_lockstep::WatermarkQueue>(
        [this](const go2_lockstep::Watermark& w) { return lockstepReady(w); },
        [this](const go2_lockstep::Watermark& w) { lockstepStep(w); });
    const auto poll = [this] { ls_queue_->poll(); };
    const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
    using go2_lockstep::subscribeInbox;
    map_sub_ = subscribeInbox<nav_msgs::OccupancyGrid>(nh_, "projected_map", map_in_, &gate_mutex_,
                                                       poll, hints);
    coverage_sub_ = subscribeInbox<nav_msgs::OccupancyGrid>(nh_, "coverage_map", coverage_in_,
                                                            &gate_mutex_, poll, hints);
    terrain_sub_ = subscribeInbox<nav_msgs::OccupancyGrid>(nh_, "terrain_map", terrain_in_,
                                                           &gate_mutex_, poll, hints);
    cues_sub_ = subscribeInbox<go2_msgs::VictimCueArray>(nh_, "victims/cues", cues_in_,
                                                         &gate_mutex_, poll, hints);
    status_sub_ = subscribeInbox<go2_msgs::ControllerStatus>(nh_, "controller/status", status_in_,
                                                             &gate_mutex_, poll, hints);
    ls_client_ = std::make_unique<go2_lockstep::LockstepClient>(
        nh_, "planner", [this](const go2_lockstep::Watermark& w) {
          std::lock_guard<std::mutex> lock(gate_mutex_);
          ls_queue_->push(w);
        });
    ls_client_->expectInputs({map_sub_, coverage_sub_, terrain_sub_, cues_sub_, status_sub_},
                             config_.lockstep_input_timeout_s);
    ls_client_->start();
  } else {
    map_sub_ = nh_.subscribe("projected_map", 2, &FrontierPlannerRos::onMap, this);
    coverage_sub_ = nh_.subscribe("coverage_map", 2, &FrontierPlannerRos::onCoverage, this);
    terrain_sub_ = nh_.subscribe("terrain_map", 2, &FrontierPlannerRos::onTerrain, this);
    cues_sub_ = nh_.subscribe("victims/cues", 5, &FrontierPlannerRos::onCues, this);
    status_sub_ = nh_.subscribe("controller/status", 20, &FrontierPlannerRos::onStatus, this);
    timer_ = nh_.createTimer(ros::Duration(1.0 / config_.planner_frequency_hz),
                             &FrontierPlannerRos::onTimer, this);
  }
  ROS_INFO_NAMED("frontier_planner", "frontier_planner: scorer %s, %.2f Hz%s, robot frame %s",
                 config_.scorer.c_str(), config_.planner_frequency_hz,
                 config_.lockstep ? " (lockstep)" : "", config_.robot_base_frame.c_str());
}

void FrontierPlannerRos::loadScorer() {
  const std::string& name = config_.scorer;
  const std::vector<std::string> declared = loader_.getDeclaredClasses();
  auto available = [&declared]() {
    std::string list;
    for (const std::string& d : declared) {
      list += (list.empty() ? "" : ", ") + d;
    }
    return list.empty() ? std::string("(none)") : list;
  };
  if (std::find(declared.begin(), declared.end(), name) == declared.end()) {
    throw std::runtime_error(
        "frontier_planner: parameter '" + pnh_.resolveName("scorer") + "' = '" + name +
        "' is not a declared go2_frontier scorer; available: " + available() +
        ". Check the spelling and that the package exporting it is built and sourced "
        "(rospack plugins --attrib=plugin go2_frontier).");
  }
  try {
    scorer_ = loader_.createSharedInstance(name);
  } catch (const pluginlib::PluginlibException& e) {
    throw std::runtime_error("frontier_planner: scorer '" + name +
                             "' is declared but could not be loaded: " + e.what() +
                             ". Check that its library is built (devel/lib) and that the "
                             "library path in its plugin XML matches the CMake target.");
  }
  // Weights live under the plugin's namespace: ~<ClassName>/<weight>.
  const go2_params::RosParamSource params(pnh_);
  const std::string ns = scorerNamespace(name);
  if (!params.has(ns)) {
    ROS_WARN_NAMED("frontier_planner",
                   "frontier_planner: no parameters under %s, scorer %s uses its defaults",
                   pnh_.resolveName(ns).c_str(), name.c_str());
  }
  std::vector<std::string> unused;
  try {
    unused = initializeScorer(*scorer_, name, params);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(std::string("frontier_planner: ") + e.what());
  }
  for (const std::string& key : unused) {
    ROS_WARN_NAMED("frontier_planner", "frontier_planner: %s is not used by %s (typo?)",
                   key.c_str(), name.c_str());
  }
}

bool FrontierPlannerRos::toGrid(const nav_msgs::OccupancyGrid& msg, const char* topic,
                                OccupancyGrid& out) {
  const auto& info = msg.info;
  const auto& q = info.origin.orientation;
  const double yaw = std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
  const char* problem = nullptr;
  if (info.width == 0 || info.height == 0) {
    problem = "info.width/info.height is 0";
  } else if (msg.data.size() != static_cast<size_t>(info.width) * info.height) {
    problem = "data size differs from info.width * info.height";
  } else if (!std::isfinite(info.resolution) || info.resolution <= 0.0f) {
    problem = "info.resolution is not > 0";
  } else if (std::abs(yaw) > 1e-3) {
    problem = "info.origin has a yaw (rotated grids are not supported)";
  } else if (!msg.header.frame_id.empty() && msg.header.frame_id != config_.global_frame) {
    problem = "header.frame_id is not the global_frame";
  }
  if (problem) {
    ++bad_maps_;
    ROS_ERROR_THROTTLE_NAMED(5.0, "frontier_planner",
                             "frontier_planner: %s dropped: %s (%lu so far)", topic, problem,
                             static_cast<unsigned long>(bad_maps_));
    return false;
  }
  out = OccupancyGrid(static_cast<int>(info.width), static_cast<int>(info.height), info.resolution,
                      Eigen::Vector2d(info.origin.position.x, info.origin.position.y),
                      std::vector<int8_t>(msg.data.begin(), msg.data.end()));
  return true;
}

void FrontierPlannerRos::onMap(const nav_msgs::OccupancyGrid::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  have_map_ = toGrid(*msg, "projected_map", map_) || have_map_;
}

void FrontierPlannerRos::onCoverage(const nav_msgs::OccupancyGrid::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  have_coverage_ = toGrid(*msg, "coverage_map", coverage_) || have_coverage_;
}

void FrontierPlannerRos::onTerrain(const nav_msgs::OccupancyGrid::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  have_terrain_ = toGrid(*msg, "terrain_map", terrain_) || have_terrain_;
}

void FrontierPlannerRos::onCues(const go2_msgs::VictimCueArray::ConstPtr& msg) {
  std::vector<VictimCuePoint> cues;
  cues.reserve(msg->cues.size());
  for (const go2_msgs::VictimCue& c : msg->cues) {
    const std::string& frame =
        !c.header.frame_id.empty() ? c.header.frame_id : msg->header.frame_id;
    geometry_msgs::PointStamped p;
    p.header.frame_id = frame.empty() ? config_.global_frame : frame;
    p.point = c.position;
    if (!std::isfinite(p.point.x) || !std::isfinite(p.point.y) || !std::isfinite(c.confidence)) {
      ++bad_cues_;
      continue;
    }
    if (p.header.frame_id != config_.global_frame) {
      try {
        p = tf_buffer_.transform(p, config_.global_frame, ros::Duration(0.0));
      } catch (const tf2::TransformException& e) {
        ++bad_cues_;
        ROS_WARN_THROTTLE_NAMED(5.0, "frontier_planner",
                                "frontier_planner: cue in %s dropped (%s); %lu bad cues so far",
                                p.header.frame_id.c_str(), e.what(),
                                static_cast<unsigned long>(bad_cues_));
        continue;
      }
    }
    VictimCuePoint cue;
    cue.position_m = Eigen::Vector2d(p.point.x, p.point.y);
    cue.confidence = std::clamp(static_cast<double>(c.confidence), 0.0, 1.0);
    cues.push_back(cue);
  }
  std::lock_guard<std::mutex> lock(mutex_);
  cues_ = std::move(cues);
}

void FrontierPlannerRos::onStatus(const go2_msgs::ControllerStatus::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto state = static_cast<ControllerState>(msg->state);
  const bool replan =
      mission_->onControllerStatus(state, static_cast<int64_t>(msg->plan_stamp.toNSec()));
  if (!replan) {
    return;  // not about the plan in force, already handled, or not terminal
  }
  if (state == ControllerState::kAborted) {
    ROS_WARN_NAMED("frontier_planner",
                   "frontier_planner: goal aborted (%s): blacklisted unless this cycle's map shows "
                   "it in or beside an obstacle",
                   msg->message.c_str());
  }
  // In lockstep the next cycle is the next multiple of the period (sim time):
  // a cycle at the status' arrival would depend on the wall clock.
  if (!config_.lockstep) {
    planCycle(state == ControllerState::kReached ? "goal reached" : "goal aborted",
              ros::Time::now(), false);
  }
}

void FrontierPlannerRos::onTimer(const ros::TimerEvent&) {
  std::lock_guard<std::mutex> lock(mutex_);
  planCycle("timer", ros::Time::now(), false);
}

bool FrontierPlannerRos::lockstepReady(const go2_lockstep::Watermark& w) const {
  if (w.stamp_ns % period_ns_ != 0)
    return true;  // not a cycle of ours: nothing to wait for
  return map_in_.ready(w.stampOf(map_sub_.getTopic())) &&
         coverage_in_.ready(w.stampOf(coverage_sub_.getTopic())) &&
         terrain_in_.ready(w.stampOf(terrain_sub_.getTopic())) &&
         cues_in_.ready(w.stampOf(cues_sub_.getTopic())) &&
         status_in_.ready(w.stampOf(status_sub_.getTopic()));
}

// A cycle at t_k (a multiple of the period): the maps, cues and controller statuses the
// watermark of k admits (statuses in order), then plan, publish, acknowledge.
void FrontierPlannerRos::lockstepStep(const go2_lockstep::Watermark& w) {
  if (w.stamp_ns % period_ns_ != 0)
    return;
  auto takeNew = [&](auto& box, const ros::Subscriber& sub, auto apply) {
    const int64_t before = box.currentStamp();
    const auto* m = box.take(w.stampOf(sub.getTopic()));
    if (m && box.currentStamp() != before)
      apply(*m);
  };
  takeNew(map_in_, map_sub_, [this](const auto& m) { onMap(m); });
  takeNew(coverage_in_, coverage_sub_, [this](const auto& m) { onCoverage(m); });
  takeNew(terrain_in_, terrain_sub_, [this](const auto& m) { onTerrain(m); });
  takeNew(cues_in_, cues_sub_, [this](const auto& m) { onCues(m); });
  status_in_.drain(w.stampOf(status_sub_.getTopic()),
                   [this](int64_t, const go2_msgs::ControllerStatus::ConstPtr& m) { onStatus(m); });
  std::lock_guard<std::mutex> lock(mutex_);
  last_cycle_index_ = w.stamp_ns / period_ns_;
  planCycle("lockstep", fromNs(w.stamp_ns), true);
}

bool FrontierPlannerRos::lookupRobot(const ros::Time& stamp, bool wait_for_stamp,
                                     Eigen::Vector2d& robot_m) {
  const std::string& target = config_.global_frame;
  const std::string& source = config_.robot_base_frame;
  try {
    geometry_msgs::TransformStamped t;
    if (wait_for_stamp) {
      // Lockstep: the pose at exactly this cycle's sim time (odom -> base is
      // published at every boundary, right after /clock). Sim time stands still
      // while the simulator waits for us, so bound the wait by the wall clock.
      const ros::WallTime deadline =
          ros::WallTime::now() + ros::WallDuration(std::max(2.0, 10.0 * config_.tf_timeout_s));
      std::string error;
      while (!tf_buffer_.canTransform(target, source, stamp, &error)) {
        if (ros::WallTime::now() > deadline || !ros::ok()) {
          throw tf2::TransformException(error);
        }
        ros::WallDuration(0.001).sleep();
      }
      t = tf_buffer_.lookupTransform(target, source, stamp);
    } else {
      t = tf_buffer_.lookupTransform(target, source, ros::Time(0),
                                     ros::Duration(config_.tf_timeout_s));
    }
    robot_m = Eigen::Vector2d(t.transform.translation.x, t.transform.translation.y);
    if (!robot_m.allFinite()) {
      throw tf2::TransformException("the transform is not finite");
    }
    return true;
  } catch (const tf2::TransformException& e) {
    ++tf_failures_;
    ROS_WARN_THROTTLE_NAMED(
        5.0, "frontier_planner", "frontier_planner: no transform %s -> %s (%s); %lu cycles skipped",
        target.c_str(), source.c_str(), e.what(), static_cast<unsigned long>(tf_failures_));
    return false;
  }
}

void FrontierPlannerRos::planCycle(const char* reason, const ros::Time& now, bool lockstep) {
  MissionStep step;
  bool ran = false;
  Eigen::Vector2d robot_m;
  if (!have_map_) {
    ++cycles_without_map_;
    ROS_WARN_THROTTLE_NAMED(10.0, "frontier_planner",
                            "frontier_planner: waiting for projected_map");
  } else if (lookupRobot(now, lockstep, robot_m)) {
    ++cycles_;
    CycleInput in;
    in.map = &map_;
    in.coverage = have_coverage_ ? &coverage_ : nullptr;
    in.terrain = have_terrain_ ? &terrain_ : nullptr;
    in.cues = cues_;
    in.robot_m = robot_m;
    in.now_s = now.toSec();
    const MissionState before = mission_->state();
    step = mission_->step(in);
    ran = true;
    const CycleResult& result = step.cycle;
    non_finite_features_ += static_cast<uint64_t>(std::max(0, result.non_finite_features));
    plans_ += step.new_plan ? 1 : 0;
    if (step.switch_reason != GoalSwitchReason::kNone) {
      ++switches_[toString(step.switch_reason)];
    }
    ROS_DEBUG_NAMED("frontier_planner", "frontier_planner: cycle (%s): %zu candidates, %d dropped",
                    reason, result.candidates.size(), result.unreachable_dropped);
    if (result.blacklist_cleared) {
      ROS_WARN_NAMED("frontier_planner",
                     "frontier_planner: only blacklisted frontiers left, blacklist cleared to "
                     "try them again (blacklist_retries %d)",
                     config_.core.selector.blacklist_retries);
    }
    if (result.abort_withdrawn) {
      ROS_INFO_NAMED("frontier_planner",
                     "frontier_planner: the aborted goal is in or beside an obstacle on this map "
                     "(its frontier moved): dropped, not blacklisted");
    }
    if (step.blocked_lifted > 0) {
      ROS_WARN_NAMED("frontier_planner",
                     "frontier_planner: no frontier reachable with %d blocked spots in force, "
                     "%d left beyond them: blocked spots lifted (blocked_spot_lift)",
                     step.blocked_lifted, result.open_unreachable);
    }
    if (step.unreachable_left > 0) {
      ROS_WARN_NAMED("frontier_planner",
                     "frontier_planner: only frontiers behind passages too narrow for the robot "
                     "left for %.0f s: exploration finished, %d given up (unreachable_finish_s)",
                     config_.mission.unreachable_finish_s, step.unreachable_left);
    }
    if (result.goal_timed_out) {
      ROS_WARN_NAMED("frontier_planner",
                     "frontier_planner: no progress for %.1f s, goal blacklisted",
                     config_.core.selector.progress_timeout_s);
    }
    if (step.switch_reason != GoalSwitchReason::kNone) {
      const bool has = result.selected >= 0;
      const Eigen::Vector2d g =
          has ? result.candidates[static_cast<size_t>(result.selected)].cluster.goal_m
              : Eigen::Vector2d::Zero();
      ROS_INFO_NAMED(
          "frontier_planner", "frontier_planner: goal switch (%s) at %.2f s -> %s",
          toString(step.switch_reason), now.toSec(),
          has ? ("(" + std::to_string(g.x()) + ", " + std::to_string(g.y()) + ")").c_str()
              : "none");
    }
    if (step.state == MissionState::kRobotBlocked) {
      ++robot_blocked_cycles_;
      ROS_WARN_THROTTLE_NAMED(5.0, "frontier_planner",
                              "frontier_planner: robot at (%.2f, %.2f) is not on a traversable "
                              "cell (within start_search_radius_m); not planning",
                              robot_m.x(), robot_m.y());
    }
    if (step.state != before && step.state == MissionState::kFinished) {
      ROS_INFO_NAMED("frontier_planner",
                     "frontier_planner: no frontier left, exploration finished");
    } else if (step.state != before && step.state == MissionState::kNoReachableFrontier) {
      ROS_WARN_NAMED("frontier_planner",
                     "frontier_planner: %d frontiers left but none reachable: not finished, "
                     "stopping",
                     result.open_unreachable);
    }
    if (step.astar_failed) {
      ++astar_failures_;
      ROS_WARN_NAMED("frontier_planner", "frontier_planner: A* found no path to the goal");
    }
    if (step.new_plan && !lockstep) {
      publishPlan(step.plan);
    }
  }
  if (lockstep) {
    // Every cycle, before the ack: the plan in force (unchanged stamp when the
    // goal is unchanged; the empty stop plan when there is none) and the frontiers.
    publishPlan(mission_->ensurePlan(now.toSec()));
    publishFrontiers(now, ran ? &step : nullptr);
    if (ran && config_.visualize) {
      publishMarkers(step.cycle);
    }
    publishStats();
    ls_client_->published(plan_pub_.getTopic(), plan_stamp_sent_);
    ls_client_->published(frontiers_pub_.getTopic(), now);
    ls_client_->acknowledge(now);
    return;
  }
  if (ran) {
    publishFrontiers(now, &step);
    if (config_.visualize) {
      publishMarkers(step.cycle);
    }
  }
  publishStats();
}

void FrontierPlannerRos::publishStats() {
  auto stats = boost::make_shared<diagnostic_msgs::DiagnosticStatus>();
  diagnostic_msgs::DiagnosticStatus& s = *stats;
  s.name = pnh_.getNamespace();
  s.hardware_id = config_.scorer;
  s.message = toString(mission_->state());
  const bool bad =
      tf_failures_ + bad_maps_ + bad_cues_ + astar_failures_ + non_finite_features_ > 0;
  s.level = bad ? diagnostic_msgs::DiagnosticStatus::WARN : diagnostic_msgs::DiagnosticStatus::OK;
  auto add = [&s](const std::string& key, uint64_t v) {
    diagnostic_msgs::KeyValue kv;
    kv.key = key;
    kv.value = std::to_string(v);
    s.values.push_back(kv);
  };
  add("cycles", cycles_);
  add("cycles_without_map", cycles_without_map_);
  add("tf_failures", tf_failures_);
  add("bad_maps", bad_maps_);
  add("bad_cues", bad_cues_);
  add("astar_failures", astar_failures_);
  add("robot_blocked_cycles", robot_blocked_cycles_);
  add("non_finite_features", non_finite_features_);
  add("plans", plans_);
  for (const auto& kv : switches_) {
    add("switches_" + kv.first, kv.second);
  }
  stats_pub_.publish(stats);
}

void FrontierPlannerRos::publishPlan(const Plan& plan) {
  auto path = boost::make_shared<nav_msgs::Path>();
  path->header.stamp = fromNs(plan.stamp_ns);  // the plan id
  path->header.frame_id = config_.global_frame;
  const std::vector<Eigen::Vector2d>& plan_m = plan.poses_m;
  path->poses.resize(plan_m.size());
  for (size_t i = 0; i < plan_m.size(); ++i) {
    geometry_msgs::PoseStamped& ps = path->poses[i];
    ps.header = path->header;
    ps.pose.position.x = plan_m[i].x();
    ps.pose.position.y = plan_m[i].y();
    // Along the path; the last pose faces the frontier so the camera looks at it.
    const Eigen::Vector2d d = i + 1 < plan_m.size() ? Eigen::Vector2d(plan_m[i + 1] - plan_m[i])
                                                    : Eigen::Vector2d(plan.look_at_m - plan_m[i]);
    ps.pose.orientation = yawQuaternion(d.squaredNorm() > 0.0 ? std::atan2(d.y(), d.x()) : 0.0);
  }
  plan_pub_.publish(path);
  plan_stamp_sent_ = path->header.stamp;
}

void FrontierPlannerRos::publishFrontiers(const ros::Time& now, const MissionStep* step) {
  auto out = boost::make_shared<go2_msgs::FrontierArray>();
  out->header.stamp = now;
  out->header.frame_id = config_.global_frame;
  out->method = config_.scorer;
  out->selected_id = -1;
  out->exploration_finished = mission_->finished();
  out->plan_stamp = fromNs(mission_->plan().stamp_ns);
  out->mission_state = toString(mission_->state());
  if (!step) {
    frontiers_pub_.publish(out);
    return;
  }
  const CycleResult& result = step->cycle;
  out->selected_id = result.selected;
  out->goal_switch_reason = toString(step->switch_reason);
  out->unreachable_frontiers = static_cast<uint32_t>(std::max(0, result.open_unreachable));
  out->frontiers.resize(result.candidates.size());
  for (size_t i = 0; i < result.candidates.size(); ++i) {
    const FrontierCandidate& c = result.candidates[i];
    go2_msgs::Frontier& f = out->frontiers[i];
    f.id = static_cast<uint32_t>(i);
    f.size_cells = static_cast<uint32_t>(c.cluster.cells.size());
    f.cells.resize(c.cluster.cells.size());
    for (size_t k = 0; k < c.cluster.cells.size(); ++k) {
      const Eigen::Vector2d p = map_.cellCenter(c.cluster.cells[k]);
      f.cells[k].x = p.x();
      f.cells[k].y = p.y();
    }
    f.centroid.x = c.cluster.centroid_m.x();
    f.centroid.y = c.cluster.centroid_m.y();
    f.goal.position.x = c.cluster.goal_m.x();
    f.goal.position.y = c.cluster.goal_m.y();
    const Eigen::Vector2d look = c.cluster.centroid_m - c.cluster.goal_m;
    f.goal.orientation =
        yawQuaternion(look.squaredNorm() > 0.0 ? std::atan2(look.y(), look.x()) : 0.0);
    const FrontierFeatures& x = c.features;
    f.info_gain = x.info_gain_cells;
    f.observation_deficit = x.observation_deficit_m2;
    f.rescue_relevance = x.rescue_relevance;
    f.terrain_penalty = x.terrain_penalty;
    f.travel_cost = x.travel_cost_m;
    f.terrain_uncertainty = x.terrain_uncertainty;
    f.terrain_max = x.terrain_max;
    f.info_gain_norm = x.info_gain_norm;
    f.observation_deficit_norm = x.observation_deficit_norm;
    f.rescue_relevance_norm = x.rescue_relevance_norm;
    f.terrain_penalty_norm = x.terrain_penalty_norm;
    f.terrain_uncertainty_norm = x.terrain_uncertainty_norm;
    f.travel_cost_norm = x.travel_cost_norm;
    f.score = c.score;
    f.path_length_m = static_cast<int>(i) == result.selected && !result.plan_m.empty()
                          ? result.plan_length_m
                          : x.travel_cost_m;
    f.blacklisted = c.blacklisted;
  }
  frontiers_pub_.publish(out);
}

void FrontierPlannerRos::publishMarkers(const CycleResult& result) {
  auto out = boost::make_shared<visualization_msgs::MarkerArray>();
  visualization_msgs::Marker clear;
  clear.header.frame_id = config_.global_frame;
  clear.action = visualization_msgs::Marker::DELETEALL;
  out->markers.push_back(clear);
  const ros::Time now = ros::Time::now();
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  for (const FrontierCandidate& c : result.candidates) {
    if (!c.blacklisted && std::isfinite(c.score)) {
      lo = std::min(lo, c.score);
      hi = std::max(hi, c.score);
    }
  }
  auto base = [&](const std::string& ns, int id, int type) {
    visualization_msgs::Marker m;
    m.header.frame_id = config_.global_frame;
    m.header.stamp = now;
    m.ns = ns;
    m.id = id;
    m.type = type;
    m.action = visualization_msgs::Marker::ADD;
    m.pose.orientation.w = 1.0;
    m.color.a = 1.0;
    return m;
  };
  const double res = map_.resolution_m();
  for (size_t i = 0; i < result.candidates.size(); ++i) {
    const FrontierCandidate& c = result.candidates[i];
    visualization_msgs::Marker m =
        base("frontiers", static_cast<int>(i), visualization_msgs::Marker::CUBE_LIST);
    m.scale.x = m.scale.y = res;
    m.scale.z = 0.05;
    if (c.blacklisted || !std::isfinite(c.score)) {
      m.color.r = m.color.g = m.color.b = 0.5f;  // grey
    } else {
      // red (lowest J) -> green (highest J)
      const double t = hi > lo ? (c.score - lo) / (hi - lo) : 1.0;
      m.color.r = static_cast<float>(1.0 - t);
      m.color.g = static_cast<float>(t);
      m.color.b = 0.0f;
    }
    for (int cell : c.cluster.cells) {
      geometry_msgs::Point p;
      p.x = map_.cellCenter(cell).x();
      p.y = map_.cellCenter(cell).y();
      m.points.push_back(p);
    }
    out->markers.push_back(m);
  }
  // Labels of the top few candidates with their term breakdown.
  std::vector<size_t> order(result.candidates.size());
  for (size_t i = 0; i < order.size(); ++i) {
    order[i] = i;
  }
  std::stable_sort(order.begin(), order.end(), [&result](size_t a, size_t b) {
    return result.candidates[a].score > result.candidates[b].score;
  });
  for (size_t k = 0; k < order.size() && static_cast<int>(k) < config_.label_top_n; ++k) {
    const FrontierCandidate& c = result.candidates[order[k]];
    const FrontierFeatures& f = c.features;
    visualization_msgs::Marker m =
        base("labels", static_cast<int>(k), visualization_msgs::Marker::TEXT_VIEW_FACING);
    m.pose.position.x = c.cluster.centroid_m.x();
    m.pose.position.y = c.cluster.centroid_m.y();
    m.pose.position.z = 0.6;
    m.scale.z = 0.25;
    m.color.r = m.color.g = m.color.b = 1.0f;
    char text[200];
    std::snprintf(text, sizeof(text), "#%zu J=%.2f\nI %.2f O %.2f R %.2f T %.2f D %.2f (%.1f m)",
                  order[k], c.score, f.info_gain_norm, f.observation_deficit_norm,
                  f.rescue_relevance_norm, f.terrain_penalty_norm, f.travel_cost_norm,
                  f.travel_cost_m);
    m.text = text;
    out->markers.push_back(m);
  }
  if (result.selected >= 0) {
    const FrontierCandidate& c = result.candidates[static_cast<size_t>(result.selected)];
    visualization_msgs::Marker g = base("goal", 0, visualization_msgs::Marker::ARROW);
    g.pose.position.x = c.cluster.goal_m.x();
    g.pose.position.y = c.cluster.goal_m.y();
    const Eigen::Vector2d look = c.cluster.centroid_m - c.cluster.goal_m;
    g.pose.orientation =
        yawQuaternion(look.squaredNorm() > 0.0 ? std::atan2(look.y(), look.x()) : 0.0);
    g.scale.x = 0.6;
    g.scale.y = g.scale.z = 0.12;
    g.color.r = 0.1f;
    g.color.g = 0.4f;
    g.color.b = 1.0f;
    out->markers.push_back(g);
    visualization_msgs::Marker path = base("plan", 0, visualization_msgs::Marker::LINE_STRIP);
    path.scale.x = 0.05;
    path.color.b = 1.0f;
    path.color.g = 0.6f;
    for (const Eigen::Vector2d& p : result.plan_m) {
      geometry_msgs::Point q;
      q.x = p.x();
      q.y = p.y();
      path.points.push_back(q);
    }
    if (path.points.size() >= 2) {
      out->markers.push_back(path);
    }
  }
  markers_pub_.publish(out);
}

}  // namespace go2_frontier
