// Embree 3 backend of RayCaster: every box and cylinder of the World as one
// static triangle mesh (cylinders tessellated), ground plane analytic. Queries
// use single rays, 8/16-wide COHERENT packets or 1M streams; flush-to-zero and
// denormals-are-zero are set for the duration of a cast and restored after.
#pragma once

#include <go2_sim_bullet/ray_caster.h>

#include <memory>

namespace go2_sim_bullet {

class EmbreeRayCaster : public RayCaster {
 public:
  EmbreeRayCaster(const World& world, const RayCasterOptions& options);
  ~EmbreeRayCaster() override;
  EmbreeRayCaster(const EmbreeRayCaster&) = delete;
  EmbreeRayCaster& operator=(const EmbreeRayCaster&) = delete;

  void cast(const std::vector<Ray>& rays, float min_range_m, float max_range_m,
            std::vector<RayHit>& hits, RayPattern pattern = RayPattern::Scan) const override;
  // Packet8/Packet16 modes: COHERENT packets filled straight from the fan's arrays
  // (origin and constant fields set once), |cos| from a per-triangle unit-normal
  // table (exact radial/cap normals on cylinders). Single/Stream: via cast().
  void castFan(const RayFan& fan, float min_range_m, float max_range_m, const FanHits& out,
               RayPattern pattern = RayPattern::Tiles) const override;
  std::string name() const override;
  bool threadSafe() const override { return true; }  // rtcIntersect* on a committed scene

  std::size_t triangleCount() const;
  // The ISA of the kernels in use: options.embree_isa, or "native" after a fallback.
  const std::string& isa() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace go2_sim_bullet
