#include <go2_sim_bullet/embree_ray_caster.h>
#include <go2_sim_bullet/ray_caster_geometry.h>
#include <go2_sim_bullet/world.h>

#include <embree3/rtcore.h>
#include <pmmintrin.h>
#include <xmmintrin.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <iostream>
#include <limits>
#include <stdexcept>

namespace go2_sim_bullet {
namespace {

// Sets FTZ/DAZ for the calling thread and restores the previous MXCSR on exit,
// so casting does not change the caller's floating-point environment.
class FlushToZeroScope {
 public:
  FlushToZeroScope() : saved_(_mm_getcsr()) {
    _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
    _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
  }
  ~FlushToZeroScope() { _mm_setcsr(saved_); }
  FlushToZeroScope(const FlushToZeroScope&) = delete;
  FlushToZeroScope& operator=(const FlushToZeroScope&) = delete;

 private:
  unsigned int saved_;
};

}  // namespace

struct EmbreeRayCaster::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  EmbreeRayMode mode = EmbreeRayMode::Packet8;
  EmbreeRayMode tile_mode = EmbreeRayMode::Stream;
  std::vector<int> triangle_object;
  std::vector<HitShape> shapes;  // for exact cylinder normals
  std::string isa;               // the kernels' ISA in use ("native": Embree's pick)
  // Per triangle (primID), for castFan: unit normal (x, y, z, 0) and whether its
  // object is a cylinder (normal then computed exactly at the hit point).
  std::vector<Eigen::Vector4f> triangle_normal;
  std::vector<unsigned char> triangle_cylinder;

  ~Impl() {
    if (scene)
      rtcReleaseScene(scene);
    if (device)
      rtcReleaseDevice(device);
  }

  // Range limit of one ray: the ground plane if it is nearer than max_range_m.
  static float farLimit(const Ray& r, float min_range_m, float max_range_m, bool& ground) {
    const float g = groundRange(r);
    ground = g >= min_range_m && g <= max_range_m;
    return ground ? g : max_range_m;
  }

  // One ray of the single-ray and stream paths, limited to [min_r, far limit].
  static void initRayHit(const Ray& r, float min_r, float max_r, unsigned id, RTCRayHit& h,
                         bool& ground) {
    h.ray.org_x = r.origin_m.x();
    h.ray.org_y = r.origin_m.y();
    h.ray.org_z = r.origin_m.z();
    h.ray.dir_x = r.direction.x();
    h.ray.dir_y = r.direction.y();
    h.ray.dir_z = r.direction.z();
    h.ray.tnear = min_r;
    h.ray.tfar = farLimit(r, min_r, max_r, ground);
    h.ray.time = 0.f;
    h.ray.mask = 0xFFFFFFFFu;
    h.ray.id = id;
    h.ray.flags = 0;
    h.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    h.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  }

  void finish(const Ray& r, float tfar, unsigned geom_id, unsigned prim_id, float ng_x, float ng_y,
              float ng_z, bool ground, RayHit& out) const {
    if (geom_id != RTC_INVALID_GEOMETRY_ID) {
      out.hit = true;
      out.range_m = tfar;
      out.object_index = triangle_object[prim_id];
      const HitShape& shape = shapes[static_cast<std::size_t>(out.object_index)];
      Eigen::Vector3f n = shape.cylinder ? cylinderNormal(shape, r.origin_m + tfar * r.direction)
                                         : Eigen::Vector3f(ng_x, ng_y, ng_z).normalized();
      out.normal = n.dot(r.direction) > 0.f ? Eigen::Vector3f(-n) : n;
    } else if (ground) {
      out.hit = true;
      out.range_m = tfar;
      out.object_index = RayHit::kGroundIndex;
      out.normal = Eigen::Vector3f::UnitZ();
    } else {
      out = RayHit();
    }
  }

  void castSingle(const std::vector<Ray>& rays, float min_r, float max_r,
                  std::vector<RayHit>& hits) const {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    for (std::size_t i = 0; i < rays.size(); ++i) {
      const Ray& r = rays[i];
      bool ground = false;
      RTCRayHit rh;
      initRayHit(r, min_r, max_r, 0, rh, ground);
      rtcIntersect1(scene, &ctx, &rh);
      finish(r, rh.ray.tfar, rh.hit.geomID, rh.hit.primID, rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z,
             ground, hits[i]);
    }
  }

  template <int N, typename RayHitN>
  void castPackets(const std::vector<Ray>& rays, float min_r, float max_r,
                   std::vector<RayHit>& hits,
                   void (*intersect)(const int*, RTCScene, RTCIntersectContext*, RayHitN*)) const {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    RayHitN rh;
    alignas(64) int valid[N];
    bool ground[N];
    for (std::size_t start = 0; start < rays.size(); start += N) {
      const std::size_t count = std::min<std::size_t>(N, rays.size() - start);
      for (int k = 0; k < N; ++k) {
        // Unused lanes of the last packet repeat its first ray, masked off: with them
        // uninitialised, Embree's 16-wide packets on an AVX2 CPU (no native 16 lanes)
        // aborted ("all(valid, ray.valid())"); the AVX-512 path had not.
        const bool used = static_cast<std::size_t>(k) < count;
        const Ray& r = rays[start + (used ? static_cast<std::size_t>(k) : 0)];
        valid[k] = used ? -1 : 0;
        rh.ray.org_x[k] = r.origin_m.x();
        rh.ray.org_y[k] = r.origin_m.y();
        rh.ray.org_z[k] = r.origin_m.z();
        rh.ray.dir_x[k] = r.direction.x();
        rh.ray.dir_y[k] = r.direction.y();
        rh.ray.dir_z[k] = r.direction.z();
        rh.ray.tnear[k] = min_r;
        rh.ray.tfar[k] = farLimit(r, min_r, max_r, ground[k]);
        rh.ray.time[k] = 0.f;
        rh.ray.mask[k] = 0xFFFFFFFFu;
        rh.ray.id[k] = static_cast<unsigned>(k);
        rh.ray.flags[k] = 0;
        rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
        rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
      }
      intersect(valid, scene, &ctx, &rh);
      for (std::size_t k = 0; k < count; ++k) {
        finish(rays[start + k], rh.ray.tfar[k], rh.hit.geomID[k], rh.hit.primID[k], rh.hit.Ng_x[k],
               rh.hit.Ng_y[k], rh.hit.Ng_z[k], ground[k], hits[start + k]);
      }
    }
  }

  template <int N, typename RayHitN>
  void castFanPackets(const RayFan& fan, float min_r, float max_r, const FanHits& out,
                      void (*intersect)(const int*, RTCScene, RTCIntersectContext*,
                                        RayHitN*)) const {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    alignas(64) RayHitN rh;
    alignas(64) int valid[N];
    alignas(64) int ground[N];  // -1: the ground plane is within range
    const float ox = fan.origin_m.x(), oy = fan.origin_m.y(), oz = fan.origin_m.z();
    const float inf = std::numeric_limits<float>::infinity();
    const bool origin_below = oz < 0.f;
    for (int k = 0; k < N; ++k) {  // constant over the fan; Embree does not write them
      rh.ray.org_x[k] = ox;
      rh.ray.org_y[k] = oy;
      rh.ray.org_z[k] = oz;
      rh.ray.tnear[k] = min_r;
      rh.ray.time[k] = 0.f;
      rh.ray.mask[k] = 0xFFFFFFFFu;
      rh.ray.id[k] = static_cast<unsigned>(k);
      rh.ray.flags[k] = 0;
    }
    const Eigen::Matrix3f& rot = fan.rotation;
    const float r00 = rot(0, 0), r01 = rot(0, 1), r02 = rot(0, 2), r10 = rot(1, 0), r11 = rot(1, 1),
                r12 = rot(1, 2), r20 = rot(2, 0), r21 = rot(2, 1), r22 = rot(2, 2);
    const float* const dx = fan.dir_x;
    const float* const dy = fan.dir_y;
    const float* const dz = fan.dir_z;
    const int* const tri_object = triangle_object.data();
    const Eigen::Vector4f* const tri_normal = triangle_normal.data();
    const unsigned char* const tri_cyl = triangle_cylinder.data();
    for (std::size_t start = 0; start < fan.count; start += N) {
      const int count = static_cast<int>(std::min<std::size_t>(N, fan.count - start));
      // Rotate into the packet (the same formula as RayFan::direction); unused
      // lanes of the last packet repeat ray 0 of the packet and are masked off.
      if (count == N) {
        const float* __restrict const x = dx + start;
        const float* __restrict const y = dy + start;
        const float* __restrict const z = dz + start;
        float* __restrict const px = rh.ray.dir_x;
        float* __restrict const py = rh.ray.dir_y;
        float* __restrict const pz = rh.ray.dir_z;
        for (int k = 0; k < N; ++k) {
          px[k] = r00 * x[k] + r01 * y[k] + r02 * z[k];
          py[k] = r10 * x[k] + r11 * y[k] + r12 * z[k];
          pz[k] = r20 * x[k] + r21 * y[k] + r22 * z[k];
          valid[k] = -1;
        }
      } else {
        for (int k = 0; k < N; ++k) {
          const Eigen::Vector3f d =
              fan.direction(start + static_cast<std::size_t>(k < count ? k : 0));
          rh.ray.dir_x[k] = d.x();
          rh.ray.dir_y[k] = d.y();
          rh.ray.dir_z[k] = d.z();
          valid[k] = k < count ? -1 : 0;
        }
      }
      for (int k = 0; k < N; ++k) {
        rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
        rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
      }
      for (int k = 0; k < N; ++k) {
        // groundRange(), inlined and branch-free (vectorises): the divisor is
        // clamped only where the ray does not go down and the result is unused.
        const float z = rh.ray.dir_z[k];
        const float g = z < -1e-9f && !origin_below ? -oz / std::min(z, -1e-9f) : inf;
        const bool on_ground = g >= min_r && g <= max_r;
        ground[k] = on_ground ? -1 : 0;
        rh.ray.tfar[k] = on_ground ? g : max_r;
      }
      intersect(valid, scene, &ctx, &rh);
      for (int k = 0; k < count; ++k) {
        const std::size_t i = start + static_cast<std::size_t>(k);
        const float t = rh.ray.tfar[k];
        if (rh.hit.geomID[k] != RTC_INVALID_GEOMETRY_ID) {
          const unsigned prim = rh.hit.primID[k];
          const int object = tri_object[prim];
          const Eigen::Vector3f d(rh.ray.dir_x[k], rh.ray.dir_y[k], rh.ray.dir_z[k]);
          float c;
          if (tri_cyl[prim]) {
            c = cylinderNormal(shapes[static_cast<std::size_t>(object)], fan.origin_m + t * d)
                    .dot(d);
          } else {
            c = tri_normal[prim].head<3>().dot(d);
          }
          out.range_m[i] = t;
          out.object[i] = object;
          out.abs_cos[i] = std::abs(c);
        } else if (ground[k]) {
          out.range_m[i] = t;
          out.object[i] = RayHit::kGroundIndex;
          out.abs_cos[i] = std::abs(rh.ray.dir_z[k]);
        } else {
          out.range_m[i] = inf;
          out.object[i] = RayHit::kMissIndex;
          out.abs_cos[i] = 0.f;
        }
      }
    }
  }

  void castStream(const std::vector<Ray>& rays, float min_r, float max_r,
                  std::vector<RayHit>& hits) const {
    constexpr std::size_t kChunk = 64;
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    RTCRayHit rh[kChunk];
    bool ground[kChunk];
    for (std::size_t start = 0; start < rays.size(); start += kChunk) {
      const std::size_t count = std::min(kChunk, rays.size() - start);
      for (std::size_t k = 0; k < count; ++k) {
        initRayHit(rays[start + k], min_r, max_r, static_cast<unsigned>(k), rh[k], ground[k]);
      }
      rtcIntersect1M(scene, &ctx, rh, static_cast<unsigned>(count), sizeof(RTCRayHit));
      for (std::size_t k = 0; k < count; ++k) {
        finish(rays[start + k], rh[k].ray.tfar, rh[k].hit.geomID, rh[k].hit.primID, rh[k].hit.Ng_x,
               rh[k].hit.Ng_y, rh[k].hit.Ng_z, ground[k], hits[start + k]);
      }
    }
  }
};

EmbreeRayCaster::EmbreeRayCaster(const World& world, const RayCasterOptions& options)
    : impl_(std::make_unique<Impl>()) {
  validateWorldGeometry(world);
  if (options.embree_threads < 1 || options.embree_threads > 64) {
    throw std::invalid_argument("ray caster option 'embree_threads' = " +
                                std::to_string(options.embree_threads) + ": must be in [1, 64]");
  }
  impl_->mode = options.embree_mode;
  impl_->tile_mode = options.embree_tile_mode;
  impl_->shapes = hitShapes(world);

  const WorldMesh mesh = buildWorldMesh(world, options.cylinder_segments);
  impl_->triangle_object = mesh.triangle_object;
  const std::size_t n_tri = mesh.triangle_object.size();
  impl_->triangle_normal.resize(n_tri, Eigen::Vector4f::Zero());
  impl_->triangle_cylinder.resize(n_tri, 0);
  for (std::size_t i = 0; i < n_tri; ++i) {
    Eigen::Vector3d v[3];
    for (int j = 0; j < 3; ++j) {
      const std::size_t vi = mesh.triangles[3 * i + static_cast<std::size_t>(j)];
      v[j] = Eigen::Vector3d(mesh.vertices[3 * vi], mesh.vertices[3 * vi + 1],
                             mesh.vertices[3 * vi + 2]);
    }
    const Eigen::Vector3d n = (v[1] - v[0]).cross(v[2] - v[0]);
    if (n.norm() > 0.0)
      impl_->triangle_normal[i].head<3>() = n.normalized().cast<float>();
    impl_->triangle_cylinder[i] =
        impl_->shapes[static_cast<std::size_t>(mesh.triangle_object[i])].cylinder ? 1 : 0;
  }

  validateEmbreeIsa(options.embree_isa, "embree_isa");
  impl_->isa = options.embree_isa;
  if (!cpuSupportsEmbreeIsa(impl_->isa)) {
    std::cerr << "go2_sim_bullet: this CPU cannot run Embree's '" << impl_->isa
              << "' kernels (parameter 'embree_isa'); using Embree's own pick: ray hits, and so "
                 "missions, can differ from those of a machine that runs '"
              << impl_->isa << "'\n";
    impl_->isa = "native";
  }
  std::string config =
      "threads=" + std::to_string(options.embree_threads) + ",set_affinity=0,verbose=0";
  if (impl_->isa != "native")
    config += ",isa=" + impl_->isa;
  impl_->device = rtcNewDevice(config.c_str());
  if (!impl_->device) {
    throw std::runtime_error("Embree: rtcNewDevice('" + config + "') failed (error " +
                             std::to_string(rtcGetDeviceError(nullptr)) + ")");
  }
  impl_->scene = rtcNewScene(impl_->device);
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_HIGH);
  rtcSetSceneFlags(impl_->scene,
                   options.embree_robust ? RTC_SCENE_FLAG_ROBUST : RTC_SCENE_FLAG_NONE);
  if (!mesh.triangle_object.empty()) {
    RTCGeometry geom = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
    rtcSetGeometryBuildQuality(geom, RTC_BUILD_QUALITY_HIGH);
    const std::size_t nv = mesh.vertices.size() / 3, nt = mesh.triangles.size() / 3;
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
        geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), nv + 1));
    std::copy(mesh.vertices.begin(), mesh.vertices.end(), v);  // +1: Embree reads 16 bytes
    auto* t = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
        geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), nt));
    std::copy(mesh.triangles.begin(), mesh.triangles.end(), t);
    rtcCommitGeometry(geom);
    rtcAttachGeometry(impl_->scene, geom);
    rtcReleaseGeometry(geom);
  }
  rtcCommitScene(impl_->scene);
  const RTCError err = rtcGetDeviceError(impl_->device);
  if (err != RTC_ERROR_NONE) {
    throw std::runtime_error("Embree: scene build failed (error " + std::to_string(err) + ")");
  }
}

EmbreeRayCaster::~EmbreeRayCaster() = default;

std::size_t EmbreeRayCaster::triangleCount() const {
  return impl_->triangle_object.size();
}

std::string EmbreeRayCaster::name() const {
  auto label = [](EmbreeRayMode m) -> std::string {
    switch (m) {
      case EmbreeRayMode::Single:
        return "single";
      case EmbreeRayMode::Packet8:
        return "packet8";
      case EmbreeRayMode::Packet16:
        return "packet16";
      case EmbreeRayMode::Stream:
        return "stream";
    }
    return "?";
  };
  return "embree/" + label(impl_->mode) + "+tiles:" + label(impl_->tile_mode) +
         "/isa:" + impl_->isa;
}

const std::string& EmbreeRayCaster::isa() const {
  return impl_->isa;
}

void EmbreeRayCaster::cast(const std::vector<Ray>& rays, float min_range_m, float max_range_m,
                           std::vector<RayHit>& hits, RayPattern pattern) const {
  hits.resize(rays.size());
  FlushToZeroScope ftz;
  switch (pattern == RayPattern::Tiles ? impl_->tile_mode : impl_->mode) {
    case EmbreeRayMode::Single:
      impl_->castSingle(rays, min_range_m, max_range_m, hits);
      break;
    case EmbreeRayMode::Packet8:
      impl_->castPackets<8, RTCRayHit8>(rays, min_range_m, max_range_m, hits, &rtcIntersect8);
      break;
    case EmbreeRayMode::Packet16:
      impl_->castPackets<16, RTCRayHit16>(rays, min_range_m, max_range_m, hits, &rtcIntersect16);
      break;
    case EmbreeRayMode::Stream:
      impl_->castStream(rays, min_range_m, max_range_m, hits);
      break;
  }
}

void EmbreeRayCaster::castFan(const RayFan& fan, float min_range_m, float max_range_m,
                              const FanHits& out, RayPattern pattern) const {
  FlushToZeroScope ftz;
  switch (pattern == RayPattern::Tiles ? impl_->tile_mode : impl_->mode) {
    case EmbreeRayMode::Packet8:
      impl_->castFanPackets<8, RTCRayHit8>(fan, min_range_m, max_range_m, out, &rtcIntersect8);
      break;
    case EmbreeRayMode::Packet16:
      impl_->castFanPackets<16, RTCRayHit16>(fan, min_range_m, max_range_m, out, &rtcIntersect16);
      break;
    case EmbreeRayMode::Single:
    case EmbreeRayMode::Stream:
      RayCaster::castFan(fan, min_range_m, max_range_m, out, pattern);
      break;
  }
}

}  // namespace go2_sim_bullet
