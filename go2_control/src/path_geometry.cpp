#include "go2_control/path_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace go2_control {

PathGeometry::PathGeometry(const std::vector<Eigen::Vector2d>& points) {
  for (const Eigen::Vector2d& p : points) {
    if (points_.empty() || (p - points_.back()).norm() > 1e-6) {
      arc_.push_back(points_.empty() ? 0.0 : arc_.back() + (p - points_.back()).norm());
      points_.push_back(p);
    }
  }
}

PathProjection PathGeometry::project(const Eigen::Vector2d& p, int from_segment,
                                     double window_m) const {
  PathProjection best;
  if (points_.size() == 1) {
    best.point = points_[0];
    return best;
  }
  const int n_seg = static_cast<int>(points_.size()) - 1;
  from_segment = std::clamp(from_segment, 0, n_seg - 1);
  const double arc_limit =
      window_m < 0.0 ? std::numeric_limits<double>::infinity() : arc_[from_segment] + window_m;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (int i = from_segment; i < n_seg && arc_[i] <= arc_limit; ++i) {
    const Eigen::Vector2d a = points_[i], ab = points_[i + 1] - a;
    const double len2 = ab.squaredNorm();
    const double u = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
    const Eigen::Vector2d q = a + u * ab;
    const double d2 = (p - q).squaredNorm();
    if (d2 < best_d2 - 1e-12) {
      best_d2 = d2;
      best.segment = i;
      best.arc_m = arc_[i] + u * std::sqrt(len2);
      best.point = q;
      best.tangent = ab / std::sqrt(len2);
      const Eigen::Vector2d r = p - q;
      best.cross_track_m = best.tangent.x() * r.y() - best.tangent.y() * r.x() >= 0.0
                               ? std::sqrt(d2)
                               : -std::sqrt(d2);
    }
  }
  return best;
}

Eigen::Vector2d PathGeometry::lookahead(const Eigen::Vector2d& p, const PathProjection& proj,
                                        double distance_m) const {
  if (points_.size() == 1) {
    return points_[0];
  }
  // First intersection of the circle (p, distance) with the path ahead of the projection.
  const double r2 = distance_m * distance_m;
  for (int i = proj.segment; i + 1 < static_cast<int>(points_.size()); ++i) {
    const Eigen::Vector2d a = i == proj.segment ? proj.point : points_[i];
    const Eigen::Vector2d b = points_[i + 1];
    if ((b - p).squaredNorm() < r2) {
      continue;  // the whole segment end is inside the circle
    }
    // Solve |a + u (b - a) - p|^2 = r^2 for the largest u in [0, 1].
    const Eigen::Vector2d d = b - a, f = a - p;
    const double A = d.squaredNorm(), B = 2.0 * f.dot(d), C = f.squaredNorm() - r2;
    if (A < 1e-18) {
      // The projection is the segment's end (the robot off the path beyond a corner, both
      // legs equally near): nothing of this segment is left; 0 / 0 made the point NaN, and
      // the NaN turn rate stuck in the rate limiter for the rest of the mission (S2 nf
      // spawn 1 after a back-off, 2026-12-24).
      continue;
    }
    const double disc = std::max(0.0, B * B - 4.0 * A * C);
    const double u = std::clamp((-B + std::sqrt(disc)) / (2.0 * A), 0.0, 1.0);
    return a + u * d;
  }
  return points_.back();
}

Eigen::Vector2d PathGeometry::pointAt(double arc_m) const {
  if (arc_m <= 0.0 || points_.size() == 1) {
    return points_.front();
  }
  if (arc_m >= arc_.back()) {
    return points_.back();
  }
  const int i =
      static_cast<int>(std::upper_bound(arc_.begin(), arc_.end(), arc_m) - arc_.begin()) - 1;
  const double u = (arc_m - arc_[i]) / (arc_[i + 1] - arc_[i]);
  return points_[i] + u * (points_[i + 1] - points_[i]);
}

}  // namespace go2_control
