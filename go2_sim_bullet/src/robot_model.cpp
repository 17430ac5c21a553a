#include "go2_sim_bullet/robot_model.h"

#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>
#include <stdexcept>

namespace go2_sim_bullet {
namespace {

Eigen::Isometry3d toIsometry(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return t;
}

[[noreturn]] void fail(const std::string& source, const std::string& what) {
  throw std::runtime_error(source + ": " + what);
}

}  // namespace

RobotModel RobotModel::fromUrdfFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw std::runtime_error(path + ": cannot open URDF file");
  }
  std::stringstream ss;
  ss << in.rdbuf();
  return fromUrdfString(ss.str(), path);
}

RobotModel RobotModel::fromUrdfString(const std::string& xml, const std::string& source) {
  urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDF(xml);
  if (!urdf) {
    fail(source, "not a valid URDF document");
  }
  RobotModel m;
  // Links in a deterministic order: depth-first from the root, children in joint order.
  std::function<void(const urdf::LinkConstSharedPtr&, int)> add =
      [&](const urdf::LinkConstSharedPtr& l, int parent_joint) {
        LinkSpec spec;
        spec.name = l->name;
        spec.parent_joint = parent_joint;
        if (l->inertial) {
          const auto& in = *l->inertial;
          spec.mass_kg = in.mass;
          const Eigen::Isometry3d o = toIsometry(in.origin);
          if (!o.linear().isIdentity(1e-9)) {
            fail(source, "link '" + l->name + "': inertial origin must have rpy = 0");
          }
          const double off = std::abs(in.ixy) + std::abs(in.ixz) + std::abs(in.iyz);
          if (off > 1e-6 * (in.ixx + in.iyy + in.izz)) {
            fail(source, "link '" + l->name + "': inertia must be diagonal (ixy, ixz, iyz = 0)");
          }
          spec.com_m = o.translation();
          spec.inertia_diag = Eigen::Vector3d(in.ixx, in.iyy, in.izz);
        }
        for (const auto& c : l->collision_array) {
          if (!c || !c->geometry) {
            continue;
          }
          CollisionShapeSpec cs;
          cs.origin = toIsometry(c->origin);
          switch (c->geometry->type) {
            case urdf::Geometry::BOX: {
              const auto& b = static_cast<const urdf::Box&>(*c->geometry);
              cs.type = CollisionShapeSpec::Type::Box;
              cs.box_size_m = Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z);
              break;
            }
            case urdf::Geometry::CYLINDER: {
              const auto& cy = static_cast<const urdf::Cylinder&>(*c->geometry);
              cs.type = CollisionShapeSpec::Type::Cylinder;
              cs.radius_m = cy.radius;
              cs.length_m = cy.length;
              break;
            }
            case urdf::Geometry::SPHERE: {
              cs.type = CollisionShapeSpec::Type::Sphere;
              cs.radius_m = static_cast<const urdf::Sphere&>(*c->geometry).radius;
              break;
            }
            default:
              fail(source, "link '" + l->name + "': only box, cylinder and sphere collisions");
          }
          spec.collisions.push_back(cs);
        }
        const int index = static_cast<int>(m.links_.size());
        m.link_index_[spec.name] = index;
        m.links_.push_back(spec);
        m.topo_order_.push_back(index);
        if (parent_joint >= 0) {
          m.joints_[parent_joint].child_link = index;
        }
        for (const auto& j : l->child_joints) {
          JointSpec js;
          js.name = j->name;
          js.parent_link = index;
          js.origin = toIsometry(j->parent_to_joint_origin_transform);
          if (j->type == urdf::Joint::REVOLUTE) {
            js.type = JointSpec::Type::Revolute;
            js.axis = Eigen::Vector3d(j->axis.x, j->axis.y, j->axis.z).normalized();
            if (!j->limits) {
              fail(source, "joint '" + j->name + "': revolute joint needs <limit>");
            }
            js.lower_rad = j->limits->lower;
            js.upper_rad = j->limits->upper;
            js.effort_nm = j->limits->effort;
            js.velocity_radps = j->limits->velocity;
            if (!(js.lower_rad < js.upper_rad) || !(js.effort_nm > 0.0)) {
              fail(source, "joint '" + j->name + "': needs lower < upper and effort > 0");
            }
          } else if (j->type == urdf::Joint::FIXED) {
            js.type = JointSpec::Type::Fixed;
          } else {
            fail(source, "joint '" + j->name + "': only revolute and fixed joints are supported");
          }
          const int ji = static_cast<int>(m.joints_.size());
          m.joint_index_[js.name] = ji;
          m.joints_.push_back(js);
          add(urdf->getLink(j->child_link_name), ji);
        }
      };
  add(urdf->getRoot(), -1);
  m.root_ = 0;
  // Actuated joints in URDF joint order (depth-first = document order for our trees).
  for (size_t i = 0; i < m.joints_.size(); ++i) {
    if (m.joints_[i].type == JointSpec::Type::Revolute) {
      m.joints_[i].actuated_index = static_cast<int>(m.actuated_.size());
      m.actuated_.push_back(static_cast<int>(i));
    }
  }
  return m;
}

int RobotModel::linkIndex(const std::string& name) const {
  auto it = link_index_.find(name);
  return it == link_index_.end() ? -1 : it->second;
}

int RobotModel::jointIndex(const std::string& name) const {
  auto it = joint_index_.find(name);
  return it == joint_index_.end() ? -1 : it->second;
}

double RobotModel::totalMassKg() const {
  double m = 0.0;
  for (const auto& l : links_) {
    m += l.mass_kg;
  }
  return m;
}

std::vector<Eigen::Isometry3d> RobotModel::linkPosesInRoot(const Eigen::VectorXd& q) const {
  std::vector<Eigen::Isometry3d> poses(links_.size(), Eigen::Isometry3d::Identity());
  for (int li : topo_order_) {
    const LinkSpec& l = links_[li];
    if (l.parent_joint < 0) {
      continue;
    }
    const JointSpec& j = joints_[l.parent_joint];
    Eigen::Isometry3d t = poses[j.parent_link] * j.origin;
    if (j.type == JointSpec::Type::Revolute && j.actuated_index < q.size()) {
      t.rotate(Eigen::AngleAxisd(q[j.actuated_index], j.axis));
    }
    poses[li] = t;
  }
  return poses;
}

Eigen::Isometry3d RobotModel::linkPoseInRoot(int link, const Eigen::VectorXd& q) const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  while (link >= 0 && links_[link].parent_joint >= 0) {
    const JointSpec& j = joints_[links_[link].parent_joint];
    Eigen::Isometry3d local = j.origin;
    if (j.type == JointSpec::Type::Revolute && j.actuated_index < q.size()) {
      local.rotate(Eigen::AngleAxisd(q[j.actuated_index], j.axis));
    }
    t = local * t;
    link = j.parent_link;
  }
  return t;
}

}  // namespace go2_sim_bullet
