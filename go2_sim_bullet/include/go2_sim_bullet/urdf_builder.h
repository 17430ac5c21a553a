// Builds a floating-base btMultiBody from a RobotModel (URDF): one multibody link per
// revolute joint, fixed-joint children merged into their parent (mass, COM, inertia
// diagonal, collision shapes), a joint-limit constraint per joint, no joint motors
// (torque control), every link with a collider, broadphase masks so robot links only
// meet the static world.
#pragma once

#include "go2_sim_bullet/multibody_robot.h"
#include "go2_sim_bullet/robot_model.h"

#include <memory>
#include <string>

class btMultiBodyDynamicsWorld;

namespace go2_sim_bullet {

struct MultibodyBuildOptions {
  double foot_friction = 1.0;    // colliders holding a link whose name ends in foot_suffix
  double link_friction = 0.6;    // every other robot collider
  std::string foot_suffix = "_foot";
  double collision_margin_m = 0.001;
  bool foot_friction_anchors = true;  // CF_HAS_FRICTION_ANCHOR on foot colliders
  bool joint_limits = true;
  int collision_group = 32;  // btBroadphaseProxy::CustomFilter-style bit of the robot
  int collision_mask = 2;    // btBroadphaseProxy::StaticFilter: meet only static objects
};

std::unique_ptr<MultibodyRobot> buildMultiBody(const RobotModel& model,
                                               btMultiBodyDynamicsWorld& world,
                                               const MultibodyBuildOptions& options);

}  // namespace go2_sim_bullet
