// A URDF robot as a floating-base btMultiBody inside a btMultiBodyDynamicsWorld:
// joint state in the model's actuated-joint order, torque input, base state in
// the root link's frame. Owns its shapes, colliders and limit constraints and
// removes them from the world on destruction. Built by buildMultiBody().
#pragma once

#include "go2_sim_bullet/robot_model.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <memory>
#include <vector>

class btMultiBody;
class btMultiBodyDynamicsWorld;
class btMultiBodyLinkCollider;
class btMultiBodyConstraint;
class btCollisionShape;
class btCollisionObject;

namespace go2_sim_bullet {

struct MultibodyBuildOptions;
class MultibodyRobot;
std::unique_ptr<MultibodyRobot> buildMultiBody(const RobotModel& model,
                                               btMultiBodyDynamicsWorld& world,
                                               const MultibodyBuildOptions& options);

class MultibodyRobot {
 public:
  ~MultibodyRobot();
  MultibodyRobot(const MultibodyRobot&) = delete;
  MultibodyRobot& operator=(const MultibodyRobot&) = delete;

  const RobotModel& model() const { return model_; }
  int numJoints() const { return model_.numActuated(); }
  btMultiBody* multibody() const { return mb_; }
  int numMultibodyLinks() const;
  // Multibody link index (Bullet) of actuated joint i.
  int multibodyLinkOfJoint(int i) const { return joint_to_mb_link_[i]; }
  double massKg() const;  // sum of the multibody's base and link masses

  Eigen::VectorXd jointPositions() const;
  Eigen::VectorXd jointVelocities() const;
  // Both into caller-owned vectors of size numJoints() (no allocation per physics step).
  void jointState(Eigen::VectorXd* q, Eigen::VectorXd* qd) const;
  // Adds torques for the next stepSimulation() call (cleared by Bullet after it).
  void addJointTorques(const Eigen::VectorXd& tau_nm);

  // Pose and velocity of the root link frame (not the COM) in the world.
  Eigen::Isometry3d basePose() const;
  Eigen::Vector3d baseLinearVelocityWorld() const;
  Eigen::Vector3d baseAngularVelocityWorld() const;
  // Teleports the robot: root link pose, joint angles, zero velocities.
  void resetState(const Eigen::Isometry3d& base_pose, const Eigen::VectorXd& q);

  // True if this collision object belongs to the robot; *is_base tells if it is the trunk.
  bool owns(const btCollisionObject* obj, bool* is_base = nullptr) const;
  // Actuated joint whose child body is this collider, -1 for the base or a foreign object.
  int jointOfCollider(const btCollisionObject* obj) const;

 private:
  friend std::unique_ptr<MultibodyRobot> buildMultiBody(const RobotModel&,
                                                        btMultiBodyDynamicsWorld&,
                                                        const MultibodyBuildOptions&);
  MultibodyRobot(const RobotModel& model, btMultiBodyDynamicsWorld& world);

  RobotModel model_;
  btMultiBodyDynamicsWorld& world_;
  std::unique_ptr<btMultiBody> mb_owner_;
  btMultiBody* mb_ = nullptr;  // == mb_owner_.get()
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders_;
  std::vector<std::unique_ptr<btMultiBodyConstraint>> constraints_;
  std::vector<int> joint_to_mb_link_;
  std::vector<int> mb_link_to_joint_;
  Eigen::Vector3d base_com_m_ = Eigen::Vector3d::Zero();  // root COM in the root link frame
};

}  // namespace go2_sim_bullet
