// A plan as a polyline with arc lengths: the robot's projection on it (searched forward
// from the last one, so a path that passes the same place twice is followed in order),
// the pure-pursuit lookahead point (first point of the path ahead of the projection at
// the lookahead distance from the robot, interpolated on its segment; the goal when the
// rest of the path is nearer), points at an arc length, and the remaining length. ROS-free.
#pragma once

#include <Eigen/Core>

#include <vector>

namespace go2_control {

struct PathProjection {
  int segment = 0;             // index of the segment's first point
  double arc_m = 0.0;          // arc length of the projected point
  double cross_track_m = 0.0;  // signed: + = the robot is left of the path
  Eigen::Vector2d point = Eigen::Vector2d::Zero();
  Eigen::Vector2d tangent = Eigen::Vector2d::UnitX();
};

class PathGeometry {
 public:
  PathGeometry() = default;
  // At least one point; consecutive duplicates are dropped.
  explicit PathGeometry(const std::vector<Eigen::Vector2d>& points);

  bool empty() const { return points_.empty(); }
  const std::vector<Eigen::Vector2d>& points() const { return points_; }
  double length() const { return arc_.empty() ? 0.0 : arc_.back(); }
  const Eigen::Vector2d& goal() const { return points_.back(); }

  // Projection of `p` on the segments starting at or after `from_segment` and within
  // `window_m` of arc length beyond that segment's start (the whole path if window < 0).
  PathProjection project(const Eigen::Vector2d& p, int from_segment, double window_m) const;
  // The lookahead point for a robot at `p` projected at `proj`.
  Eigen::Vector2d lookahead(const Eigen::Vector2d& p, const PathProjection& proj,
                            double distance_m) const;
  Eigen::Vector2d pointAt(double arc_m) const;

 private:
  std::vector<Eigen::Vector2d> points_;
  std::vector<double> arc_;  // arc length at each point
};

}  // namespace go2_control
