#include <go2_sim_bullet/bullet_ray_caster.h>
#include <go2_sim_bullet/ray_caster_geometry.h>
#include <go2_sim_bullet/world.h>

#include <BulletCollision/NarrowPhaseCollision/btRaycastCallback.h>
#include <btBulletCollisionCommon.h>

#include <memory>
#include <vector>

namespace go2_sim_bullet {
namespace {

// Closest hit that also remembers the triangle index (mesh mode).
struct ClosestWithTriangle : btCollisionWorld::ClosestRayResultCallback {
  ClosestWithTriangle(const btVector3& from, const btVector3& to)
      : ClosestRayResultCallback(from, to) {}
  btScalar addSingleResult(btCollisionWorld::LocalRayResult& r, bool normal_in_world) override {
    triangle = r.m_localShapeInfo ? r.m_localShapeInfo->m_triangleIndex : -1;
    return ClosestRayResultCallback::addSingleResult(r, normal_in_world);
  }
  int triangle = -1;
};

}  // namespace

struct BulletRayCaster::Impl {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  std::unique_ptr<btCollisionWorld> world;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btCollisionObject>> objects;
  std::vector<HitShape> hit_shapes;
  bool mesh_mode = true;
  WorldMesh mesh;  // must outlive the btTriangleIndexVertexArray that points into it
  std::unique_ptr<btTriangleIndexVertexArray> mesh_arrays;

  ~Impl() {
    for (auto& o : objects)
      world->removeCollisionObject(o.get());
  }

  void add(std::unique_ptr<btCollisionShape> shape, const btTransform& tf, int user_index) {
    auto object = std::make_unique<btCollisionObject>();
    object->setWorldTransform(tf);
    object->setCollisionShape(shape.get());
    object->setUserIndex(user_index);
    world->addCollisionObject(object.get());
    shapes.push_back(std::move(shape));
    objects.push_back(std::move(object));
  }
};

BulletRayCaster::BulletRayCaster(const World& world, const RayCasterOptions& options)
    : impl_(std::make_unique<Impl>()) {
  validateWorldGeometry(world);
  impl_->world =
      std::make_unique<btCollisionWorld>(&impl_->dispatcher, &impl_->broadphase, &impl_->config);
  impl_->hit_shapes = hitShapes(world);
  impl_->mesh_mode = options.bullet_triangle_mesh;
  if (impl_->mesh_mode) {
    impl_->mesh = buildWorldMesh(world, options.cylinder_segments);
    WorldMesh& m = impl_->mesh;
    if (!m.triangle_object.empty()) {
      impl_->mesh_arrays = std::make_unique<btTriangleIndexVertexArray>(
          static_cast<int>(m.triangle_object.size()), reinterpret_cast<int*>(m.triangles.data()),
          static_cast<int>(3 * sizeof(unsigned)), static_cast<int>(m.vertices.size() / 3),
          m.vertices.data(), static_cast<int>(3 * sizeof(float)));
      auto shape = std::make_unique<btBvhTriangleMeshShape>(impl_->mesh_arrays.get(), true);
      btTransform tf;
      tf.setIdentity();
      impl_->add(std::move(shape), tf, -1);
    }
  } else {
    for (std::size_t i = 0; i < world.objects.size(); ++i) {
      const WorldObject& o = world.objects[i];
      std::unique_ptr<btCollisionShape> shape;
      if (o.shape == Shape::Box) {
        shape = std::make_unique<btBoxShape>(
            btVector3(0.5 * o.size_m.x(), 0.5 * o.size_m.y(), 0.5 * o.size_m.z()));
      } else {
        const double r = 0.5 * o.size_m.x();
        shape = std::make_unique<btCylinderShapeZ>(btVector3(r, r, 0.5 * o.size_m.z()));
      }
      // Default margin (0.04 m) kept: Bullet keeps the outer size, so faces are
      // exact, only edges are rounded. With margin 0 the GJK ray cast misses.
      btTransform tf;
      tf.setIdentity();
      tf.setOrigin(btVector3(o.centre_m.x(), o.centre_m.y(), o.centre_m.z()));
      tf.setRotation(btQuaternion(btVector3(0, 0, 1), o.yaw_rad));
      impl_->add(std::move(shape), tf, static_cast<int>(i));
    }
  }
  impl_->world->updateAabbs();
}

BulletRayCaster::~BulletRayCaster() = default;

std::string BulletRayCaster::name() const {
  return impl_->mesh_mode ? "bullet/mesh" : "bullet/primitives";
}

void BulletRayCaster::cast(const std::vector<Ray>& rays, float min_range_m, float max_range_m,
                           std::vector<RayHit>& hits, RayPattern /*pattern*/) const {
  hits.resize(rays.size());
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const Ray& r = rays[i];
    RayHit& out = hits[i];
    out = RayHit();
    const float g = groundRange(r);
    const bool ground = g >= min_range_m && g <= max_range_m;
    const float far = ground ? g : max_range_m;
    const Eigen::Vector3f a = r.origin_m + min_range_m * r.direction;
    const Eigen::Vector3f b = r.origin_m + far * r.direction;
    const btVector3 from(a.x(), a.y(), a.z()), to(b.x(), b.y(), b.z());
    ClosestWithTriangle cb(from, to);
    // GJK is exact on primitive faces; the default sub-simplex cast is off by up to 1 cm.
    cb.m_flags = btTriangleRaycastCallback::kF_UseGjkConvexCastRaytest;
    impl_->world->rayTest(from, to, cb);
    if (cb.hasHit()) {
      out.hit = true;
      out.range_m = min_range_m + cb.m_closestHitFraction * (far - min_range_m);
      out.object_index = impl_->mesh_mode
                             ? impl_->mesh.triangle_object[static_cast<std::size_t>(cb.triangle)]
                             : cb.m_collisionObject->getUserIndex();
      Eigen::Vector3f n(cb.m_hitNormalWorld.x(), cb.m_hitNormalWorld.y(), cb.m_hitNormalWorld.z());
      const HitShape& shape = impl_->hit_shapes[static_cast<std::size_t>(out.object_index)];
      if (shape.cylinder) {
        n = cylinderNormal(shape, r.origin_m + out.range_m * r.direction);
      }
      n.normalize();
      out.normal = n.dot(r.direction) > 0.f ? Eigen::Vector3f(-n) : n;
    } else if (ground) {
      out.hit = true;
      out.range_m = g;
      out.object_index = RayHit::kGroundIndex;
      out.normal = Eigen::Vector3f::UnitZ();
    }
  }
}

}  // namespace go2_sim_bullet
