#include "controller_ros.h"

#include <diagnostic_msgs/DiagnosticStatus.h>
#include <geometry_msgs/Twist.h>
#include <geometry_msgs/TwistStamped.h>
#include <go2_msgs/ControllerStatus.h>
#include <go2_params_ros/ros_param_source.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstring>
#include <limits>

namespace go2_control {
namespace {

double yawOf(const geometry_msgs::Quaternion& q) {
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

Eigen::Isometry3d toEigen(const geometry_msgs::Transform& t) {
  Eigen::Isometry3d e = Eigen::Isometry3d::Identity();
  e.translation() = Eigen::Vector3d(t.translation.x, t.translation.y, t.translation.z);
  e.linear() = Eigen::Quaterniond(t.rotation.w, t.rotation.x, t.rotation.y, t.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return e;
}

go2_msgs::ControllerStatus toMsg(const ControllerStatus& s, const ros::Time& stamp,
                                 const std::string& frame) {
  go2_msgs::ControllerStatus m;
  m.header.stamp = stamp;
  m.header.frame_id = frame;
  m.state = static_cast<std::uint8_t>(s.state);
  m.plan_seq = s.plan_seq;
  m.plan_stamp.fromNSec(static_cast<std::uint64_t>(std::max<std::int64_t>(0, s.plan_stamp_ns)));
  m.goal.position.x = s.goal.x_m;
  m.goal.position.y = s.goal.y_m;
  m.goal.orientation.z = std::sin(0.5 * s.goal.yaw_rad);
  m.goal.orientation.w = std::cos(0.5 * s.goal.yaw_rad);
  m.distance_to_goal_m = s.distance_to_goal_m;
  m.path_length_m = s.path_length_m;
  m.message = s.message;
  return m;
}

void addValue(diagnostic_msgs::DiagnosticStatus* s, const std::string& k, double v) {
  diagnostic_msgs::KeyValue kv;
  kv.key = k;
  kv.value = std::to_string(v);
  s->values.push_back(kv);
}

}  // namespace

ControllerRos::ControllerRos(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh) {
  const go2_params::RosParamSource src(pnh_);
  config_ = readControllerConfig(src);
  go2_params::readBool(src, "lockstep", lockstep_);
  if (src.has("base_frame"))
    go2_params::readNonEmpty(src, "base_frame", base_frame_);
  if (src.has("consumer_name"))
    go2_params::readNonEmpty(src, "consumer_name", consumer_name_);
  go2_params::readPositive(src, "stats_period_s", stats_period_s_);
  go2_params::readNonNegative(src, "lockstep_scan_period_s", lockstep_scan_period_s_);
  go2_params::readPositive(src, "lockstep_scan_wait_s", lockstep_scan_wait_s_);
  go2_params::readNonNegative(src, "lockstep_input_timeout_s", lockstep_input_timeout_s_);
  ctl_ = std::make_unique<Controller>(config_);

  tf_listener_ = std::make_unique<tf2_ros::TransformListener>(tf_buffer_, nh_);
  status_pub_ = nh_.advertise<go2_msgs::ControllerStatus>("controller/status", 20);
  stats_pub_ = pnh_.advertise<diagnostic_msgs::DiagnosticStatus>("stats", 1, true);
  if (lockstep_) {
    lockstep_pub_ = nh_.advertise<geometry_msgs::TwistStamped>("sim/lockstep_cmd_vel", 20);
  } else {
    cmd_pub_ = nh_.advertise<geometry_msgs::Twist>("cmd_vel", 10);
  }
  const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
  if (lockstep_) {
    // Every input waits in its inbox for the step whose watermark admits it (so the scan
    // wait of the plain protocol is not needed: the watermark names the scans to use).
    scans_inclusive_ = true;
    lockstep_scan_period_s_ = 0.0;
    ls_queue_ = std::make_unique<go2_lockstep::WatermarkQueue>(
        [this](const go2_lockstep::Watermark& w) { return lockstepReady(w); },
        [this](const go2_lockstep::Watermark& w) { lockstepStep(w); });
    ls_client_ = std::make_unique<go2_lockstep::LockstepClient>(
        nh_, consumer_name_, [this](const go2_lockstep::Watermark& w) {
          std::lock_guard<std::mutex> lock(gate_mutex_);
          ls_queue_->push(w);
        });
    ls_client_->start();
    const auto poll = [this] { ls_queue_->poll(); };
    using go2_lockstep::subscribeInbox;
    plan_sub_ = subscribeInbox<nav_msgs::Path>(nh_, "plan", plan_in_, &gate_mutex_, poll, hints);
    points_sub_ = subscribeInbox<sensor_msgs::PointCloud2>(nh_, "points", points_in_, &gate_mutex_,
                                                           poll, hints);
    projected_sub_ = subscribeInbox<nav_msgs::OccupancyGrid>(nh_, "projected_map", map_in_,
                                                             &gate_mutex_, poll, hints);
    terrain_sub_ = subscribeInbox<nav_msgs::OccupancyGrid>(nh_, "terrain_map", terrain_in_,
                                                           &gate_mutex_, poll, hints);
    ls_client_->expectInputs({plan_sub_, projected_sub_, terrain_sub_}, lockstep_input_timeout_s_);
    connect_timer_ =
        nh_.createWallTimer(ros::WallDuration(0.02), &ControllerRos::startWhenConnected, this);
    return;
  }
  plan_sub_ = nh_.subscribe("plan", 5, &ControllerRos::onPlan, this, hints);
  points_sub_ = nh_.subscribe("points", 5, &ControllerRos::onPoints, this, hints);
  projected_sub_ = nh_.subscribe<nav_msgs::OccupancyGrid>(
      "projected_map", 2, [this](const nav_msgs::OccupancyGrid::ConstPtr& m) { onGrid(m, false); },
      ros::VoidConstPtr(), hints);
  terrain_sub_ = nh_.subscribe<nav_msgs::OccupancyGrid>(
      "terrain_map", 2, [this](const nav_msgs::OccupancyGrid::ConstPtr& m) { onGrid(m, true); },
      ros::VoidConstPtr(), hints);
  if (lockstep_) {
    // Lockstep protocol rule 4: answer only once the sim hears our commands, so odom
    // (latched) is subscribed after the command publisher is connected.
    connect_timer_ =
        nh_.createWallTimer(ros::WallDuration(0.02), &ControllerRos::startWhenConnected, this);
  } else {
    odom_sub_ = nh_.subscribe("odom", 20, &ControllerRos::onOdom, this, hints);
  }
}

void ControllerRos::startWhenConnected(const ros::WallTimerEvent&) {
  if (lockstep_pub_.getNumSubscribers() == 0 || odom_sub_) {
    return;
  }
  connect_timer_.stop();
  // The first command answers step 0: the planner's and mapper's outputs must reach us
  // from then on (LockstepClient::expectInputs).
  ls_client_->waitForInputs();
  odom_sub_ = nh_.subscribe<nav_msgs::Odometry>(
      "odom", 1000,
      [this](const nav_msgs::Odometry::ConstPtr& m) {
        std::lock_guard<std::mutex> lock(gate_mutex_);
        odom_in_.push(static_cast<std::int64_t>(m->header.stamp.toNSec()), m);
        ls_queue_->poll();
      },
      ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());
}

bool ControllerRos::lockstepReady(const go2_lockstep::Watermark& w) const {
  return odom_in_.ready(w.stamp_ns) && plan_in_.ready(w.stampOf(plan_sub_.getTopic())) &&
         points_in_.ready(w.stampOf(points_sub_.getTopic())) &&
         map_in_.ready(w.stampOf(projected_sub_.getTopic())) &&
         terrain_in_.ready(w.stampOf(terrain_sub_.getTopic()));
}

// Step k: exactly the inputs the watermark of k admits, then the answer to odom t_k.
void ControllerRos::lockstepStep(const go2_lockstep::Watermark& w) {
  const std::int64_t plan_before = plan_in_.currentStamp();
  if (const nav_msgs::Path::ConstPtr* p = plan_in_.take(w.stampOf(plan_sub_.getTopic()))) {
    if (plan_in_.currentStamp() != plan_before)
      onPlan(*p);
  }
  points_in_.drain(
      w.stampOf(points_sub_.getTopic()),
      [this](std::int64_t, const sensor_msgs::PointCloud2::ConstPtr& m) { onPoints(m); });
  for (const bool terrain : {false, true}) {
    auto& box = terrain ? terrain_in_ : map_in_;
    const std::int64_t before = box.currentStamp();
    const auto* g = box.take(w.stampOf((terrain ? terrain_sub_ : projected_sub_).getTopic()));
    if (g && box.currentStamp() != before)
      onGrid(*g, terrain);
  }
  const nav_msgs::Odometry::ConstPtr* odom = odom_in_.take(w.stamp_ns);
  if (odom && static_cast<std::int64_t>((*odom)->header.stamp.toNSec()) == w.stamp_ns)
    onOdom(*odom);
}

void ControllerRos::onPlan(const nav_msgs::Path::ConstPtr& msg) {
  auto plan = std::make_shared<Plan>();
  plan->stamp_ns = static_cast<std::int64_t>(msg->header.stamp.toNSec());
  plan->seq = msg->header.seq;
  plan->frame_id = msg->header.frame_id;
  std::lock_guard<std::mutex> lock(mutex_);
  ++counters_.plans_received;
  for (const auto& ps : msg->poses) {
    if (!ps.header.frame_id.empty() && ps.header.frame_id != plan->frame_id) {
      plan->frame_id = ps.header.frame_id;  // a pose in another frame: rejected by the core
    }
    const auto& q = ps.pose.orientation;
    const double n2 = q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w;
    double yaw = 0.0;
    if (!std::isfinite(n2)) {
      yaw = std::numeric_limits<double>::quiet_NaN();  // rejected: "pose i is not finite"
    } else if (n2 < 1e-12) {
      ++counters_.plan_orientations_invalid;  // all-zero quaternion: heading unused, 0
    } else {
      yaw = yawOf(q);
    }
    plan->poses.push_back({ps.pose.position.x, ps.pose.position.y, yaw});
  }
  plan_pending_ = plan;
}

void ControllerRos::onPoints(const sensor_msgs::PointCloud2::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++counters_.scans_received;
  pending_scans_.push_back(msg);
  while (pending_scans_.size() > 10) {
    pending_scans_.pop_front();
  }
  if (!have_received_scan_ || msg->header.stamp > received_scan_upto_) {
    received_scan_upto_ = msg->header.stamp;
    have_received_scan_ = true;
  }
  if (deferred_odom_ && !scanOverdue(deferred_odom_->header.stamp)) {
    scan_wait_timer_.stop();
    const auto odom = deferred_odom_;
    deferred_odom_.reset();
    answer(odom);
  }
}

bool ControllerRos::scanOverdue(const ros::Time& stamp) const {
  if (!lockstep_ || lockstep_scan_period_s_ <= 0.0) {
    return false;
  }
  const double next =
      have_received_scan_ ? received_scan_upto_.toSec() + lockstep_scan_period_s_ : 0.0;
  return next < stamp.toSec() - 1e-6;
}

void ControllerRos::onScanWaitTimeout(const ros::WallTimerEvent&) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!deferred_odom_) {
    return;
  }
  // The due scan did not come (dropped, stalled, lidar off): assume it was dropped.
  ++counters_.scan_wait_timeouts;
  received_scan_upto_ = have_received_scan_
                            ? received_scan_upto_ + ros::Duration(lockstep_scan_period_s_)
                            : ros::Time(0);
  have_received_scan_ = true;
  const auto odom = deferred_odom_;
  deferred_odom_.reset();
  answer(odom);
}

void ControllerRos::onGrid(const nav_msgs::OccupancyGrid::ConstPtr& msg, bool terrain) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++counters_.grids_received;
  const auto& info = msg->info;
  const auto& q = info.origin.orientation;
  const bool rotated = std::abs(q.x) + std::abs(q.y) + std::abs(q.z) > 1e-6;
  if (rotated || !(info.resolution > 0.0f) ||
      msg->data.size() != static_cast<std::size_t>(info.width) * info.height) {
    ++counters_.grids_bad;
    return;
  }
  auto g = std::make_shared<Grid2D>();
  g->stamp_ns = static_cast<std::int64_t>(msg->header.stamp.toNSec());
  g->frame_id = msg->header.frame_id;
  g->origin_x_m = info.origin.position.x;
  g->origin_y_m = info.origin.position.y;
  g->resolution_m = info.resolution;
  g->width = static_cast<int>(info.width);
  g->height = static_cast<int>(info.height);
  g->data = msg->data;
  grid_pending_[terrain ? 1 : 0] = g;
}

std::shared_ptr<const Grid2D> ControllerRos::takeGrid(bool terrain, const ros::Time& stamp) {
  auto& pending = grid_pending_[terrain ? 1 : 0];
  if (pending && pending->stamp_ns < static_cast<std::int64_t>(stamp.toNSec())) {
    grid_active_[terrain ? 1 : 0] = pending;
    pending.reset();
  }
  return grid_active_[terrain ? 1 : 0];
}

void ControllerRos::takeScans(const ros::Time& stamp) {
  while (!pending_scans_.empty() &&
         (pending_scans_.front()->header.stamp < stamp ||
          (scans_inclusive_ && pending_scans_.front()->header.stamp == stamp))) {
    const sensor_msgs::PointCloud2::ConstPtr msg = pending_scans_.front();
    pending_scans_.pop_front();
    // Fields: x, y, z (float32) required, intensity (float32) optional.
    int off[4] = {-1, -1, -1, -1};
    const char* names[4] = {"x", "y", "z", "intensity"};
    bool bad = msg->is_bigendian;
    for (const auto& f : msg->fields) {
      for (int k = 0; k < 4; ++k) {
        if (f.name == names[k]) {
          if (f.datatype != sensor_msgs::PointField::FLOAT32 || f.count != 1) {
            bad = true;
          }
          off[k] = static_cast<int>(f.offset);
        }
      }
    }
    const std::size_t n = static_cast<std::size_t>(msg->width) * msg->height;
    if (bad || off[0] < 0 || off[1] < 0 || off[2] < 0 || msg->point_step < 12 ||
        msg->data.size() < n * msg->point_step) {
      ++counters_.scans_bad_encoding;
      continue;
    }
    geometry_msgs::TransformStamped tf;
    try {
      tf = tf_buffer_.lookupTransform(base_frame_, msg->header.frame_id, ros::Time(0));
    } catch (const tf2::TransformException&) {
      ++counters_.scans_no_tf;
      continue;
    }
    // Base pose in map at the scan: the last odom at or before its stamp.
    const Pose2D* pose = nullptr;
    const Eigen::Matrix3d* tilt = nullptr;
    for (const auto& [t, r] : tilt_history_) {
      if (t <= msg->header.stamp) {
        tilt = &r;
      }
    }
    for (const auto& [t, p] : pose_history_) {
      if (t <= msg->header.stamp) {
        pose = &p;
      }
    }
    if (!pose) {
      ++counters_.scans_no_pose;
      continue;
    }
    // Base frame levelled (roll and pitch of the trunk removed): z is height above the base.
    Eigen::Isometry3d T = toEigen(tf.transform);
    if (tilt) {
      T.linear() = *tilt * T.linear();
      T.translation() = *tilt * T.translation();
    }
    auto scan = std::make_shared<ObstacleScan>();
    scan->stamp_ns = static_cast<std::int64_t>(msg->header.stamp.toNSec());
    scan->base_pose = *pose;
    scan->points.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint8_t* p = &msg->data[i * msg->point_step];
      float xyz[3], intensity = 1.f;
      for (int k = 0; k < 3; ++k)
        std::memcpy(&xyz[k], p + off[k], 4);
      if (off[3] >= 0 && static_cast<std::uint32_t>(off[3]) + 4 <= msg->point_step) {
        std::memcpy(&intensity, p + off[3], 4);
      }
      const Eigen::Vector3d q = T * Eigen::Vector3d(xyz[0], xyz[1], xyz[2]);
      scan->points.push_back({static_cast<float>(q.x()), static_cast<float>(q.y()),
                              static_cast<float>(q.z()), intensity});
    }
    ++counters_.scans_used;
    scan_ = scan;
  }
}

void ControllerRos::onOdom(const nav_msgs::Odometry::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++counters_.odom_received;
  if (deferred_odom_) {  // (lockstep sends the next odom only after our answer)
    const auto old = deferred_odom_;
    deferred_odom_.reset();
    answer(old);
  }
  if (scanOverdue(msg->header.stamp)) {
    ++counters_.odoms_deferred;
    deferred_odom_ = msg;
    scan_wait_timer_ = nh_.createWallTimer(ros::WallDuration(lockstep_scan_wait_s_),
                                           &ControllerRos::onScanWaitTimeout, this, true);
    return;
  }
  answer(msg);
}

void ControllerRos::answer(const nav_msgs::Odometry::ConstPtr& msg) {
  const ros::Time stamp = msg->header.stamp;
  ControllerInput in;
  in.time_s = stamp.toSec();
  bool have_pose = false;
  geometry_msgs::TransformStamped map_odom;
  try {
    map_odom = tf_buffer_.lookupTransform(config_.map_frame, msg->header.frame_id, stamp);
    have_pose = true;
  } catch (const tf2::TransformException&) {
    try {
      map_odom = tf_buffer_.lookupTransform(config_.map_frame, msg->header.frame_id, ros::Time(0));
      ++counters_.odom_tf_latest;
      have_pose = true;
    } catch (const tf2::TransformException&) {
      ++counters_.odom_no_tf;
    }
  }
  ControllerOutput out;
  if (have_pose) {
    const auto& pp = msg->pose.pose;
    Eigen::Isometry3d T_odom_base = Eigen::Isometry3d::Identity();
    T_odom_base.translation() = Eigen::Vector3d(pp.position.x, pp.position.y, pp.position.z);
    T_odom_base.linear() =
        Eigen::Quaterniond(pp.orientation.w, pp.orientation.x, pp.orientation.y, pp.orientation.z)
            .normalized()
            .toRotationMatrix();
    const Eigen::Isometry3d T = toEigen(map_odom.transform) * T_odom_base;
    in.pose = {T.translation().x(), T.translation().y(),
               std::atan2(T.linear()(1, 0), T.linear()(0, 0))};
    in.velocity = {msg->twist.twist.linear.x, msg->twist.twist.linear.y,
                   msg->twist.twist.angular.z};
    pose_history_.emplace_back(stamp, in.pose);
    tilt_history_.emplace_back(
        stamp, Eigen::AngleAxisd(-in.pose.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                   T.linear());
    while (pose_history_.size() > 100) {
      pose_history_.pop_front();
      tilt_history_.pop_front();
    }
    takeScans(stamp);
    if (plan_pending_ && plan_pending_->stamp_ns <= static_cast<std::int64_t>(stamp.toNSec())) {
      plan_ = plan_pending_;
      plan_pending_.reset();
    }
    in.scan = scan_;
    in.plan = plan_;
    in.occupancy = takeGrid(false, stamp);
    in.terrain = takeGrid(true, stamp);
    out = ctl_->update(in);
  } else {
    // No pose: stop, report the current state (the answer is still owed in lockstep).
    in.pose.x_m = std::numeric_limits<double>::quiet_NaN();
    out = ctl_->update(in);
  }
  // Lockstep: one status per step, stamped with the odom (strictly increasing stamps, as the
  // watermark needs); the replaced plan's PREEMPTED is implied by the new plan's status.
  if (out.has_preempted && !lockstep_) {
    status_pub_.publish(toMsg(out.preempted, stamp, config_.map_frame));
  }
  status_pub_.publish(toMsg(out.status, stamp, config_.map_frame));
  if (lockstep_) {
    auto cmd = boost::make_shared<geometry_msgs::TwistStamped>();
    cmd->header.stamp = stamp;
    cmd->header.frame_id = consumer_name_;
    cmd->twist.linear.x = out.cmd.vx_mps;
    cmd->twist.linear.y = out.cmd.vy_mps;
    cmd->twist.angular.z = out.cmd.wz_radps;
    lockstep_pub_.publish(cmd);
  } else {
    auto cmd = boost::make_shared<geometry_msgs::Twist>();
    cmd->linear.x = out.cmd.vx_mps;
    cmd->linear.y = out.cmd.vy_mps;
    cmd->angular.z = out.cmd.wz_radps;
    cmd_pub_.publish(cmd);
  }
  if (last_stats_.isZero() || (stamp - last_stats_).toSec() >= stats_period_s_ ||
      stamp < last_stats_) {
    last_stats_ = stamp;
    publishStats(stamp);
  }
}

void ControllerRos::publishStats(const ros::Time& stamp) {
  auto s = boost::make_shared<diagnostic_msgs::DiagnosticStatus>();
  s->name = "go2_control";
  s->hardware_id = base_frame_;
  const ControllerStats& c = ctl_->stats();
  const NodeCounters& n = counters_;
  const bool drops = n.odom_no_tf + n.scans_bad_encoding + n.scans_no_tf + n.grids_bad +
                         c.non_finite_points + c.plans_rejected >
                     0;
  s->level =
      drops ? diagnostic_msgs::DiagnosticStatus::WARN : diagnostic_msgs::DiagnosticStatus::OK;
  s->message = std::string(toString(ctl_->state())) + (drops ? ", some inputs dropped" : "");
  addValue(s.get(), "stamp_s", stamp.toSec());
  addValue(s.get(), "odom_received", double(n.odom_received));
  addValue(s.get(), "odom_no_tf", double(n.odom_no_tf));
  addValue(s.get(), "odom_tf_latest", double(n.odom_tf_latest));
  addValue(s.get(), "scans_received", double(n.scans_received));
  addValue(s.get(), "scans_used", double(n.scans_used));
  addValue(s.get(), "scans_bad_encoding", double(n.scans_bad_encoding));
  addValue(s.get(), "scans_no_tf", double(n.scans_no_tf));
  addValue(s.get(), "scans_no_pose", double(n.scans_no_pose));
  addValue(s.get(), "grids_received", double(n.grids_received));
  addValue(s.get(), "grids_bad", double(n.grids_bad));
  addValue(s.get(), "plans_received", double(n.plans_received));
  addValue(s.get(), "plan_orientations_invalid", double(n.plan_orientations_invalid));
  addValue(s.get(), "odoms_deferred", double(n.odoms_deferred));
  addValue(s.get(), "scan_wait_timeouts", double(n.scan_wait_timeouts));
  addValue(s.get(), "updates", double(c.updates));
  addValue(s.get(), "non_finite_pose", double(c.non_finite_pose));
  addValue(s.get(), "non_finite_points", double(c.non_finite_points));
  addValue(s.get(), "non_finite_command", double(c.non_finite_command));
  addValue(s.get(), "misses_dropped", double(c.misses_dropped));
  addValue(s.get(), "plans_rejected", double(c.plans_rejected));
  addValue(s.get(), "failed_recoveries", double(ctl_->failedRecoveries()));
  stats_pub_.publish(s);
}

}  // namespace go2_control
