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

// `count` base poses (x forward, z up) along the corridor and through the
// rooms of makeS2LikeWorld, at height `height_m`, at least 0.3 m clear of every
// object's bounding circle (a sensor never starts inside geometry), deterministic.
std::vector<Eigen::Isometry3d> s2LikeSensorPoses(const World& world, int count, double height_m);

}  // namespace go2_sim_bullet
