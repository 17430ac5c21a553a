// Bullet backend of RayCaster: a private btCollisionWorld with one primitive
// (btBoxShape / btCylinderShapeZ, default margin: exact faces, edges rounded
// by 4 cm) per World object, queried with btCollisionWorld::rayTest (GJK convex
// cast) one ray at a time. The ground plane is analytic, as
// in the Embree backend. Independent of the physics library.
#pragma once

#include <go2_sim_bullet/ray_caster.h>

#include <memory>

namespace go2_sim_bullet {

class BulletRayCaster : public RayCaster {
 public:
  explicit BulletRayCaster(const World& world);
  ~BulletRayCaster() override;
  BulletRayCaster(const BulletRayCaster&) = delete;
  BulletRayCaster& operator=(const BulletRayCaster&) = delete;

  void cast(const std::vector<Ray>& rays, float min_range_m, float max_range_m,
            std::vector<RayHit>& hits) const override;
  std::string name() const override { return "bullet"; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace go2_sim_bullet
