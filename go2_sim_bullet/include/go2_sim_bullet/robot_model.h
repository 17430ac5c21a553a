// A robot's kinematic tree, masses and collision shapes parsed from URDF (urdfdom),
// plus forward kinematics of every link. ROS-free; the URDF->btMultiBody builder and
// the simulator's link-pose queries both use it, so they agree with robot_description.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <map>
#include <string>
#include <vector>

namespace go2_sim_bullet {

struct CollisionShapeSpec {
  enum class Type { Box, Cylinder, Sphere };
  Type type = Type::Box;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // in the link frame
  Eigen::Vector3d box_size_m = Eigen::Vector3d::Zero();      // Box: full extents
  double radius_m = 0.0;                                     // Cylinder, Sphere
  double length_m = 0.0;                                     // Cylinder (along its z)
};

struct LinkSpec {
  std::string name;
  int parent_joint = -1;  // index into RobotModel::joints(), -1 for the root
  double mass_kg = 0.0;
  Eigen::Vector3d com_m = Eigen::Vector3d::Zero();         // centre of mass in the link frame
  Eigen::Vector3d inertia_diag = Eigen::Vector3d::Zero();  // about the COM, link axes [kg m^2]
  std::vector<CollisionShapeSpec> collisions;
};

struct JointSpec {
  enum class Type { Revolute, Fixed };
  std::string name;
  Type type = Type::Fixed;
  int parent_link = -1;
  int child_link = -1;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // parent link -> joint frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();           // unit, in the joint frame
  double lower_rad = 0.0, upper_rad = 0.0;
  double effort_nm = 0.0, velocity_radps = 0.0;
  int actuated_index = -1;  // position in RobotModel::actuatedJoints(), -1 if fixed
};

class RobotModel {
 public:
  // Parses URDF text. Throws std::runtime_error naming `source` and the reason (bad XML,
  // unsupported joint type, rotated or non-diagonal inertia, ...).
  static RobotModel fromUrdfString(const std::string& xml, const std::string& source = "urdf");
  static RobotModel fromUrdfFile(const std::string& path);

  const std::vector<LinkSpec>& links() const { return links_; }
  const std::vector<JointSpec>& joints() const { return joints_; }
  // Revolute joints in URDF document order (their index = actuated_index).
  const std::vector<int>& actuatedJoints() const { return actuated_; }
  int numActuated() const { return static_cast<int>(actuated_.size()); }
  int rootLink() const { return root_; }
  int linkIndex(const std::string& name) const;   // -1 if unknown
  int jointIndex(const std::string& name) const;  // -1 if unknown
  double totalMassKg() const;

  // Pose of every link relative to the root link for actuated joint angles q
  // (size numActuated()). Indexed like links().
  std::vector<Eigen::Isometry3d> linkPosesInRoot(const Eigen::VectorXd& q) const;
  // Pose of one link relative to the root link.
  Eigen::Isometry3d linkPoseInRoot(int link, const Eigen::VectorXd& q) const;

 private:
  std::vector<LinkSpec> links_;
  std::vector<JointSpec> joints_;
  std::vector<int> actuated_;
  std::vector<int> topo_order_;  // links, parents before children
  std::map<std::string, int> link_index_, joint_index_;
  int root_ = -1;
};

}  // namespace go2_sim_bullet
