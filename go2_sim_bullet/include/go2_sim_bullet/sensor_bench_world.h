// A deterministic S2-like building for the sensor benchmark and tests until the
// scenario loader provides the real S2 world: ~40 x 30 m, outer and interior
// walls with doors (a corridor with rooms on both sides), ~300 boxes and
// cylinders, rubble patches, a few victims and distractors. ROS-free.
#pragma once

#include <go2_sim_bullet/world.h>

#include <Eigen/Geometry>

#include <cstdint>
#include <vector>

namespace go2_sim_bullet {

World makeS2LikeWorld(std::uint32_t seed = 7);

// `count` sensor poses (x forward, z up, random heading) at height `height_m`,
// uniformly inside the world's extent and at least `clearance_m` from the
// footprint of every object (a sensor never starts inside geometry);
// deterministic for a seed. Fewer poses if the world is too full.
std::vector<Eigen::Isometry3d> freeSensorPoses(const World& world, int count, double height_m,
                                               double clearance_m = 0.3, std::uint32_t seed = 11);

}  // namespace go2_sim_bullet
