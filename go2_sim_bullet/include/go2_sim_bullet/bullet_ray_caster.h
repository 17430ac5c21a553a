// Bullet backend of RayCaster: a private btCollisionWorld queried with
// btCollisionWorld::rayTest one ray at a time. Geometry either as one static
// btBvhTriangleMeshShape of the same triangles as the Embree backend (default,
// exact), or as one primitive per object (btBoxShape / btCylinderShapeZ with the
// default 4 cm margin, as the physics builds them; GJK ray cast, which misses
// some thin walls at close range). The ground plane is analytic, as in the
// Embree backend. Independent of the physics library.
#pragma once

#include <go2_sim_bullet/ray_caster.h>

#include <memory>

namespace go2_sim_bullet {

class BulletRayCaster : public RayCaster {
 public:
  BulletRayCaster(const World& world, const RayCasterOptions& options);
  ~BulletRayCaster() override;
  BulletRayCaster(const BulletRayCaster&) = delete;
  BulletRayCaster& operator=(const BulletRayCaster&) = delete;

  void cast(const std::vector<Ray>& rays, float min_range_m, float max_range_m,
            std::vector<RayHit>& hits, RayPattern pattern = RayPattern::Scan) const override;
  std::string name() const override;
  // btCollisionWorld::rayTest shares broadphase scratch state: one caller at a time.
  bool threadSafe() const override { return false; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace go2_sim_bullet
