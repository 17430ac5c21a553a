// The static world of a scenario as primitives in the `map` frame. Shared by
// the physics (collision shapes) and the sensors (ray casting, rendering), so
// both see exactly the same geometry. ROS-free.
#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

namespace go2_sim_bullet {

struct Rgb {
  float r = 0.5f, g = 0.5f, b = 0.5f;  // linear colour, each in [0, 1]
};

// VictimHead: the skin-coloured head box of a victim (its `id`), in physics and sensors
// like the body; ground truth is the body (Victim).
enum class ObjectKind { Wall, Box, Cylinder, Rubble, Victim, Distractor, VictimHead };
enum class Shape { Box, Cylinder };

struct WorldObject {
  ObjectKind kind = ObjectKind::Box;
  Shape shape = Shape::Box;
  Eigen::Vector3d centre_m = Eigen::Vector3d::Zero();  // centre of the shape in map
  double yaw_rad = 0.0;                                // rotation about map z
  // Box: full extents along its own x, y, z. Cylinder: (diameter, diameter, height).
  Eigen::Vector3d size_m = Eigen::Vector3d::Ones();
  Rgb colour;
  // false (a dynamic rigid body) is rejected by the scenario loader: the robot collides
  // with static objects only and the sensors render objects at their start pose.
  bool is_static = true;
  int id = -1;       // victim id for victims and their heads, -1 otherwise
  std::string name;  // for messages and rviz
};

struct World {
  // Axis-aligned extent of the building in map [m].
  double min_x_m = 0.0, min_y_m = 0.0, max_x_m = 10.0, max_y_m = 10.0;
  Rgb ground_colour{0.45f, 0.43f, 0.40f};
  std::vector<WorldObject> objects;  // the ground plane z = 0 is implicit
};

}  // namespace go2_sim_bullet
