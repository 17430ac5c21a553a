// Bench-only global planner over the known world (the bench scripts routes, it does not
// explore): the World's walls, boxes, cylinders, victims and distractors rasterised on a
// grid (rubble is traversable), a distance transform, A* with a clearance preference,
// then smoothing within the inflated free space and resampling. ROS-free.
#pragma once

#include <go2_sim_bullet/world.h>

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace go2_control_bench {

class GridPlanner {
 public:
  // `resolution_m` grid over the world's extent (+1 m border).
  GridPlanner(const go2_sim_bullet::World& world, double resolution_m = 0.05);

  // Distance [m] from a point to the nearest obstacle cell (approximate Euclidean).
  double clearance(const Eigen::Vector2d& p) const;
  // A path from start to goal keeping at least `inflate_m` from obstacles (lowered to the
  // clearance of the start/goal if they are tighter) and preferring `prefer_m`; empty if
  // none. Points every ~0.1 m.
  std::vector<Eigen::Vector2d> plan(const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
                                    double inflate_m = 0.32, double prefer_m = 0.7) const;

 private:
  int index(int ix, int iy) const { return iy * w_ + ix; }
  bool cellOf(const Eigen::Vector2d& p, int* ix, int* iy) const;
  Eigen::Vector2d centre(int ix, int iy) const;

  double ox_, oy_, res_;
  int w_ = 0, h_ = 0;
  std::vector<float> dist_;  // per cell, metres
};

}  // namespace go2_control_bench
