#include "go2_sim_bullet/multibody_robot.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

namespace go2_sim_bullet {

MultibodyRobot::MultibodyRobot(const RobotModel& model, btMultiBodyDynamicsWorld& world)
    : model_(model), world_(world) {}

MultibodyRobot::~MultibodyRobot() {
  for (auto& c : constraints_) {
    world_.removeMultiBodyConstraint(c.get());
  }
  for (auto& c : colliders_) {
    world_.removeCollisionObject(c.get());
  }
  if (mb_) {
    world_.removeMultiBody(mb_);
  }
}

int MultibodyRobot::numMultibodyLinks() const {
  return mb_->getNumLinks();
}

double MultibodyRobot::massKg() const {
  double m = mb_->getBaseMass();
  for (int i = 0; i < mb_->getNumLinks(); ++i) {
    m += mb_->getLink(i).m_mass;
  }
  return m;
}

Eigen::VectorXd MultibodyRobot::jointPositions() const {
  Eigen::VectorXd q(numJoints());
  for (int i = 0; i < numJoints(); ++i) {
    q[i] = mb_->getJointPos(joint_to_mb_link_[i]);
  }
  return q;
}

Eigen::VectorXd MultibodyRobot::jointVelocities() const {
  Eigen::VectorXd qd(numJoints());
  for (int i = 0; i < numJoints(); ++i) {
    qd[i] = mb_->getJointVel(joint_to_mb_link_[i]);
  }
  return qd;
}

void MultibodyRobot::jointState(Eigen::VectorXd* q, Eigen::VectorXd* qd) const {
  for (int i = 0; i < numJoints(); ++i) {
    (*q)[i] = mb_->getJointPos(joint_to_mb_link_[i]);
    (*qd)[i] = mb_->getJointVel(joint_to_mb_link_[i]);
  }
}

void MultibodyRobot::addJointTorques(const Eigen::VectorXd& tau_nm) {
  for (int i = 0; i < numJoints(); ++i) {
    mb_->addJointTorque(joint_to_mb_link_[i], tau_nm[i]);
  }
}

Eigen::Isometry3d MultibodyRobot::basePose() const {
  const btVector3 p = mb_->getBasePos();
  const btQuaternion q = mb_->getWorldToBaseRot().inverse();  // base -> world
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized().toRotationMatrix();
  t.translation() = Eigen::Vector3d(p.x(), p.y(), p.z()) - t.linear() * base_com_m_;
  return t;
}

Eigen::Vector3d MultibodyRobot::baseAngularVelocityWorld() const {
  const btVector3 w = mb_->getBaseOmega();
  return Eigen::Vector3d(w.x(), w.y(), w.z());
}

Eigen::Vector3d MultibodyRobot::baseLinearVelocityWorld() const {
  const btVector3 v = mb_->getBaseVel();
  const Eigen::Vector3d r = basePose().linear() * (-base_com_m_);  // COM -> link origin
  return Eigen::Vector3d(v.x(), v.y(), v.z()) + baseAngularVelocityWorld().cross(r);
}

void MultibodyRobot::resetState(const Eigen::Isometry3d& base_pose, const Eigen::VectorXd& q) {
  const Eigen::Quaterniond rq(base_pose.linear());
  const Eigen::Vector3d com = base_pose * base_com_m_;
  mb_->setBasePos(btVector3(com.x(), com.y(), com.z()));
  mb_->setWorldToBaseRot(btQuaternion(rq.x(), rq.y(), rq.z(), rq.w()).inverse());
  mb_->setBaseVel(btVector3(0, 0, 0));
  mb_->setBaseOmega(btVector3(0, 0, 0));
  for (int i = 0; i < numJoints(); ++i) {
    mb_->setJointPos(joint_to_mb_link_[i], q[i]);
    mb_->setJointVel(joint_to_mb_link_[i], 0.0);
  }
  mb_->clearForcesAndTorques();
  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_m;
  mb_->forwardKinematics(scratch_q, scratch_m);
  mb_->updateCollisionObjectWorldTransforms(scratch_q, scratch_m);
}

int MultibodyRobot::jointOfCollider(const btCollisionObject* obj) const {
  const auto* col = btMultiBodyLinkCollider::upcast(obj);
  if (!col || col->m_multiBody != mb_ || col->m_link < 0 ||
      col->m_link >= static_cast<int>(mb_link_to_joint_.size())) {
    return -1;
  }
  return mb_link_to_joint_[col->m_link];
}

bool MultibodyRobot::owns(const btCollisionObject* obj, bool* is_base) const {
  const auto* col = btMultiBodyLinkCollider::upcast(obj);
  if (!col || col->m_multiBody != mb_) {
    return false;
  }
  if (is_base) {
    *is_base = col->m_link < 0;
  }
  return true;
}

}  // namespace go2_sim_bullet
