// Builds a floating-base btMultiBody from a RobotModel (URDF): one multibody link per
// revolute joint, fixed-joint children merged into their parent (mass, COM, inertia
// diagonal, collision shapes), a joint-limit constraint per joint, no joint motors
// (torque control), every link with a collider, broadphase masks so robot links only
// meet the static world. Collision shapes per body, cheapest first: one primitive at the
// COM; only spheres -> one btMultiSphereShape (their convex hull, e.g. knee + foot = a
// tapered shin capsule); one offset box/cylinder -> a convex hull of its corners;
// otherwise a compound.
#pragma once

#include "go2_sim_bullet/multibody_robot.h"
#include "go2_sim_bullet/robot_model.h"

#include <memory>
#include <string>
#include <vector>

class btMultiBodyDynamicsWorld;

namespace go2_sim_bullet {

struct MultibodyBuildOptions {
  double foot_friction = 1.0;  // colliders holding a link whose name ends in foot_suffix
  double link_friction = 0.6;  // every other robot collider
  std::string foot_suffix = "_foot";
  double collision_margin_m = 0.001;
  bool foot_friction_anchors = false;  // CF_HAS_FRICTION_ANCHOR on foot colliders (costs ~13%)
  bool joint_limits = true;
  int collision_group = 32;     // btBroadphaseProxy::CustomFilter-style bit of the robot
  int collision_mask = 2 | 64;  // static objects (StaticFilter) and the ground (bit 64)
  int ground_group = 64;        // broadphase bit of the ground plane
  // Links (by name suffix) that never touch the ground in normal walking: they keep
  // colliding with walls and objects but skip the ground plane pair.
  std::vector<std::string> no_ground_suffixes{"_hip", "_thigh"};
  // Links that collide with nothing (a tiny sphere collider only so that Bullet solves
  // their joint-limit rows): the hips sit inside the trunk's footprint, the trunk box and
  // the thighs meet walls first.
  std::vector<std::string> no_collision_suffixes{"_hip"};
};

std::unique_ptr<MultibodyRobot> buildMultiBody(const RobotModel& model,
                                               btMultiBodyDynamicsWorld& world,
                                               const MultibodyBuildOptions& options);

}  // namespace go2_sim_bullet
