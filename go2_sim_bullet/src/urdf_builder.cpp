#include "go2_sim_bullet/urdf_builder.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include <cmath>
#include <stdexcept>

namespace go2_sim_bullet {
namespace {

btTransform toBt(const Eigen::Isometry3d& t) {
  const Eigen::Quaterniond q(t.linear());
  return btTransform(btQuaternion(q.x(), q.y(), q.z(), q.w()),
                     btVector3(t.translation().x(), t.translation().y(), t.translation().z()));
}

btVector3 toBt(const Eigen::Vector3d& v) {
  return btVector3(v.x(), v.y(), v.z());
}

// One rigid body of the multibody: a link reached by a revolute joint (or the root)
// plus every link attached below it by fixed joints.
struct Body {
  int link = -1;      // the link whose frame is the body frame
  int mb_index = -2;  // -1 base, >= 0 multibody link
  double mass_kg = 0.0;
  Eigen::Vector3d com_m = Eigen::Vector3d::Zero();                       // in the body frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();                     // about com_m, body axes
  std::vector<std::pair<Eigen::Isometry3d, CollisionShapeSpec>> shapes;  // (link->body, spec)
  bool has_foot = false;
};

}  // namespace

std::unique_ptr<MultibodyRobot> buildMultiBody(const RobotModel& model,
                                               btMultiBodyDynamicsWorld& world,
                                               const MultibodyBuildOptions& options) {
  const auto& links = model.links();
  const auto& joints = model.joints();
  // Assign every link to a body and its offset within that body.
  std::vector<int> body_of(links.size(), -1);
  std::vector<Eigen::Isometry3d> offset(links.size(), Eigen::Isometry3d::Identity());
  std::vector<Body> bodies;
  for (size_t li = 0; li < links.size(); ++li) {  // links are in parent-first order
    const LinkSpec& l = links[li];
    const bool starts_body =
        l.parent_joint < 0 || joints[l.parent_joint].type == JointSpec::Type::Revolute;
    if (starts_body) {
      body_of[li] = static_cast<int>(bodies.size());
      Body b;
      b.link = static_cast<int>(li);
      b.mb_index = l.parent_joint < 0 ? -1 : static_cast<int>(bodies.size()) - 1;
      bodies.push_back(b);
    } else {
      const JointSpec& j = joints[l.parent_joint];
      body_of[li] = body_of[j.parent_link];
      offset[li] = offset[j.parent_link] * j.origin;
    }
  }
  // Merge masses (parallel axis theorem) and shapes.
  for (size_t li = 0; li < links.size(); ++li) {
    Body& b = bodies[body_of[li]];
    const LinkSpec& l = links[li];
    for (const auto& c : l.collisions) {
      b.shapes.emplace_back(offset[li] * c.origin, c);
    }
    if (l.name.size() >= options.foot_suffix.size() &&
        l.name.compare(l.name.size() - options.foot_suffix.size(), options.foot_suffix.size(),
                       options.foot_suffix) == 0) {
      b.has_foot = true;
    }
    if (l.mass_kg <= 0.0) {
      continue;
    }
    const Eigen::Vector3d c = offset[li] * l.com_m;
    const double m_new = b.mass_kg + l.mass_kg;
    const Eigen::Vector3d com_new = (b.mass_kg * b.com_m + l.mass_kg * c) / m_new;
    auto shift = [](double m, const Eigen::Vector3d& d) {
      return Eigen::Matrix3d(m *
                             (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose()));
    };
    const Eigen::Matrix3d R = offset[li].linear();
    const Eigen::Matrix3d i_link = R * l.inertia_diag.asDiagonal() * R.transpose();
    b.inertia =
        b.inertia + shift(b.mass_kg, b.com_m - com_new) + i_link + shift(l.mass_kg, c - com_new);
    b.mass_kg = m_new;
    b.com_m = com_new;
  }
  for (const Body& b : bodies) {
    if (b.mass_kg <= 0.0) {
      throw std::runtime_error("URDF link '" + links[b.link].name +
                               "' (with its fixed children) has no mass");
    }
  }

  std::unique_ptr<MultibodyRobot> robot(new MultibodyRobot(model, world));
  const Body& root = bodies[0];
  robot->base_com_m_ = root.com_m;
  const int n_links = static_cast<int>(bodies.size()) - 1;
  robot->mb_owner_.reset(new btMultiBody(n_links, root.mass_kg,
                                         toBt(Eigen::Vector3d(root.inertia.diagonal())),
                                         false /*fixed base*/, false /*can sleep*/));
  btMultiBody* mb = robot->mb_owner_.get();
  robot->mb_ = mb;
  robot->joint_to_mb_link_.assign(model.numActuated(), -1);
  for (size_t bi = 1; bi < bodies.size(); ++bi) {
    const Body& b = bodies[bi];
    const JointSpec& j = joints[links[b.link].parent_joint];
    const Body& parent = bodies[body_of[j.parent_link]];
    // Joint frame in the parent body frame; body frames are at the COM with link axes.
    const Eigen::Isometry3d parent_to_joint = offset[j.parent_link] * j.origin;
    const Eigen::Quaterniond rot_parent_to_this(parent_to_joint.linear().transpose());
    mb->setupRevolute(
        b.mb_index, b.mass_kg, toBt(Eigen::Vector3d(b.inertia.diagonal())), parent.mb_index,
        btQuaternion(rot_parent_to_this.x(), rot_parent_to_this.y(), rot_parent_to_this.z(),
                     rot_parent_to_this.w()),
        toBt(j.axis), toBt(Eigen::Vector3d(parent_to_joint.translation() - parent.com_m)),
        toBt(b.com_m), true);
    robot->joint_to_mb_link_[j.actuated_index] = b.mb_index;
  }
  robot->mb_link_to_joint_.assign(n_links, -1);
  for (int a = 0; a < model.numActuated(); ++a) {
    robot->mb_link_to_joint_[robot->joint_to_mb_link_[a]] = a;
  }
  mb->finalizeMultiDof();
  mb->setLinearDamping(0.0);
  mb->setAngularDamping(0.0);
  mb->setUseGyroTerm(true);
  mb->setHasSelfCollision(false);
  world.addMultiBody(mb);

  // Colliders: shapes relative to the body's COM frame; every body gets one (Bullet skips
  // constraints on links without a collider), shapeless ones meet nothing.
  auto endsWith = [](const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() &&
           s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  for (const Body& b : bodies) {
    const Eigen::Isometry3d com_to_body = Eigen::Isometry3d(Eigen::Translation3d(-b.com_m));
    int mask = options.collision_mask;
    for (const auto& suffix : options.no_ground_suffixes) {
      if (endsWith(links[b.link].name, suffix)) {
        mask &= ~options.ground_group;
      }
    }
    btCollisionShape* shape = nullptr;
    bool all_spheres = !b.shapes.empty();
    for (const auto& s : b.shapes) {
      all_spheres = all_spheres && s.second.type == CollisionShapeSpec::Type::Sphere;
    }
    auto keep = [&](std::unique_ptr<btCollisionShape> s) {
      shape = s.get();
      robot->shapes_.push_back(std::move(s));
    };
    auto primitive = [&](const CollisionShapeSpec& spec) -> std::unique_ptr<btCollisionShape> {
      std::unique_ptr<btCollisionShape> s;
      switch (spec.type) {
        case CollisionShapeSpec::Type::Box:
          s = std::make_unique<btBoxShape>(toBt(Eigen::Vector3d(spec.box_size_m * 0.5)));
          break;
        case CollisionShapeSpec::Type::Cylinder:
          s = std::make_unique<btCylinderShapeZ>(
              btVector3(spec.radius_m, spec.radius_m, spec.length_m * 0.5));
          break;
        case CollisionShapeSpec::Type::Sphere:
          s = std::make_unique<btSphereShape>(spec.radius_m);
          break;
      }
      if (spec.type != CollisionShapeSpec::Type::Sphere) {
        s->setMargin(options.collision_margin_m);
      }
      return s;
    };
    bool no_collision = b.shapes.empty();
    for (const auto& suffix : options.no_collision_suffixes) {
      no_collision = no_collision || endsWith(links[b.link].name, suffix);
    }
    if (no_collision) {
      keep(std::make_unique<btSphereShape>(0.01));
      mask = 0;  // a collider only so that Bullet solves this link's limit constraint
    } else if (b.shapes.size() == 1 &&
               (com_to_body * b.shapes[0].first).isApprox(Eigen::Isometry3d::Identity(), 1e-12)) {
      keep(primitive(b.shapes[0].second));
    } else if (all_spheres) {
      std::vector<btVector3> centres;
      std::vector<btScalar> radii;
      for (const auto& [pose, spec] : b.shapes) {
        centres.push_back(toBt(Eigen::Vector3d(com_to_body * pose.translation())));
        radii.push_back(static_cast<btScalar>(spec.radius_m));
      }
      keep(std::make_unique<btMultiSphereShape>(centres.data(), radii.data(),
                                                static_cast<int>(centres.size())));
    } else if (b.shapes.size() == 1) {
      // One offset box or cylinder: the convex hull of its corners (no compound).
      const auto& [pose, spec] = b.shapes[0];
      const Eigen::Isometry3d t = com_to_body * pose;
      auto hull = std::make_unique<btConvexHullShape>();
      if (spec.type == CollisionShapeSpec::Type::Box) {
        for (int i = 0; i < 8; ++i) {
          const Eigen::Vector3d c((i & 1 ? 0.5 : -0.5) * spec.box_size_m.x(),
                                  (i & 2 ? 0.5 : -0.5) * spec.box_size_m.y(),
                                  (i & 4 ? 0.5 : -0.5) * spec.box_size_m.z());
          hull->addPoint(toBt(Eigen::Vector3d(t * c)), false);
        }
      } else {
        for (int i = 0; i < 24; ++i) {
          const double a = 2.0 * M_PI * (i % 12) / 12.0;
          const Eigen::Vector3d c(spec.radius_m * std::cos(a), spec.radius_m * std::sin(a),
                                  (i < 12 ? 0.5 : -0.5) * spec.length_m);
          hull->addPoint(toBt(Eigen::Vector3d(t * c)), false);
        }
      }
      hull->recalcLocalAabb();
      hull->setMargin(options.collision_margin_m);
      keep(std::move(hull));
    } else {
      auto compound = std::make_unique<btCompoundShape>(false, static_cast<int>(b.shapes.size()));
      for (const auto& [pose, spec] : b.shapes) {
        auto s = primitive(spec);
        compound->addChildShape(toBt(com_to_body * pose), s.get());
        robot->shapes_.push_back(std::move(s));
      }
      keep(std::move(compound));
    }
    auto col = std::make_unique<btMultiBodyLinkCollider>(mb, b.mb_index);
    col->setCollisionShape(shape);
    col->setFriction(b.has_foot ? options.foot_friction : options.link_friction);
    col->setRestitution(0.0);
    col->setContactProcessingThreshold(0.001);
    if (b.has_foot && options.foot_friction_anchors) {
      col->setCollisionFlags(col->getCollisionFlags() | btCollisionObject::CF_HAS_FRICTION_ANCHOR);
    }
    world.addCollisionObject(col.get(), options.collision_group, mask);
    if (b.mb_index < 0) {
      mb->setBaseCollider(col.get());
    } else {
      mb->getLink(b.mb_index).m_collider = col.get();
    }
    robot->colliders_.push_back(std::move(col));
  }
  if (options.joint_limits) {
    for (int a = 0; a < model.numActuated(); ++a) {
      const JointSpec& j = joints[model.actuatedJoints()[a]];
      auto c = std::make_unique<btMultiBodyJointLimitConstraint>(mb, robot->joint_to_mb_link_[a],
                                                                 j.lower_rad, j.upper_rad);
      world.addMultiBodyConstraint(c.get());
      robot->constraints_.push_back(std::move(c));
    }
  }
  robot->resetState(Eigen::Isometry3d::Identity(), Eigen::VectorXd::Zero(model.numActuated()));
  return robot;
}

}  // namespace go2_sim_bullet
