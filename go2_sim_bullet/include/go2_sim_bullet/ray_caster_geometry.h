// Geometry helpers shared by the ray-casting backends: validation of the World
// primitives and the exact cylinder normal. ROS-free.
#pragma once

#include <go2_sim_bullet/world.h>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace go2_sim_bullet {

// "world object 3 'wall_n'": for error messages.
std::string objectLabel(const World& world, std::size_t index);

// Throws std::invalid_argument naming the object if a centre, yaw or size is
// not finite or a size is not > 0.
void validateWorldGeometry(const World& world);

// All boxes and cylinders as one triangle mesh (cylinders as prisms of
// `cylinder_segments` sides whose chord error is balanced: facet midpoints are as
// far inside the circle as the vertices are outside, < 1 mm for r = 0.5 m, 32 sides).
struct WorldMesh {
  std::vector<float> vertices;       // x, y, z per vertex
  std::vector<unsigned> triangles;   // 3 vertex indices per triangle
  std::vector<int> triangle_object;  // World::objects index per triangle
};
WorldMesh buildWorldMesh(const World& world, int cylinder_segments);

// Compact per-object data the backends need after a hit (cache-friendly: the
// WorldObject itself carries strings).
struct HitShape {
  bool cylinder = false;
  Eigen::Vector3f centre_m = Eigen::Vector3f::Zero();
  float radius_m = 0.f, half_height_m = 0.f;
};
std::vector<HitShape> hitShapes(const World& world);

// Outward unit normal of a cylinder (axis along map z) at a surface point:
// radial on the side, +-z on the caps (whichever is nearer).
inline Eigen::Vector3f cylinderNormal(const HitShape& cyl, const Eigen::Vector3f& p) {
  const Eigen::Vector3f& c = cyl.centre_m;
  const Eigen::Vector2f radial(p.x() - c.x(), p.y() - c.y());
  const float radial_norm = radial.norm();
  const float side_gap = std::abs(radial_norm - cyl.radius_m);
  const float cap_gap = std::abs(std::abs(p.z() - c.z()) - cyl.half_height_m);
  if (cap_gap < side_gap || radial_norm < 1e-6f) {
    return Eigen::Vector3f(0.f, 0.f, p.z() > c.z() ? 1.f : -1.f);
  }
  return Eigen::Vector3f(radial.x() / radial_norm, radial.y() / radial_norm, 0.f);
}

}  // namespace go2_sim_bullet
