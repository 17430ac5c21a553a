#include "sim_publishers.h"

#include <geometry_msgs/TransformStamped.h>
#include <go2_msgs/SimStatus.h>
#include <go2_msgs/VictimArray.h>
#include <nav_msgs/Odometry.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/JointState.h>

#include <boost/make_shared.hpp>

namespace go2_sim_bullet {
namespace {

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

SimPublishers::SimPublishers(ros::NodeHandle& nh, const SimNodeConfig& config)
    : config_(config),
      dynamic_map_odom_(config.sensors.odom_drift.enabled &&
                        config.odom_drift_correct_map_to_odom) {
  const bool latch = config_.lockstep;
  // Through a handle without the nodelet's remappings: the simulator is the clock, and a
  // launch may keep its loader process (a node under use_sim_time like any other) off
  // /clock by remapping /clock for it, which would otherwise move this publisher too.
  clock_pub_ = ros::NodeHandle().advertise<rosgraph_msgs::Clock>("/clock", 10, latch);
  joint_pub_ = nh.advertise<sensor_msgs::JointState>("joint_states", 10);
  odom_pub_ = nh.advertise<nav_msgs::Odometry>("odom", 10, latch);
  status_pub_ = nh.advertise<go2_msgs::SimStatus>("sim/status", 10, true);
  victims_pub_ = nh.advertise<go2_msgs::VictimArray>("sim/ground_truth/victims", 1, true);
  tf_ = std::make_unique<tf2_ros::TransformBroadcaster>();
  static_tf_ = std::make_unique<tf2_ros::StaticTransformBroadcaster>();
  if (!dynamic_map_odom_) {  // else map->odom is sent with every state
    geometry_msgs::TransformStamped map_odom;
    map_odom.header.stamp = ros::Time(0.0);
    map_odom.header.frame_id = config_.map_frame;
    map_odom.child_frame_id = config_.odom_frame;
    map_odom.transform = toTransform(Eigen::Isometry3d::Identity());
    static_tf_->sendTransform(map_odom);
  }
}

void SimPublishers::publishClock(double t) {
  if (t == last_clock_t_)
    return;
  auto c = boost::make_shared<rosgraph_msgs::Clock>();
  c->clock = ros::Time(t);
  clock_pub_.publish(c);
  last_clock_t_ = t;
}

void SimPublishers::publishState(const Simulator& sim, OdometryDriftModel& drift) {
  const double t = sim.timeS();
  if (t == last_state_t_)
    return;
  last_state_t_ = t;
  const ros::Time stamp(t);
  auto js = boost::make_shared<sensor_msgs::JointState>();
  js->header.stamp = stamp;
  js->name = sim.jointNames();
  const Eigen::VectorXd q = sim.jointPositions(), qd = sim.jointVelocities(),
                        tau = sim.jointEfforts();
  js->position.assign(q.data(), q.data() + q.size());
  js->velocity.assign(qd.data(), qd.data() + qd.size());
  js->effort.assign(tau.data(), tau.data() + tau.size());
  joint_pub_.publish(js);

  // odom -> base: the ground truth, or drifted (odom_drift/enabled; the drift model is the
  // identity when off). map -> odom: identity (static, the stack sees the drift) or, with
  // odom_drift/correct_map_to_odom, the transform that keeps map -> base exact.
  const Eigen::Isometry3d truth = sim.basePose();
  const Eigen::Isometry3d base = drift.update(truth);
  const Eigen::Vector3d v = sim.baseLinearVelocity(), w = sim.baseAngularVelocity();
  auto odom = boost::make_shared<nav_msgs::Odometry>();
  odom->header.stamp = stamp;
  odom->header.frame_id = config_.odom_frame;
  odom->child_frame_id = config_.base_frame;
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
  ts.header.frame_id = config_.odom_frame;
  ts.child_frame_id = config_.base_frame;
  ts.transform = tr;
  tf_->sendTransform(ts);
  if (dynamic_map_odom_) {
    geometry_msgs::TransformStamped mo;
    mo.header.stamp = stamp;
    mo.header.frame_id = config_.map_frame;
    mo.child_frame_id = config_.odom_frame;
    mo.transform = toTransform(drift.correctingMapToOdom(truth));
    tf_->sendTransform(mo);
  }
}

void SimPublishers::publishStatus(const Simulator& sim, double rtf, const std::string& message) {
  const double t = sim.timeS();
  auto s = boost::make_shared<go2_msgs::SimStatus>();
  s->header.stamp = ros::Time(t);
  s->header.frame_id = config_.map_frame;
  s->state = toMsgState(sim.state());
  s->fall_count = sim.fallCount();
  s->collision_count = sim.collisionCount();
  s->sim_time_s = t;
  s->real_time_factor = rtf;
  s->rigid_base = config_.rigid_base;
  s->message = message.empty() ? std::string(toString(sim.state())) : message;
  status_pub_.publish(s);
}

void SimPublishers::publishGroundTruth(double t, const Scenario& scenario) {
  auto a = boost::make_shared<go2_msgs::VictimArray>();
  a->header.stamp = ros::Time(t);
  a->header.frame_id = config_.map_frame;
  for (const VictimSpec& v : scenario.victims) {
    go2_msgs::Victim m;
    m.id = static_cast<uint32_t>(v.id);
    m.state = go2_msgs::Victim::CONFIRMED;
    const WorldObject& o = scenario.world.objects[v.object_index];
    m.position.x = o.centre_m.x();
    m.position.y = o.centre_m.y();
    m.position.z = o.centre_m.z();
    m.confidence = 1.0f;
    m.label = v.name;
    a->victims.push_back(m);
  }
  victims_pub_.publish(a);
}

void SimPublishers::publishFixedFrames(const RobotModel& model) {
  const auto& links = model.links();
  const auto& joints = model.joints();
  std::vector<geometry_msgs::TransformStamped> out;
  for (const JointSpec& j : joints) {
    if (j.type != JointSpec::Type::Fixed)
      continue;
    geometry_msgs::TransformStamped t;
    t.header.stamp = ros::Time(0.0);
    t.header.frame_id = links[static_cast<std::size_t>(j.parent_link)].name;
    t.child_frame_id = links[static_cast<std::size_t>(j.child_link)].name;
    t.transform = toTransform(j.origin);
    out.push_back(t);
  }
  if (!out.empty())
    static_tf_->sendTransform(out);
}

}  // namespace go2_sim_bullet
