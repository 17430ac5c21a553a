// Ray casting against a World (boxes, cylinders and the implicit ground plane
// z = 0). One interface, two backends (Embree, Bullet) so the lidar and the
// camera do not care which one is used. ROS-free.
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace go2_sim_bullet {

struct World;

// One ray: origin and unit direction, both in the map frame.
struct Ray {
  Eigen::Vector3f origin_m = Eigen::Vector3f::Zero();
  Eigen::Vector3f direction = Eigen::Vector3f::UnitX();  // unit length
};

// Result of one ray. `object_index` indexes World::objects; kGroundIndex is the
// ground plane; kMissIndex (with hit == false) means nothing within the range.
struct RayHit {
  static constexpr int kMissIndex = -1;
  static constexpr int kGroundIndex = -2;

  bool hit = false;
  float range_m = std::numeric_limits<float>::infinity();  // along the ray; +inf on a miss
  Eigen::Vector3f normal = Eigen::Vector3f::Zero();  // unit, facing the ray origin; 0 on a miss
  int object_index = kMissIndex;
};

// How a batch of rays is ordered, so a backend can pick its fastest traversal:
// Scan = lidar fans in column order; Tiles = camera pixels in 8 x 8 tiles.
enum class RayPattern { Scan, Tiles };

// A fan of rays from one origin (a camera or lidar centre): ray i has the unit
// direction rotation * (dir_x[i], dir_y[i], dir_z[i]) in the map frame (the arrays
// are in the sensor frame, structure-of-arrays), `count` rays. direction(i) is the
// one formula every backend uses, so they all see bit-identical rays.
struct RayFan {
  Eigen::Vector3f origin_m = Eigen::Vector3f::Zero();
  Eigen::Matrix3f rotation = Eigen::Matrix3f::Identity();  // sensor -> map
  const float* dir_x = nullptr;
  const float* dir_y = nullptr;
  const float* dir_z = nullptr;
  std::size_t count = 0;

  Eigen::Vector3f direction(std::size_t i) const {
    const Eigen::Matrix3f& r = rotation;
    const float x = dir_x[i], y = dir_y[i], z = dir_z[i];
    return Eigen::Vector3f(r(0, 0) * x + r(0, 1) * y + r(0, 2) * z,
                           r(1, 0) * x + r(1, 1) * y + r(1, 2) * z,
                           r(2, 0) * x + r(2, 1) * y + r(2, 2) * z);
  }
};

// Compact per-ray results of RayCaster::castFan, written into caller arrays of
// fan.count entries: range along the ray (+inf on a miss), object index (as
// RayHit::object_index) and |cos(incidence)| = |normal . direction| (0 on a miss).
struct FanHits {
  float* range_m = nullptr;
  std::int32_t* object = nullptr;
  float* abs_cos = nullptr;
};

class RayCaster {
 public:
  virtual ~RayCaster() = default;

  // Casts every ray; hits[i] is the closest surface of rays[i] with range in
  // [min_range_m, max_range_m]. Deterministic: the same rays give the same hits.
  // If threadSafe(), several threads may cast into their own `hits` concurrently.
  virtual void cast(const std::vector<Ray>& rays, float min_range_m, float max_range_m,
                    std::vector<RayHit>& hits, RayPattern pattern = RayPattern::Scan) const = 0;

  // The same hits as cast() for a fan (within float rounding: the |cos| may come from
  // a precomputed unit normal), in compact form, without per-ray RayHit structs. The
  // default converts through cast(); Embree overrides it with SIMD packets.
  virtual void castFan(const RayFan& fan, float min_range_m, float max_range_m, const FanHits& out,
                       RayPattern pattern = RayPattern::Tiles) const;

  virtual bool threadSafe() const = 0;

  // Human-readable backend name, e.g. "embree/packet8" or "bullet".
  virtual std::string name() const = 0;
};

enum class RayBackend { Embree, Bullet };

// How the Embree backend traverses: one ray at a time, 8- or 16-wide packets
// (COHERENT context), or rtcIntersect1M streams.
enum class EmbreeRayMode { Single, Packet8, Packet16, Stream };

struct RayCasterOptions {
  RayBackend backend = RayBackend::Embree;
  EmbreeRayMode embree_mode = EmbreeRayMode::Packet8;       // for RayPattern::Scan
  EmbreeRayMode embree_tile_mode = EmbreeRayMode::Packet8;  // for RayPattern::Tiles
  int cylinder_segments = 32;  // tessellation of cylinders in triangle meshes
  // Bullet: true = one static btBvhTriangleMeshShape of the same mesh as Embree
  // (exact triangle ray tests); false = one btBoxShape / btCylinderShapeZ per object
  // (the physics' shapes; GJK ray cast, misses about 0.4% of beams on S2).
  bool bullet_triangle_mesh = true;
  int embree_threads = 1;  // threads Embree may use for BVH builds
  // RTC_SCENE_FLAG_ROBUST (watertight traversal, no fast approximations at edges).
  bool embree_robust = false;
  // Instruction set of Embree's kernels: "avx2" (default), "sse2", "sse4.2", "avx",
  // "avx512" or "native" (Embree's own pick, the best the CPU has). Kernels of different
  // ISAs round some hits differently, and a closed-loop mission turns one different hit
  // into another mission, so the default is pinned: CPUs with AVX2 run the same kernels
  // (measured: two AMD EPYCs, with and without AVX-512, give the same missions; Intel
  // against AMD not checked). A CPU without the requested ISA falls back to
  // "native" (EmbreeRayCaster::isa() says so, with a warning on stderr).
  std::string embree_isa = "avx2";
};

// Parses "embree" / "bullet" (throws std::invalid_argument naming `param`).
RayBackend parseRayBackend(const std::string& text, const std::string& param);
// Parses "single" / "packet8" / "packet16" / "stream".
EmbreeRayMode parseEmbreeRayMode(const std::string& text, const std::string& param);
// Checks an `embree_isa` value (throws std::invalid_argument naming `param`).
void validateEmbreeIsa(const std::string& text, const std::string& param);
// Whether this CPU can run Embree's kernels of `isa` ("native": always).
bool cpuSupportsEmbreeIsa(const std::string& isa);

// Builds the backend selected in `options` over `world` (copied geometry; the
// World may be destroyed afterwards). Throws std::invalid_argument on bad options
// or bad geometry (non-finite or non-positive sizes), naming the object.
std::unique_ptr<RayCaster> makeRayCaster(const World& world,
                                         const RayCasterOptions& options = RayCasterOptions());

// Range to the ground plane z = 0 along a ray, or +inf if the ray does not go
// down (shared by both backends so they agree exactly on the ground).
inline float groundRange(const Ray& ray) {
  if (ray.direction.z() >= -1e-9f || ray.origin_m.z() < 0.f) {
    return std::numeric_limits<float>::infinity();
  }
  return -ray.origin_m.z() / ray.direction.z();
}

}  // namespace go2_sim_bullet
