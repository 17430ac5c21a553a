#include <go2_sim_bullet/bullet_ray_caster.h>
#include <go2_sim_bullet/embree_ray_caster.h>
#include <go2_sim_bullet/ray_caster.h>
#include <go2_sim_bullet/ray_caster_geometry.h>
#include <go2_sim_bullet/world.h>

#include <cmath>
#include <stdexcept>

namespace go2_sim_bullet {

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

std::unique_ptr<RayCaster> makeRayCaster(const World& world, const RayCasterOptions& options) {
  validateWorldGeometry(world);
  if (options.backend == RayBackend::Bullet) {
    return std::make_unique<BulletRayCaster>(world);
  }
  return std::make_unique<EmbreeRayCaster>(world, options);
}

}  // namespace go2_sim_bullet
