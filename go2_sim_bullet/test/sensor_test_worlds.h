// Small analytic worlds shared by the sensor gtests.
#pragma once

#include <go2_sim_bullet/world.h>

#include <string>

namespace go2_sim_bullet {
namespace test {

inline WorldObject makeBox(ObjectKind kind, double x, double y, double z, double sx, double sy,
                           double sz, const std::string& name = "", Rgb colour = Rgb()) {
  WorldObject o;
  o.kind = kind;
  o.shape = Shape::Box;
  o.centre_m = Eigen::Vector3d(x, y, z);
  o.size_m = Eigen::Vector3d(sx, sy, sz);
  o.name = name;
  o.colour = colour;
  return o;
}

// Room with inner faces at x = +-half_x, y = +-half_y; 0.2 m walls of height
// wall_h; no ceiling. Objects 0..3: east, west, north, south.
inline World boxRoom(double half_x = 5.0, double half_y = 4.0, double wall_h = 2.5) {
  constexpr double t = 0.2;
  World w;
  w.min_x_m = -half_x - t;
  w.max_x_m = half_x + t;
  w.min_y_m = -half_y - t;
  w.max_y_m = half_y + t;
  const double h = wall_h / 2;
  w.objects.push_back(
      makeBox(ObjectKind::Wall, half_x + t / 2, 0, h, t, 2 * half_y + 2 * t, wall_h, "wall_east"));
  w.objects.push_back(
      makeBox(ObjectKind::Wall, -half_x - t / 2, 0, h, t, 2 * half_y + 2 * t, wall_h, "wall_west"));
  w.objects.push_back(
      makeBox(ObjectKind::Wall, 0, half_y + t / 2, h, 2 * half_x, t, wall_h, "wall_north"));
  w.objects.push_back(
      makeBox(ObjectKind::Wall, 0, -half_y - t / 2, h, 2 * half_x, t, wall_h, "wall_south"));
  return w;
}

}  // namespace test
}  // namespace go2_sim_bullet
