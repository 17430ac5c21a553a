// The ROS-free simulator core: a Bullet multibody world built from a World (ground plane
// plus static primitives), the Go2 as a btMultiBody from its URDF, and the trot controller
// between them. One step() is one physics step (joint PD every step, gait every
// control_decimation steps). Falls are detected; with auto_recover the robot is put back
// on its feet (scripted: placed sitting at the fall position, then stands up) after a delay.
// A rigid_base mode replaces the legged dynamics with one sliding trunk body (velocity
// controlled) for fast runs and for the benchmark's baseline.
#pragma once

#include "go2_sim_bullet/robot_model.h"
#include "go2_sim_bullet/trot_controller.h"
#include "go2_sim_bullet/urdf_builder.h"
#include "go2_sim_bullet/world.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

class btCollisionObject;
class btCollisionShape;
class btRigidBody;

namespace go2_sim_bullet {

struct SimulatorConfig {
  double physics_dt_s = 0.001;
  int control_decimation = 2;  // gait/IK update every N physics steps (2 -> 500 Hz)
  int solver_iterations = 10;
  // Early exit of the solver iterations: squared velocity residual [m^2/s^2]; 0 = always
  // run solver_iterations.
  double solver_residual_threshold = 1e-6;
  double ground_friction = 1.0;
  double object_friction = 0.6;
  bool rigid_base = false;
  double fall_tilt_rad = 0.698;  // 40 deg roll/pitch (trunk z axis from vertical)
  bool auto_recover = true;
  double recover_delay_s = 2.0;
  // Collision counting: a (robot collider, world object) pair that touches again after
  // at least this long apart is a new contact event (grazing a wall counts once).
  double collision_release_s = 0.1;
  TrotParams trot;
  MultibodyBuildOptions build;
};

enum class LocomotionState { Standing, Walking, Sitting, Fallen, Recovering };

// One counted contact event (Simulator::collisionCount): when, which robot collider
// ("trunk" or the joint whose link it is), which world object, and where (world frame).
struct CollisionEvent {
  double t_s = 0.0;
  std::string robot_part;
  std::string object;
  Eigen::Vector3d point_world = Eigen::Vector3d::Zero();
};
const char* toString(LocomotionState s);

class Simulator {
 public:
  // Throws std::runtime_error on a bad URDF or config.
  Simulator(const RobotModel& model, const World& world, const SimulatorConfig& config);
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  // Places the robot standing at (x, y) with heading yaw, zero velocity, time unchanged.
  void resetRobot(double x_m, double y_m, double yaw_rad);
  // Teleports the trunk (joints kept, velocities zeroed); for tests and scripted pushes.
  void setBasePose(const Eigen::Isometry3d& pose);
  void setCmdVel(double vx_mps, double vy_mps, double wz_radps);
  void requestSit(bool sit);
  void step();  // one physics step
  void stepFor(double duration_s);

  double timeS() const { return static_cast<double>(steps_) * config_.physics_dt_s; }
  std::uint64_t stepCount() const { return steps_; }
  const SimulatorConfig& config() const { return config_; }
  const RobotModel& model() const { return model_; }
  const World& world() const { return world_; }

  Eigen::Isometry3d basePose() const;  // root link `base` in map
  // Twist of the base in the base frame (as in nav_msgs/Odometry child frame).
  Eigen::Vector3d baseLinearVelocity() const;
  Eigen::Vector3d baseAngularVelocity() const;
  Eigen::Vector3d baseLinearVelocityWorld() const;
  // World (map) pose of any URDF link by name (base, lidar_link, camera_link,
  // camera_optical_frame, imu_link, legs). Throws std::out_of_range for an unknown name.
  Eigen::Isometry3d linkPose(const std::string& link) const;
  std::vector<std::string> jointNames() const;
  Eigen::VectorXd jointPositions() const;
  Eigen::VectorXd jointVelocities() const;
  Eigen::VectorXd jointEfforts() const { return last_tau_; }

  // Contact points in the collision world after the last step (diagnostics, benchmark).
  int contactPointCount() const;
  LocomotionState state() const { return state_; }
  std::uint32_t fallCount() const { return fall_count_; }
  // Contact events of any robot link other than a foot with a world object (walls, boxes,
  // cylinders, victims, distractors; the ground and rubble blocks excluded) since
  // construction. On a calf collider (knee + foot capsule) a contact within the foot
  // sphere + 3 cm of its centre is the foot's and is not counted. Checked every control
  // update.
  std::uint32_t collisionCount() const { return collision_count_; }
  // The events behind collisionCount(), oldest first (the first kMaxCollisionEvents).
  static constexpr std::size_t kMaxCollisionEvents = 10000;
  const std::vector<CollisionEvent>& collisionEvents() const { return collision_events_; }
  const TrotController& controller() const { return controller_; }

 private:
  void buildWorld();
  void controlUpdate();
  bool trunkOnGround() const;
  void startRecovery();
  void countCollisions();

  RobotModel model_;
  World world_;
  SimulatorConfig config_;
  TrotController controller_;

  struct Bullet;  // collision config, dispatcher, broadphase, solver, dynamics world
  std::unique_ptr<Bullet> bt_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<std::unique_ptr<btCollisionObject>> statics_;
  std::vector<std::unique_ptr<btRigidBody>> dynamics_;
  std::vector<const btCollisionObject*> ground_like_;  // ground plane and rubble
  std::unique_ptr<MultibodyRobot> robot_;
  std::unique_ptr<btRigidBody> rigid_base_;

  // Pose in the root of links attached to it by fixed joints only (sensor frames): their
  // world pose needs no joint state. Identity + false for links behind a moving joint.
  std::vector<std::pair<bool, Eigen::Isometry3d>> rigid_link_in_root_;
  std::uint64_t steps_ = 0;
  Eigen::VectorXd last_tau_;
  Eigen::VectorXd q_scratch_, qd_scratch_;  // joint state read every physics step
  LocomotionState state_ = LocomotionState::Standing;
  std::uint32_t fall_count_ = 0;
  std::uint32_t collision_count_ = 0;
  // (robot collider, world object) pairs in contact, with the last sim time they touched.
  struct TouchingPair {
    const btCollisionObject* robot;
    const btCollisionObject* other;
    double last_touch_s;
  };
  std::vector<TouchingPair> touching_;
  std::vector<CollisionEvent> collision_events_;
  std::vector<int> foot_link_of_joint_;  // per actuated joint: the *_foot link below it, or -1
  std::vector<double> foot_radius_of_joint_;
  double fallen_since_s_ = 0.0;
};

}  // namespace go2_sim_bullet
