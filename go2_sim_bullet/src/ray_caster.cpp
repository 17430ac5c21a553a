#include <go2_sim_bullet/bullet_ray_caster.h>
#include <go2_sim_bullet/embree_ray_caster.h>
#include <go2_sim_bullet/ray_caster.h>
#include <go2_sim_bullet/ray_caster_geometry.h>
#include <go2_sim_bullet/world.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace go2_sim_bullet {
namespace {

void addBox(const WorldObject& o, int index, WorldMesh& mesh) {
  const Eigen::Matrix3d rot = Eigen::AngleAxisd(o.yaw_rad, Eigen::Vector3d::UnitZ()).matrix();
  const unsigned base = static_cast<unsigned>(mesh.vertices.size() / 3);
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d local((i & 1) ? 0.5 : -0.5, (i & 2) ? 0.5 : -0.5, (i & 4) ? 0.5 : -0.5);
    const Eigen::Vector3d v = o.centre_m + rot * local.cwiseProduct(o.size_m);
    mesh.vertices.insert(mesh.vertices.end(), {static_cast<float>(v.x()), static_cast<float>(v.y()),
                                               static_cast<float>(v.z())});
  }
  // Two triangles per face; vertex bit 0 = +x, bit 1 = +y, bit 2 = +z.
  static const unsigned kFaces[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1},
                                        {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
  for (const auto& f : kFaces) {
    mesh.triangles.insert(mesh.triangles.end(), {base + f[0], base + f[1], base + f[2]});
    mesh.triangles.insert(mesh.triangles.end(), {base + f[0], base + f[2], base + f[3]});
    mesh.triangle_object.insert(mesh.triangle_object.end(), {index, index});
  }
}

// Prism with `segments` sides whose vertex radius balances the chord error: the
// facet midpoints are as far inside the true circle as the vertices are outside.
void addCylinder(const WorldObject& o, int index, int segments, WorldMesh& mesh) {
  const double radius = 0.5 * o.size_m.x();
  const double half_angle = M_PI / segments;
  const double vertex_radius = 2.0 * radius / (1.0 + std::cos(half_angle));
  const double half_h = 0.5 * o.size_m.z();
  const unsigned base = static_cast<unsigned>(mesh.vertices.size() / 3);
  auto push = [&mesh](double x, double y, double z) {
    mesh.vertices.insert(mesh.vertices.end(),
                         {static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)});
  };
  push(o.centre_m.x(), o.centre_m.y(), o.centre_m.z() - half_h);  // base + 0: bottom centre
  push(o.centre_m.x(), o.centre_m.y(), o.centre_m.z() + half_h);  // base + 1: top centre
  for (int s = 0; s < segments; ++s) {
    const double a = o.yaw_rad + 2.0 * M_PI * s / segments;
    const double x = o.centre_m.x() + vertex_radius * std::cos(a);
    const double y = o.centre_m.y() + vertex_radius * std::sin(a);
    push(x, y, o.centre_m.z() - half_h);  // base + 2 + 2s
    push(x, y, o.centre_m.z() + half_h);  // base + 3 + 2s
  }
  for (int s = 0; s < segments; ++s) {
    const unsigned b0 = base + 2 + 2 * s, t0 = b0 + 1;
    const unsigned b1 = base + 2 + 2 * ((s + 1) % segments), t1 = b1 + 1;
    mesh.triangles.insert(mesh.triangles.end(),
                          {b0, b1, t1, b0, t1, t0, base, b1, b0, base + 1, t0, t1});
    mesh.triangle_object.insert(mesh.triangle_object.end(), {index, index, index, index});
  }
}

}  // namespace

RayBackend parseRayBackend(const std::string& text, const std::string& param) {
  if (text == "embree")
    return RayBackend::Embree;
  if (text == "bullet")
    return RayBackend::Bullet;
  throw std::invalid_argument("parameter '" + param + "' = '" + text +
                              "': expected 'embree' or 'bullet'");
}

EmbreeRayMode parseEmbreeRayMode(const std::string& text, const std::string& param) {
  if (text == "single")
    return EmbreeRayMode::Single;
  if (text == "packet8")
    return EmbreeRayMode::Packet8;
  if (text == "packet16")
    return EmbreeRayMode::Packet16;
  if (text == "stream")
    return EmbreeRayMode::Stream;
  throw std::invalid_argument("parameter '" + param + "' = '" + text +
                              "': expected 'single', 'packet8', 'packet16' or 'stream'");
}

void validateEmbreeIsa(const std::string& text, const std::string& param) {
  static const char* const kIsas[] = {"native", "sse2", "sse4.2", "avx", "avx2", "avx512"};
  for (const char* isa : kIsas) {
    if (text == isa)
      return;
  }
  throw std::invalid_argument("parameter '" + param + "' = '" + text +
                              "': expected 'avx2', 'native', 'sse2', 'sse4.2', 'avx' or 'avx512'");
}

bool cpuSupportsEmbreeIsa(const std::string& isa) {
  if (isa == "native")
    return true;
#if defined(__x86_64__) || defined(__i386__)
  __builtin_cpu_init();
  if (isa == "sse2")
    return __builtin_cpu_supports("sse2");
  if (isa == "sse4.2")
    return __builtin_cpu_supports("sse4.2");
  if (isa == "avx")
    return __builtin_cpu_supports("avx");
  // Embree's AVX2 kernels also use FMA, BMI1 and BMI2; its AVX-512 ones F, CD, DQ, BW, VL.
  if (isa == "avx2") {
    return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
           __builtin_cpu_supports("bmi") && __builtin_cpu_supports("bmi2");
  }
  if (isa == "avx512") {
    return cpuSupportsEmbreeIsa("avx2") && __builtin_cpu_supports("avx512f") &&
           __builtin_cpu_supports("avx512cd") && __builtin_cpu_supports("avx512dq") &&
           __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512vl");
  }
#endif
  return false;
}

std::string objectLabel(const World& world, std::size_t index) {
  const WorldObject& o = world.objects[index];
  return "world object " + std::to_string(index) + (o.name.empty() ? "" : " '" + o.name + "'");
}

void validateWorldGeometry(const World& world) {
  for (std::size_t i = 0; i < world.objects.size(); ++i) {
    const WorldObject& o = world.objects[i];
    if (!o.centre_m.allFinite() || !std::isfinite(o.yaw_rad)) {
      throw std::invalid_argument(objectLabel(world, i) + ": centre_m or yaw_rad is not finite");
    }
    if (!o.size_m.allFinite() || (o.size_m.array() <= 0.0).any()) {
      throw std::invalid_argument(objectLabel(world, i) +
                                  ": size_m must be finite and > 0 in x, y and z");
    }
  }
}

WorldMesh buildWorldMesh(const World& world, int cylinder_segments) {
  if (cylinder_segments < 8 || cylinder_segments > 1024) {
    throw std::invalid_argument("ray caster option 'cylinder_segments' = " +
                                std::to_string(cylinder_segments) + ": must be in [8, 1024]");
  }
  WorldMesh mesh;
  for (std::size_t i = 0; i < world.objects.size(); ++i) {
    const WorldObject& o = world.objects[i];
    if (o.shape == Shape::Box) {
      addBox(o, static_cast<int>(i), mesh);
    } else {
      addCylinder(o, static_cast<int>(i), cylinder_segments, mesh);
    }
  }
  return mesh;
}

std::vector<HitShape> hitShapes(const World& world) {
  std::vector<HitShape> out(world.objects.size());
  for (std::size_t i = 0; i < world.objects.size(); ++i) {
    const WorldObject& o = world.objects[i];
    out[i].cylinder = o.shape == Shape::Cylinder;
    out[i].centre_m = o.centre_m.cast<float>();
    out[i].radius_m = 0.5f * static_cast<float>(o.size_m.x());
    out[i].half_height_m = 0.5f * static_cast<float>(o.size_m.z());
  }
  return out;
}

void RayCaster::castFan(const RayFan& fan, float min_range_m, float max_range_m, const FanHits& out,
                        RayPattern pattern) const {
  std::vector<Ray> rays(fan.count);
  for (std::size_t i = 0; i < fan.count; ++i) {
    rays[i].origin_m = fan.origin_m;
    rays[i].direction = fan.direction(i);
  }
  std::vector<RayHit> hits;
  cast(rays, min_range_m, max_range_m, hits, pattern);
  for (std::size_t i = 0; i < fan.count; ++i) {
    const RayHit& h = hits[i];
    out.range_m[i] = h.hit ? h.range_m : std::numeric_limits<float>::infinity();
    out.object[i] = h.hit ? h.object_index : RayHit::kMissIndex;
    out.abs_cos[i] = h.hit ? std::abs(h.normal.dot(rays[i].direction)) : 0.f;
  }
}

std::unique_ptr<RayCaster> makeRayCaster(const World& world, const RayCasterOptions& options) {
  validateWorldGeometry(world);
  if (options.backend == RayBackend::Bullet) {
    return std::make_unique<BulletRayCaster>(world, options);
  }
  return std::make_unique<EmbreeRayCaster>(world, options);
}

}  // namespace go2_sim_bullet
