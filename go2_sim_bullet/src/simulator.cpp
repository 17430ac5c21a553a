#include "go2_sim_bullet/simulator.h"

#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

namespace go2_sim_bullet {

struct Simulator::Bullet {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
};

namespace {

constexpr int kStaticGroup = btBroadphaseProxy::StaticFilter;
constexpr int kStaticMask = btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter;
constexpr double kFootRadiusM = 0.022;
constexpr double kRubbleTileM = 2.0;
// Contacts within the foot sphere + this of the foot centre are the foot's: the lowest
// ~5 cm of the tapered shin capsule touch box edges and plates the feet step onto.
constexpr double kFootZoneM = 0.03;

btTransform objectTransform(const WorldObject& o) {
  btTransform t;
  t.setIdentity();
  t.setOrigin(btVector3(o.centre_m.x(), o.centre_m.y(), o.centre_m.z()));
  t.setRotation(btQuaternion(btVector3(0, 0, 1), o.yaw_rad));
  return t;
}

}  // namespace

const char* toString(LocomotionState s) {
  switch (s) {
    case LocomotionState::Standing:
      return "standing";
    case LocomotionState::Walking:
      return "walking";
    case LocomotionState::Sitting:
      return "sitting";
    case LocomotionState::Fallen:
      return "fallen";
    case LocomotionState::Recovering:
      return "recovering";
  }
  return "?";
}

Simulator::Simulator(const RobotModel& model, const World& world, const SimulatorConfig& config)
    : model_(model), world_(world), config_(config), controller_(model, config.trot) {
  if (!(config_.physics_dt_s > 0.0 && config_.physics_dt_s <= 0.01)) {
    throw std::runtime_error("physics_dt_s must be in (0, 0.01]");
  }
  if (config_.control_decimation < 1) {
    throw std::runtime_error("control_decimation must be >= 1");
  }
  bt_ = std::make_unique<Bullet>();
  btMultiBodyDynamicsWorld& w = bt_->world;
  w.setGravity(btVector3(0, 0, -9.81));
  // Static objects never move: do not recompute their AABBs every step (the default).
  w.setForceUpdateAllAabbs(false);
  btContactSolverInfo& si = w.getSolverInfo();
  si.m_numIterations = config_.solver_iterations;
  si.m_solverMode |= SOLVER_DISABLE_IMPLICIT_CONE_FRICTION;
  // Stop iterating once the largest squared velocity correction of an iteration is below
  // this (m^2/s^2): most steps converge in a few of the solver_iterations.
  si.m_leastSquaresResidualThreshold = static_cast<btScalar>(config_.solver_residual_threshold);
  buildWorld();
  last_tau_ = Eigen::VectorXd::Zero(model_.numActuated());
  q_scratch_ = qd_scratch_ = last_tau_;
  for (size_t i = 0; i < model_.links().size(); ++i) {
    bool fixed_chain = true;
    for (int l = static_cast<int>(i); l >= 0 && model_.links()[l].parent_joint >= 0;) {
      const JointSpec& j = model_.joints()[model_.links()[l].parent_joint];
      fixed_chain = fixed_chain && j.type == JointSpec::Type::Fixed;
      l = j.parent_link;
    }
    rigid_link_in_root_.emplace_back(
        fixed_chain,
        model_.linkPoseInRoot(static_cast<int>(i), Eigen::VectorXd::Zero(model_.numActuated())));
  }
  foot_link_of_joint_.assign(model_.numActuated(), -1);
  foot_radius_of_joint_.assign(model_.numActuated(), 0.0);
  for (size_t i = 0; i < model_.links().size(); ++i) {
    const LinkSpec& l = model_.links()[i];
    const std::string suffix = config_.build.foot_suffix;
    if (l.parent_joint < 0 || l.name.size() < suffix.size() ||
        l.name.compare(l.name.size() - suffix.size(), suffix.size(), suffix) != 0) {
      continue;
    }
    // Walk up the fixed joints to the actuated joint whose body holds this foot.
    int link = static_cast<int>(i);
    while (link >= 0 && model_.links()[link].parent_joint >= 0) {
      const JointSpec& j = model_.joints()[model_.links()[link].parent_joint];
      if (j.actuated_index >= 0) {
        foot_link_of_joint_[j.actuated_index] = static_cast<int>(i);
        double r = kFootRadiusM;
        for (const auto& c : l.collisions) {
          if (c.type == CollisionShapeSpec::Type::Sphere) {
            r = c.radius_m;
          }
        }
        foot_radius_of_joint_[j.actuated_index] = r;
        break;
      }
      link = j.parent_link;
    }
  }
  if (config_.rigid_base) {
    // The trunk with the legs' footprint as one body sliding at standing height.
    const double m = model_.totalMassKg();
    auto shape = std::make_unique<btBoxShape>(btVector3(0.30, 0.15, 0.057));
    btVector3 inertia;
    shape->calculateLocalInertia(m, inertia);
    btRigidBody::btRigidBodyConstructionInfo info(m, nullptr, shape.get(), inertia);
    info.m_friction = 0.0;
    rigid_base_ = std::make_unique<btRigidBody>(info);
    rigid_base_->setActivationState(DISABLE_DEACTIVATION);
    rigid_base_->setLinearFactor(btVector3(1, 1, 0));
    rigid_base_->setAngularFactor(btVector3(0, 0, 1));
    w.addRigidBody(rigid_base_.get(), config_.build.collision_group, config_.build.collision_mask);
    rigid_base_->setGravity(btVector3(0, 0, 0));  // after addRigidBody, which sets the world's
    shapes_.push_back(std::move(shape));
  } else {
    robot_ = buildMultiBody(model_, w, config_.build);
  }
  resetRobot(0.0, 0.0, 0.0);
}

Simulator::~Simulator() {
  btMultiBodyDynamicsWorld& w = bt_->world;
  robot_.reset();
  if (rigid_base_) {
    w.removeRigidBody(rigid_base_.get());
  }
  for (auto& b : dynamics_) {
    w.removeRigidBody(b.get());
  }
  for (auto& o : statics_) {
    w.removeCollisionObject(o.get());
  }
}

void Simulator::buildWorld() {
  btMultiBodyDynamicsWorld& w = bt_->world;
  auto plane = std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0.0);
  auto ground = std::make_unique<btCollisionObject>();
  ground->setCollisionShape(plane.get());
  ground->setFriction(config_.ground_friction);
  ground->setRestitution(0.0);
  ground->setCollisionFlags(btCollisionObject::CF_STATIC_OBJECT);
  ground->setActivationState(ISLAND_SLEEPING);
  w.addCollisionObject(ground.get(), config_.build.ground_group, kStaticMask);
  ground_like_.push_back(ground.get());
  shapes_.push_back(std::move(plane));
  statics_.push_back(std::move(ground));
  // Static rubble is merged into one compound object per kRubbleTileM tile: Bullet walks
  // every collision object several times per step (AABB, activation and island passes),
  // so a field of a thousand blocks as separate objects costs more than the robot's
  // contacts; a compound's AABB tree finds the blocks under a foot.
  std::map<std::pair<int, int>, btCompoundShape*> rubble_tiles;
  for (std::size_t oi = 0; oi < world_.objects.size(); ++oi) {
    const WorldObject& o = world_.objects[oi];
    std::unique_ptr<btCollisionShape> shape;
    if (o.shape == Shape::Box) {
      shape = std::make_unique<btBoxShape>(
          btVector3(o.size_m.x() * 0.5, o.size_m.y() * 0.5, o.size_m.z() * 0.5));
    } else {
      shape = std::make_unique<btCylinderShapeZ>(
          btVector3(o.size_m.x() * 0.5, o.size_m.x() * 0.5, o.size_m.z() * 0.5));
    }
    shape->setMargin(std::min(0.004, 0.2 * o.size_m.minCoeff()));
    if (o.is_static && o.kind == ObjectKind::Rubble) {
      const std::pair<int, int> tile(static_cast<int>(std::floor(o.centre_m.x() / kRubbleTileM)),
                                     static_cast<int>(std::floor(o.centre_m.y() / kRubbleTileM)));
      btCompoundShape*& compound = rubble_tiles[tile];
      if (!compound) {
        auto c = std::make_unique<btCompoundShape>(true);
        compound = c.get();
        shapes_.push_back(std::move(c));
      }
      compound->addChildShape(objectTransform(o), shape.get());
      shapes_.push_back(std::move(shape));
      continue;
    }
    if (o.is_static) {
      auto obj = std::make_unique<btCollisionObject>();
      obj->setCollisionShape(shape.get());
      obj->setWorldTransform(objectTransform(o));
      // Static and asleep: Bullet then skips its AABB update and island bookkeeping.
      obj->setCollisionFlags(btCollisionObject::CF_STATIC_OBJECT);
      obj->setActivationState(ISLAND_SLEEPING);
      obj->setUserIndex(static_cast<int>(oi));  // its name for collision events
      obj->setFriction(o.kind == ObjectKind::Rubble ? config_.ground_friction
                                                    : config_.object_friction);
      w.addCollisionObject(obj.get(), kStaticGroup, kStaticMask);
      if (o.kind == ObjectKind::Rubble) {
        ground_like_.push_back(obj.get());
      }
      statics_.push_back(std::move(obj));
    } else {
      const double mass = 200.0 * o.size_m.prod() * (o.shape == Shape::Box ? 1.0 : M_PI / 4.0);
      btVector3 inertia;
      shape->calculateLocalInertia(mass, inertia);
      btRigidBody::btRigidBodyConstructionInfo info(mass, nullptr, shape.get(), inertia);
      info.m_startWorldTransform = objectTransform(o);
      info.m_friction = config_.object_friction;
      auto body = std::make_unique<btRigidBody>(info);
      body->setUserIndex(static_cast<int>(oi));
      w.addRigidBody(body.get());
      dynamics_.push_back(std::move(body));
    }
    shapes_.push_back(std::move(shape));
  }
  for (const auto& [tile, compound] : rubble_tiles) {
    compound->recalculateLocalAabb();
    auto obj = std::make_unique<btCollisionObject>();
    obj->setCollisionShape(compound);
    obj->setCollisionFlags(btCollisionObject::CF_STATIC_OBJECT);
    obj->setActivationState(ISLAND_SLEEPING);
    obj->setFriction(config_.ground_friction);
    obj->setRestitution(0.0);
    w.addCollisionObject(obj.get(), kStaticGroup, kStaticMask);
    ground_like_.push_back(obj.get());
    statics_.push_back(std::move(obj));
  }
}

void Simulator::resetRobot(double x, double y, double yaw) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(x, y, config_.trot.body_height_m + kFootRadiusM + 0.003);
  pose.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  controller_.requestSit(false);
  controller_.reset(config_.trot.body_height_m);
  if (robot_) {
    robot_->resetState(pose, controller_.standingPose());
  } else {
    btTransform t;
    t.setIdentity();
    t.setOrigin(btVector3(x, y, pose.translation().z()));
    t.setRotation(btQuaternion(btVector3(0, 0, 1), yaw));
    rigid_base_->setWorldTransform(t);
    rigid_base_->setLinearVelocity(btVector3(0, 0, 0));
    rigid_base_->setAngularVelocity(btVector3(0, 0, 0));
  }
  state_ = LocomotionState::Standing;
}

void Simulator::setBasePose(const Eigen::Isometry3d& pose) {
  if (robot_) {
    robot_->resetState(pose, robot_->jointPositions());
  } else {
    resetRobot(pose.translation().x(), pose.translation().y(),
               std::atan2(pose.linear()(1, 0), pose.linear()(0, 0)));
  }
}

void Simulator::setCmdVel(double vx, double vy, double wz) {
  controller_.setCommand(vx, vy, wz);
}

void Simulator::requestSit(bool sit) {
  controller_.requestSit(sit);
}

bool Simulator::trunkOnGround() const {
  const btCollisionDispatcher& d = bt_->dispatcher;
  for (int i = 0; i < d.getNumManifolds(); ++i) {
    const btPersistentManifold* m = d.getManifoldByIndexInternal(i);
    if (m->getNumContacts() == 0) {
      continue;
    }
    bool base0 = false, base1 = false;
    const bool r0 = robot_->owns(m->getBody0(), &base0);
    const bool r1 = robot_->owns(m->getBody1(), &base1);
    const btCollisionObject* other = nullptr;
    if (r0 && base0) {
      other = m->getBody1();
    } else if (r1 && base1) {
      other = m->getBody0();
    } else {
      continue;
    }
    for (const btCollisionObject* g : ground_like_) {
      if (g == other) {
        for (int c = 0; c < m->getNumContacts(); ++c) {
          if (m->getContactPoint(c).getDistance() < 0.002) {
            return true;
          }
        }
      }
    }
  }
  return false;
}

int Simulator::contactPointCount() const {
  int n = 0;
  const btCollisionDispatcher& d = bt_->dispatcher;
  for (int i = 0; i < d.getNumManifolds(); ++i) {
    n += d.getManifoldByIndexInternal(i)->getNumContacts();
  }
  return n;
}

void Simulator::countCollisions() {
  const double now = timeS();
  const btCollisionDispatcher& d = bt_->dispatcher;
  Eigen::VectorXd q;  // joint angles, read only when a calf touches something
  for (int i = 0; i < d.getNumManifolds(); ++i) {
    const btPersistentManifold* m = d.getManifoldByIndexInternal(i);
    if (m->getNumContacts() == 0) {
      continue;
    }
    const btCollisionObject* b0 = m->getBody0();
    const btCollisionObject* b1 = m->getBody1();
    const bool r0 = robot_ ? robot_->owns(b0) : b0 == rigid_base_.get();
    const bool r1 = robot_ ? robot_->owns(b1) : b1 == rigid_base_.get();
    if (r0 == r1) {
      continue;  // not a robot-world pair
    }
    const btCollisionObject* robot = r0 ? b0 : b1;
    const btCollisionObject* other = r0 ? b1 : b0;
    if (std::find(ground_like_.begin(), ground_like_.end(), other) != ground_like_.end()) {
      continue;  // ground plane and rubble
    }
    const int joint = robot_ ? robot_->jointOfCollider(robot) : -1;
    const int foot = joint >= 0 ? foot_link_of_joint_[joint] : -1;
    bool touching = false;
    btVector3 where(0, 0, 0);
    for (int c = 0; c < m->getNumContacts() && !touching; ++c) {
      const btManifoldPoint& p = m->getContactPoint(c);
      if (p.getDistance() >= 0.002) {
        continue;
      }
      const btVector3 w = r0 ? p.getPositionWorldOnA() : p.getPositionWorldOnB();
      if (foot >= 0) {
        if (q.size() == 0) {
          q = robot_->jointPositions();
        }
        const Eigen::Vector3d foot_centre =
            robot_->basePose() * model_.linkPoseInRoot(foot, q).translation();
        if ((Eigen::Vector3d(w.x(), w.y(), w.z()) - foot_centre).norm() <
            foot_radius_of_joint_[joint] + kFootZoneM) {
          continue;  // the foot (or the shin right above it) on a box edge: not a collision
        }
      }
      touching = true;
      where = w;
    }
    if (!touching) {
      continue;
    }
    auto it = std::find_if(touching_.begin(), touching_.end(), [&](const TouchingPair& t) {
      return t.robot == robot && t.other == other;
    });
    if (it == touching_.end()) {
      ++collision_count_;
      touching_.push_back({robot, other, now});
      if (collision_events_.size() < kMaxCollisionEvents) {
        CollisionEvent e;
        e.t_s = now;
        e.robot_part = joint >= 0 ? model_.joints()[static_cast<std::size_t>(joint)].name
                                  : std::string("trunk");
        const int obj = other->getUserIndex();
        e.object = obj >= 0 && obj < static_cast<int>(world_.objects.size())
                       ? world_.objects[static_cast<std::size_t>(obj)].name
                       : std::string("?");
        e.point_world = Eigen::Vector3d(where.x(), where.y(), where.z());
        collision_events_.push_back(std::move(e));
      }
    } else {
      it->last_touch_s = now;
    }
  }
  touching_.erase(std::remove_if(touching_.begin(), touching_.end(),
                                 [&](const TouchingPair& t) {
                                   return now - t.last_touch_s > config_.collision_release_s;
                                 }),
                  touching_.end());
}

void Simulator::startRecovery() {
  // Scripted recovery: the robot is placed sitting, upright, where it fell, then stands.
  const Eigen::Isometry3d b = basePose();
  const double yaw = std::atan2(b.linear()(1, 0), b.linear()(0, 0));
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(b.translation().x(), b.translation().y(),
                                       config_.trot.sit_height_m + kFootRadiusM + 0.06);
  pose.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  controller_.requestSit(false);
  controller_.reset(config_.trot.sit_height_m);
  robot_->resetState(pose, controller_.sittingPose());
  state_ = LocomotionState::Recovering;
}

void Simulator::controlUpdate() {
  const double dt = config_.physics_dt_s * config_.control_decimation;
  if (state_ == LocomotionState::Fallen) {
    if (config_.auto_recover && timeS() - fallen_since_s_ >= config_.recover_delay_s) {
      startRecovery();
    }
    return;
  }
  RobotStateView s;
  s.base_pose = robot_->basePose();
  s.lin_vel_world = robot_->baseLinearVelocityWorld();
  s.ang_vel_world = robot_->baseAngularVelocityWorld();
  s.q = robot_->jointPositions();
  s.qd = robot_->jointVelocities();
  s.link_contact.assign(model_.numActuated(), 0);
  const btCollisionDispatcher& d = bt_->dispatcher;
  for (int i = 0; i < d.getNumManifolds(); ++i) {
    const btPersistentManifold* m = d.getManifoldByIndexInternal(i);
    bool touching = false;
    for (int c = 0; c < m->getNumContacts() && !touching; ++c) {
      touching = m->getContactPoint(c).getDistance() < 0.003;
    }
    if (touching) {
      for (const btCollisionObject* o : {m->getBody0(), m->getBody1()}) {
        const int j = robot_->jointOfCollider(o);
        if (j >= 0) {
          s.link_contact[j] = 1;
        }
      }
    }
  }
  const double tilt = std::acos(std::clamp(s.base_pose.linear()(2, 2), -1.0, 1.0));
  if (tilt > config_.fall_tilt_rad || trunkOnGround()) {
    state_ = LocomotionState::Fallen;
    ++fall_count_;
    fallen_since_s_ = timeS();
    return;
  }
  controller_.update(s, dt);
  const auto mode = controller_.mode();
  if (state_ == LocomotionState::Recovering && mode == TrotController::Mode::Stand &&
      std::abs(s.base_pose.translation().z() - config_.trot.body_height_m - kFootRadiusM) > 0.03) {
    return;  // still standing up
  }
  state_ = mode == TrotController::Mode::Walk  ? LocomotionState::Walking
           : mode == TrotController::Mode::Sit ? LocomotionState::Sitting
                                               : LocomotionState::Standing;
}

void Simulator::step() {
  const double h = config_.physics_dt_s;
  if (rigid_base_) {
    const Eigen::Vector3d c = controller_.command();
    const btTransform& t = rigid_base_->getWorldTransform();
    const double yaw = btScalar(2.0) * std::atan2(t.getRotation().z(), t.getRotation().w());
    rigid_base_->setLinearVelocity(btVector3(c.x() * std::cos(yaw) - c.y() * std::sin(yaw),
                                             c.x() * std::sin(yaw) + c.y() * std::cos(yaw), 0));
    rigid_base_->setAngularVelocity(btVector3(0, 0, c.z()));
    state_ = c.cwiseAbs().maxCoeff() > 1e-3 ? LocomotionState::Walking : LocomotionState::Standing;
  } else {
    if (steps_ % static_cast<std::uint64_t>(config_.control_decimation) == 0) {
      controlUpdate();
    }
    robot_->jointState(&q_scratch_, &qd_scratch_);
    if (state_ == LocomotionState::Fallen) {
      last_tau_ = -0.5 * qd_scratch_;  // limp with a little damping
    } else {
      controller_.torques(q_scratch_, qd_scratch_, &last_tau_);
    }
    robot_->addJointTorques(last_tau_);
  }
  bt_->world.stepSimulation(h, 0, h);
  ++steps_;
  if (steps_ % static_cast<std::uint64_t>(config_.control_decimation) == 0) {
    countCollisions();
  }
}

void Simulator::stepFor(double duration_s) {
  const auto n = static_cast<std::uint64_t>(std::llround(duration_s / config_.physics_dt_s));
  for (std::uint64_t i = 0; i < n; ++i) {
    step();
  }
}

Eigen::Isometry3d Simulator::basePose() const {
  if (robot_) {
    return robot_->basePose();
  }
  const btTransform& t = rigid_base_->getWorldTransform();
  const btQuaternion q = t.getRotation();
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).toRotationMatrix();
  p.translation() = Eigen::Vector3d(t.getOrigin().x(), t.getOrigin().y(), t.getOrigin().z());
  return p;
}

Eigen::Vector3d Simulator::baseLinearVelocityWorld() const {
  if (robot_) {
    return robot_->baseLinearVelocityWorld();
  }
  const btVector3 v = rigid_base_->getLinearVelocity();
  return Eigen::Vector3d(v.x(), v.y(), v.z());
}

Eigen::Vector3d Simulator::baseLinearVelocity() const {
  return basePose().linear().transpose() * baseLinearVelocityWorld();
}

Eigen::Vector3d Simulator::baseAngularVelocity() const {
  Eigen::Vector3d w;
  if (robot_) {
    w = robot_->baseAngularVelocityWorld();
  } else {
    const btVector3 a = rigid_base_->getAngularVelocity();
    w = Eigen::Vector3d(a.x(), a.y(), a.z());
  }
  return basePose().linear().transpose() * w;
}

Eigen::Isometry3d Simulator::linkPose(const std::string& link) const {
  const int i = model_.linkIndex(link);
  if (i < 0) {
    throw std::out_of_range("unknown URDF link '" + link + "'");
  }
  if (rigid_link_in_root_[i].first) {
    return basePose() * rigid_link_in_root_[i].second;
  }
  return basePose() * model_.linkPoseInRoot(i, jointPositions());
}

std::vector<std::string> Simulator::jointNames() const {
  std::vector<std::string> names;
  for (int j : model_.actuatedJoints()) {
    names.push_back(model_.joints()[j].name);
  }
  return names;
}

Eigen::VectorXd Simulator::jointPositions() const {
  return robot_ ? robot_->jointPositions() : controller_.standingPose();
}

Eigen::VectorXd Simulator::jointVelocities() const {
  return robot_ ? robot_->jointVelocities() : Eigen::VectorXd::Zero(model_.numActuated());
}

}  // namespace go2_sim_bullet
