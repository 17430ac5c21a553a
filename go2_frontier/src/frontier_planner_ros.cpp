#include "frontier_planner_ros.h"

#include <geometry_msgs/PointStamped.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace go2_frontier {

namespace {

// Reads ~name into `value` (keeps the default when absent); throws when the
// parameter exists with the wrong type or fails `ok`.
template <typename T, typename Check>
void readParam(const ros::NodeHandle& pnh, const std::string& name, T& value, Check ok,
               const char* requirement) {
  if (pnh.hasParam(name) && !pnh.getParam(name, value)) {
    throw std::runtime_error("frontier_planner: parameter '" + pnh.resolveName(name) +
                             "' has the wrong type (" + requirement + ")");
  }
  if (!ok(value)) {
    std::ostringstream msg;
    msg << "frontier_planner: parameter '" << pnh.resolveName(name) << "' = " << value
        << " is invalid: " << requirement;
    throw std::runtime_error(msg.str());
  }
}

void positive(const ros::NodeHandle& pnh, const std::string& name, double& v) {
  readParam(
      pnh, name, v, [](double x) { return std::isfinite(x) && x > 0.0; }, "must be finite and > 0");
}
void nonNegative(const ros::NodeHandle& pnh, const std::string& name, double& v) {
  readParam(
      pnh, name, v, [](double x) { return std::isfinite(x) && x >= 0.0; },
      "must be finite and >= 0");
}
void unitInterval(const ros::NodeHandle& pnh, const std::string& name, double& v) {
  readParam(
      pnh, name, v, [](double x) { return std::isfinite(x) && x >= 0.0 && x <= 1.0; },
      "must be in [0, 1]");
}

geometry_msgs::Quaternion yawQuaternion(double yaw) {
  tf2::Quaternion q;
  q.setRPY(0.0, 0.0, yaw);
  return tf2::toMsg(q);
}

std::string shortName(const std::string& lookup_name) {
  const auto slash = lookup_name.rfind('/');
  return slash == std::string::npos ? lookup_name : lookup_name.substr(slash + 1);
}

}  // namespace

FrontierPlannerRos::FrontierPlannerRos(ros::NodeHandle nh, ros::NodeHandle pnh)
    : nh_(nh),
      pnh_(pnh),
      loader_("go2_frontier", "go2_frontier::FrontierScorer"),
      tf_listener_(tf_buffer_, nh) {
  readParams();
  loadScorer();
  try {
    core_ = std::make_unique<FrontierPlannerCore>(core_params_, scorer_);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(std::string("frontier_planner: parameter ") + e.what());
  }
  frontiers_pub_ = nh_.advertise<go2_msgs::FrontierArray>("frontiers", 2, true);
  plan_pub_ = nh_.advertise<nav_msgs::Path>("plan", 2, true);
  markers_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("frontier_markers", 2, true);
  map_sub_ = nh_.subscribe("projected_map", 2, &FrontierPlannerRos::onMap, this);
  coverage_sub_ = nh_.subscribe("coverage_map", 2, &FrontierPlannerRos::onCoverage, this);
  terrain_sub_ = nh_.subscribe("terrain_map", 2, &FrontierPlannerRos::onTerrain, this);
  cues_sub_ = nh_.subscribe("victims/cues", 5, &FrontierPlannerRos::onCues, this);
  status_sub_ = nh_.subscribe("controller/status", 20, &FrontierPlannerRos::onStatus, this);
  timer_ =
      nh_.createTimer(ros::Duration(1.0 / planner_frequency_), &FrontierPlannerRos::onTimer, this);
  ROS_INFO_NAMED("frontier_planner", "frontier_planner: scorer %s, %.2f Hz, robot frame %s",
                 scorer_name_.c_str(), planner_frequency_, robot_base_frame_.c_str());
}

void FrontierPlannerRos::readParams() {
  const ros::NodeHandle& p = pnh_;
  positive(p, "planner_frequency", planner_frequency_);
  nonNegative(p, "progress_timeout", progress_timeout_);
  readParam(
      p, "robot_base_frame", robot_base_frame_, [](const std::string& s) { return !s.empty(); },
      "must be a non-empty frame id");
  readParam(
      p, "global_frame", global_frame_, [](const std::string& s) { return !s.empty(); },
      "must be a non-empty frame id");
  readParam(
      p, "visualize", visualize_, [](bool) { return true; }, "must be a bool");
  readParam(
      p, "scorer", scorer_name_, [](const std::string& s) { return !s.empty(); },
      "must name a scorer plugin, e.g. go2_frontier/SituationAwareScorer");
  readParam(
      p, "return_to_start", return_to_start_, [](bool) { return true; }, "must be a bool");
  readParam(
      p, "finished_after_cycles", finished_after_cycles_, [](int v) { return v >= 1; },
      "must be an int >= 1");
  readParam(
      p, "label_top_n", label_top_n_, [](int v) { return v >= 0; }, "must be an int >= 0");
  positive(p, "tf_timeout_s", tf_timeout_s_);
  nonNegative(p, "goal_replan_shift_m", goal_replan_shift_m_);

  GridPlannerParams& gp = core_params_.planner;
  nonNegative(p, "robot_radius_m", gp.robot_radius_m);
  readParam(
      p, "occupied_threshold", gp.occupied_threshold, [](int v) { return v >= 1 && v <= 100; },
      "must be an int in [1, 100]");
  readParam(
      p, "allow_unknown", gp.allow_unknown, [](bool) { return true; }, "must be a bool");
  nonNegative(p, "start_search_radius_m", gp.start_search_radius_m);

  FrontierExtractorParams& ep = core_params_.extractor;
  nonNegative(p, "min_frontier_size", ep.min_frontier_size_m);
  positive(p, "max_frontier_length_m", ep.max_frontier_length_m);
  nonNegative(p, "goal_search_radius_m", ep.goal_search_radius_m);
  nonNegative(p, "min_goal_distance_m", ep.min_goal_distance_m);

  FeatureComputerParams& fp = core_params_.features;
  positive(p, "sensor_range_m", fp.sensor_range_m);
  readParam(
      p, "ray_count", fp.ray_count, [](int v) { return v >= 0 && v <= 100000; },
      "must be an int in [0, 100000] (0 = automatic)");
  nonNegative(p, "observation_radius_m", fp.observation_radius_m);
  positive(p, "sigma_r_m", fp.sigma_r_m);
  nonNegative(p, "clearance_margin_m", fp.clearance_margin_m);
  nonNegative(p, "clearance_weight", fp.clearance_weight);
  unitInterval(p, "unknown_terrain_difficulty", fp.unknown_terrain_difficulty);

  NormalizerParams& np = core_params_.normalizer;
  positive(p, "info_gain_ref_cells", np.info_gain_ref_cells);
  positive(p, "observation_deficit_ref_m2", np.observation_deficit_ref_m2);
  positive(p, "rescue_relevance_ref", np.rescue_relevance_ref);
  positive(p, "terrain_penalty_ref", np.terrain_penalty_ref);
  positive(p, "terrain_uncertainty_ref", np.terrain_uncertainty_ref);
  positive(p, "travel_cost_ref_m", np.travel_cost_ref_m);

  GoalSelectorParams& sp = core_params_.selector;
  nonNegative(p, "hysteresis_abs", sp.hysteresis_abs);
  nonNegative(p, "hysteresis_rel", sp.hysteresis_rel);
  nonNegative(p, "same_goal_radius_m", sp.same_goal_radius_m);
  nonNegative(p, "blacklist_radius_m", sp.blacklist_radius_m);
  nonNegative(p, "progress_min_m", sp.progress_min_m);
  sp.progress_timeout_s = progress_timeout_;
  nonNegative(p, "footprint_free_radius_m", core_params_.footprint_free_radius_m);
  readParam(
      p, "incremental_extraction", core_params_.incremental_extraction, [](bool) { return true; },
      "must be a bool");
}

void FrontierPlannerRos::loadScorer() {
  const std::vector<std::string> declared = loader_.getDeclaredClasses();
  auto available = [&declared]() {
    std::string list;
    for (const std::string& d : declared) {
      list += (list.empty() ? "" : ", ") + d;
    }
    return list.empty() ? std::string("(none)") : list;
  };
  if (std::find(declared.begin(), declared.end(), scorer_name_) == declared.end()) {
    throw std::runtime_error(
        "frontier_planner: parameter '" + pnh_.resolveName("scorer") + "' = '" + scorer_name_ +
        "' is not a declared go2_frontier scorer; available: " + available() +
        ". Check the spelling and that the package exporting it is built and sourced "
        "(rospack plugins --attrib=plugin go2_frontier).");
  }
  try {
    scorer_ = loader_.createSharedInstance(scorer_name_);
  } catch (const pluginlib::PluginlibException& e) {
    throw std::runtime_error("frontier_planner: scorer '" + scorer_name_ +
                             "' is declared but could not be loaded: " + e.what() +
                             ". Check that its library is built (devel/lib) and that the "
                             "library path in its plugin XML matches the CMake target.");
  }
  // Weights live under the plugin's namespace: ~<ClassName>/<weight>.
  const std::string ns = shortName(scorer_name_);
  ScorerParams params(pnh_.resolveName(ns));
  XmlRpc::XmlRpcValue values;
  if (pnh_.getParam(ns, values)) {
    if (values.getType() != XmlRpc::XmlRpcValue::TypeStruct) {
      throw std::runtime_error("frontier_planner: parameter '" + pnh_.resolveName(ns) +
                               "' must be a dictionary of the scorer's weights");
    }
    for (auto& kv : values) {
      XmlRpc::XmlRpcValue& v = kv.second;
      switch (v.getType()) {
        case XmlRpc::XmlRpcValue::TypeDouble:
          params.set(kv.first, static_cast<double>(v));
          break;
        case XmlRpc::XmlRpcValue::TypeInt:
          params.set(kv.first, static_cast<int>(v));
          break;
        case XmlRpc::XmlRpcValue::TypeBoolean:
          params.set(kv.first, static_cast<bool>(v) ? 1.0 : 0.0);
          break;
        default:
          throw std::runtime_error("frontier_planner: parameter '" + pnh_.resolveName(ns) + "/" +
                                   kv.first + "' must be a number");
      }
    }
  } else {
    ROS_WARN_NAMED("frontier_planner",
                   "frontier_planner: no parameters under %s, scorer %s uses its defaults",
                   pnh_.resolveName(ns).c_str(), scorer_name_.c_str());
  }
  try {
    scorer_->initialize(ns, params);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(std::string("frontier_planner: ") + e.what());
  }
  for (const std::string& key : params.unusedKeys()) {
    ROS_WARN_NAMED("frontier_planner", "frontier_planner: %s/%s is not used by %s (typo?)",
                   pnh_.resolveName(ns).c_str(), key.c_str(), scorer_name_.c_str());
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
  } else if (!msg.header.frame_id.empty() && msg.header.frame_id != global_frame_) {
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
  have_map_ = toGrid(*msg, "projected_map", map_) || have_map_;
}

void FrontierPlannerRos::onCoverage(const nav_msgs::OccupancyGrid::ConstPtr& msg) {
  have_coverage_ = toGrid(*msg, "coverage_map", coverage_) || have_coverage_;
}

void FrontierPlannerRos::onTerrain(const nav_msgs::OccupancyGrid::ConstPtr& msg) {
  have_terrain_ = toGrid(*msg, "terrain_map", terrain_) || have_terrain_;
}

void FrontierPlannerRos::onCues(const go2_msgs::VictimCueArray::ConstPtr& msg) {
  std::vector<VictimCuePoint> cues;
  cues.reserve(msg->cues.size());
  for (const go2_msgs::VictimCue& c : msg->cues) {
    const std::string& frame =
        !c.header.frame_id.empty() ? c.header.frame_id : msg->header.frame_id;
    geometry_msgs::PointStamped p;
    p.header.frame_id = frame.empty() ? global_frame_ : frame;
    p.point = c.position;
    if (!std::isfinite(p.point.x) || !std::isfinite(p.point.y) || !std::isfinite(c.confidence)) {
      ++bad_cues_;
      continue;
    }
    if (p.header.frame_id != global_frame_) {
      try {
        p = tf_buffer_.transform(p, global_frame_, ros::Duration(0.0));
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
  cues_ = std::move(cues);
}

void FrontierPlannerRos::onStatus(const go2_msgs::ControllerStatus::ConstPtr& msg) {
  if (!has_plan_ || msg->plan_seq != plan_seq_ ||
      (handled_status_ && handled_status_seq_ == msg->plan_seq)) {
    return;  // not about our latest plan, or already handled
  }
  switch (msg->state) {
    case go2_msgs::ControllerStatus::REACHED:
      handled_status_ = true;
      handled_status_seq_ = msg->plan_seq;
      if (!finished_) {
        core_->selector().reportReached();
      }
      force_plan_ = true;
      planCycle("goal reached");
      break;
    case go2_msgs::ControllerStatus::ABORTED:
      handled_status_ = true;
      handled_status_seq_ = msg->plan_seq;
      ROS_WARN_NAMED("frontier_planner", "frontier_planner: goal aborted (%s), blacklisting it",
                     msg->message.c_str());
      if (!finished_) {
        core_->selector().reportAborted();
      }
      force_plan_ = true;
      planCycle("goal aborted");
      break;
    case go2_msgs::ControllerStatus::PREEMPTED:
      core_->selector().reportPreempted();
      break;
    default:
      break;
  }
}

void FrontierPlannerRos::onTimer(const ros::TimerEvent&) {
  planCycle("timer");
}

bool FrontierPlannerRos::lookupRobot(Eigen::Vector2d& robot_m) {
  try {
    const geometry_msgs::TransformStamped t = tf_buffer_.lookupTransform(
        global_frame_, robot_base_frame_, ros::Time(0), ros::Duration(tf_timeout_s_));
    robot_m = Eigen::Vector2d(t.transform.translation.x, t.transform.translation.y);
    return robot_m.allFinite();
  } catch (const tf2::TransformException& e) {
    ++tf_failures_;
    ROS_WARN_THROTTLE_NAMED(5.0, "frontier_planner",
                            "frontier_planner: no transform %s -> %s (%s); %lu cycles skipped",
                            global_frame_.c_str(), robot_base_frame_.c_str(), e.what(),
                            static_cast<unsigned long>(tf_failures_));
    return false;
  }
}

void FrontierPlannerRos::planCycle(const char* reason) {
  if (!have_map_) {
    ROS_WARN_THROTTLE_NAMED(10.0, "frontier_planner",
                            "frontier_planner: waiting for projected_map");
    return;
  }
  Eigen::Vector2d robot_m;
  if (!lookupRobot(robot_m)) {
    return;
  }
  if (!have_start_) {
    start_m_ = robot_m;
    have_start_ = true;
  }
  ++cycles_;
  CycleInput in;
  in.map = &map_;
  in.coverage = have_coverage_ ? &coverage_ : nullptr;
  in.terrain = have_terrain_ ? &terrain_ : nullptr;
  in.cues = cues_;
  in.robot_m = robot_m;
  in.now_s = ros::Time::now().toSec();
  const CycleResult result = core_->runCycle(in);
  ROS_DEBUG_NAMED("frontier_planner", "frontier_planner: cycle (%s): %zu candidates, %d dropped",
                  reason, result.candidates.size(), result.unreachable_dropped);
  if (result.goal_timed_out) {
    ROS_WARN_NAMED("frontier_planner", "frontier_planner: no progress for %.1f s, goal blacklisted",
                   progress_timeout_);
  }
  switch (result.status) {
    case CycleResult::Status::kRobotBlocked:
      ROS_WARN_THROTTLE_NAMED(5.0, "frontier_planner",
                              "frontier_planner: robot at (%.2f, %.2f) is not on a traversable "
                              "cell (within start_search_radius_m); not planning",
                              robot_m.x(), robot_m.y());
      break;
    case CycleResult::Status::kNoFrontier:
      if (!finished_ && ++no_frontier_cycles_ >= finished_after_cycles_) {
        finished_ = true;
        has_published_goal_ = false;
        ROS_INFO_NAMED("frontier_planner",
                       "frontier_planner: no frontier left, exploration finished");
        if (return_to_start_ && !returned_to_start_) {
          std::vector<Eigen::Vector2d> plan;
          double length_m = 0.0;
          if (core_->planTo(robot_m, start_m_, plan, length_m)) {
            publishPlan(plan, start_m_);
            returned_to_start_ = true;
          } else {
            ROS_WARN_NAMED("frontier_planner", "frontier_planner: no path back to the start");
          }
        }
      }
      break;
    case CycleResult::Status::kGoalSelected: {
      no_frontier_cycles_ = 0;
      finished_ = false;
      returned_to_start_ = false;
      const FrontierCandidate& sel = result.candidates[static_cast<size_t>(result.selected)];
      const bool moved = has_published_goal_ &&
                         (sel.cluster.goal_m - published_goal_m_).norm() > goal_replan_shift_m_;
      if (force_plan_ || result.goal_changed || !has_published_goal_ || moved) {
        if (result.plan_m.empty()) {
          ROS_WARN_NAMED("frontier_planner", "frontier_planner: A* found no path to the goal");
        } else {
          publishPlan(result.plan_m, sel.cluster.centroid_m);
          published_goal_m_ = sel.cluster.goal_m;
          has_published_goal_ = true;
          force_plan_ = false;
        }
      }
      break;
    }
  }
  publishFrontiers(result, finished_);
  if (visualize_) {
    publishMarkers(result);
  }
}

void FrontierPlannerRos::publishPlan(const std::vector<Eigen::Vector2d>& plan_m,
                                     const Eigen::Vector2d& look_at_m) {
  auto path = boost::make_shared<nav_msgs::Path>();
  plan_seq_ = plan_count_++;
  has_plan_ = true;
  path->header.seq = plan_seq_;
  path->header.stamp = ros::Time::now();
  path->header.frame_id = global_frame_;
  path->poses.resize(plan_m.size());
  for (size_t i = 0; i < plan_m.size(); ++i) {
    geometry_msgs::PoseStamped& ps = path->poses[i];
    ps.header = path->header;
    ps.pose.position.x = plan_m[i].x();
    ps.pose.position.y = plan_m[i].y();
    // Along the path; the last pose faces the frontier so the camera looks at it.
    const Eigen::Vector2d d = i + 1 < plan_m.size() ? Eigen::Vector2d(plan_m[i + 1] - plan_m[i])
                                                    : Eigen::Vector2d(look_at_m - plan_m[i]);
    ps.pose.orientation = yawQuaternion(d.squaredNorm() > 0.0 ? std::atan2(d.y(), d.x()) : 0.0);
  }
  plan_pub_.publish(path);
}

void FrontierPlannerRos::publishFrontiers(const CycleResult& result, bool finished) {
  auto out = boost::make_shared<go2_msgs::FrontierArray>();
  out->header.stamp = ros::Time::now();
  out->header.frame_id = global_frame_;
  out->method = scorer_name_;
  out->selected_id = result.selected;
  out->exploration_finished = finished;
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
  clear.header.frame_id = global_frame_;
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
    m.header.frame_id = global_frame_;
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
  for (size_t k = 0; k < order.size() && static_cast<int>(k) < label_top_n_; ++k) {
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
