// Seeded free sensor poses in a World (e.g. the real S2 from the scenario loader) for
// the sensor benchmark, the sensor gtests and go2_mapping's S2 recording. ROS-free.
#pragma once

#include <go2_sim_bullet/world.h>

#include <Eigen/Geometry>

#include <cstdint>
#include <vector>

namespace go2_sim_bullet {

// `count` sensor poses (x forward, z up, random heading) at height `height_m`,
// uniformly inside the world's extent and at least `clearance_m` from the
// footprint of every object (a sensor never starts inside geometry);
// deterministic for a seed. Fewer poses if the world is too full.
std::vector<Eigen::Isometry3d> freeSensorPoses(const World& world, int count, double height_m,
                                               double clearance_m = 0.3, std::uint32_t seed = 11);

}  // namespace go2_sim_bullet
