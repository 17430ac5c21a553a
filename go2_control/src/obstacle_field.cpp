#include "go2_control/obstacle_field.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace go2_control {

double Footprint::signedDistance(double x, double y) const {
  const double qx = std::abs(x - offset_x_m) - half_length_m;
  const double qy = std::abs(y) - half_width_m;
  const double ox = std::max(qx, 0.0), oy = std::max(qy, 0.0);
  return std::sqrt(ox * ox + oy * oy) + std::min(std::max(qx, qy), 0.0);
}

ObstacleField::ObstacleField(const ControllerConfig& config) : config_(config) {
  footprint_.offset_x_m = config.footprint_offset_x_m;
  footprint_.half_length_m = 0.5 * config.footprint_length_m;
  footprint_.half_width_m = 0.5 * config.footprint_width_m;
}

void ObstacleField::clear() {
  scans_.clear();
  near_.clear();
  local_.clear();
}

std::size_t ObstacleField::mapPointCount() const {
  std::size_t n = 0;
  for (const auto& s : scans_) {
    n += s.size();
  }
  return n + near_.size();
}

void ObstacleField::addScan(const ObstacleScan& scan, ControllerStats* stats) {
  const double z_lo = config_.obstacle_min_height_m - config_.base_height_m;
  const double z_hi = config_.obstacle_max_height_m - config_.base_height_m;
  const double range = config_.obstacle_max_range_m, r2 = range * range;
  const double c = std::cos(scan.base_pose.yaw_rad), s = std::sin(scan.base_pose.yaw_rad);
  const double cell = config_.obstacle_cell_m;
  // One point per 2-D cell (the rings hit the same wall column): a bitmap of the cells
  // within range, cleared after the scan through the list of marked cells.
  const int half = cell > 0.0 ? static_cast<int>(std::ceil(range / cell)) + 1 : 0;
  const int side = 2 * half;
  if (cell > 0.0 && cell_mark_.size() != static_cast<std::size_t>(side) * side) {
    cell_mark_.assign(static_cast<std::size_t>(side) * side, 0);
  }
  std::vector<Eigen::Vector2d> pts;
  pts.reserve(scan.points.size() / 4);
  for (const ObstaclePoint& p : scan.points) {
    if (!(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) &&
          std::isfinite(p.intensity))) {
      if (stats) {
        ++stats->non_finite_points;
      }
      continue;
    }
    if (p.intensity <= 0.f) {
      if (stats) {
        ++stats->misses_dropped;
      }
      continue;
    }
    if (p.z < z_lo || p.z > z_hi || double(p.x) * p.x + double(p.y) * p.y > r2) {
      continue;
    }
    if (cell > 0.0) {
      const int ix = static_cast<int>(std::floor(p.x / cell)) + half;
      const int iy = static_cast<int>(std::floor(p.y / cell)) + half;
      const int k = iy * side + ix;
      if (cell_mark_[k]) {
        continue;
      }
      cell_mark_[k] = 1;
      marked_.push_back(k);
    }
    pts.emplace_back(scan.base_pose.x_m + c * p.x - s * p.y,
                     scan.base_pose.y_m + s * p.x + c * p.y);
  }
  for (int k : marked_) {
    cell_mark_[k] = 0;
  }
  marked_.clear();
  scans_.push_back(std::move(pts));
  const double near = config_.obstacle_near_memory_m, near2 = near * near;
  const double key_cell = cell > 0.0 ? cell : 0.04;
  while (static_cast<int>(scans_.size()) > config_.obstacle_memory_scans) {
    if (near > 0.0) {
      for (const Eigen::Vector2d& p : scans_.front()) {
        const double dx = p.x() - scan.base_pose.x_m, dy = p.y() - scan.base_pose.y_m;
        if (dx * dx + dy * dy <= near2) {
          const auto ix = static_cast<std::int32_t>(std::floor(p.x() / key_cell));
          const auto iy = static_cast<std::int32_t>(std::floor(p.y() / key_cell));
          const std::uint64_t key =
              (std::uint64_t(std::uint32_t(ix)) << 32) | std::uint64_t(std::uint32_t(iy));
          near_[static_cast<std::int64_t>(key)] = p;
        }
      }
    }
    scans_.pop_front();
  }
}

void ObstacleField::setRobotPose(const Pose2D& pose) {
  local_.clear();
  const double c = std::cos(pose.yaw_rad), s = std::sin(pose.yaw_rad);
  const double r2 = config_.obstacle_max_range_m * config_.obstacle_max_range_m;
  // Remembered points obey the range filter too (near memory beyond obstacle_max_range_m).
  const double near = std::min(config_.obstacle_near_memory_m, config_.obstacle_max_range_m);
  const double near2 = near * near;
  for (auto it = near_.begin(); it != near_.end();) {
    const double dx = it->second.x() - pose.x_m, dy = it->second.y() - pose.y_m;
    if (dx * dx + dy * dy > near2) {
      it = near_.erase(it);  // back in the lidar's view: the scans say whether it is there
      continue;
    }
    local_.emplace_back(c * dx + s * dy, -s * dx + c * dy);
    ++it;
  }
  for (const auto& scan : scans_) {
    for (const Eigen::Vector2d& p : scan) {
      const double dx = p.x() - pose.x_m, dy = p.y() - pose.y_m;
      const double x = c * dx + s * dy, y = -s * dx + c * dy;
      if (x * x + y * y <= r2) {
        local_.emplace_back(x, y);
      }
    }
  }
}

double ObstacleField::speedMeasure(const Twist2D& t) const {
  const double r = std::hypot(std::abs(footprint_.offset_x_m) + footprint_.half_length_m,
                              footprint_.half_width_m);
  return std::hypot(t.vx_mps, t.vy_mps) + r * std::abs(t.wz_radps);
}

double ObstacleField::firstContactDistance(const Twist2D& t, double max_distance_m, double step_m,
                                           double padding_m, double side_padding_m) const {
  Footprint fp = footprint_;
  fp.half_length_m += padding_m;
  fp.half_width_m += side_padding_m >= 0.0 ? side_padding_m : padding_m;
  const double measure = speedMeasure(t);
  if (measure < 1e-9) {
    return std::numeric_limits<double>::infinity();
  }
  const double speed = std::hypot(t.vx_mps, t.vy_mps);
  const double horizon_s = max_distance_m / measure, step_s = step_m / measure;
  // Only points that the swept footprint can reach.
  const double reach =
      speed * horizon_s + std::hypot(std::abs(fp.offset_x_m) + fp.half_length_m, fp.half_width_m);
  const double reach2 = reach * reach;
  const int n = std::clamp(static_cast<int>(std::ceil(horizon_s / step_s - 1e-9)), 1, 400);
  // Poses along the arc (exact integration of the constant twist), computed once.
  pose_scratch_.resize(n);
  for (int k = 0; k < n; ++k) {
    const double tk = std::min(horizon_s, (k + 1) * step_s);
    const double th = t.wz_radps * tk;
    double x, y;
    if (std::abs(t.wz_radps) < 1e-9) {
      x = t.vx_mps * tk;
      y = t.vy_mps * tk;
    } else {
      const double sw = std::sin(th) / t.wz_radps, cw = (1.0 - std::cos(th)) / t.wz_radps;
      x = t.vx_mps * sw - t.vy_mps * cw;
      y = t.vx_mps * cw + t.vy_mps * sw;
    }
    pose_scratch_[k] = {x, y, std::cos(th), std::sin(th), tk};
  }
  double best = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& p : local_) {
    if (p.squaredNorm() > reach2) {
      continue;
    }
    const double d0 = fp.signedDistance(p.x(), p.y());
    for (const ArcPose& q : pose_scratch_) {
      if (q.t >= best) {
        break;
      }
      // The point in the future base frame.
      const double dx = p.x() - q.x, dy = p.y() - q.y;
      const double d = fp.signedDistance(q.c * dx + q.s * dy, -q.s * dx + q.c * dy);
      if (d < 0.0 && d < d0 - 1e-3) {
        best = q.t;
        break;
      }
    }
  }
  return best * measure;
}

double ObstacleField::clearanceAhead(double lateral_margin_m, bool backwards) const {
  const double half_w = footprint_.half_width_m + lateral_margin_m;
  const double front = footprint_.offset_x_m + footprint_.half_length_m;
  const double back = footprint_.offset_x_m - footprint_.half_length_m;
  double best = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& p : local_) {
    if (std::abs(p.y()) > half_w) {
      continue;
    }
    const double d = backwards ? back - p.x() : p.x() - front;
    if (d >= -footprint_.half_length_m) {  // ahead of the centre
      best = std::min(best, std::max(0.0, d));
    }
  }
  return best;
}

std::vector<double> ObstacleField::freeRanges(int sectors, double range_m, double padding_m) const {
  std::vector<double> free(sectors, range_m);
  const double half_w = footprint_.half_width_m + padding_m;
  const double body = std::hypot(std::abs(footprint_.offset_x_m) + footprint_.half_length_m,
                                 footprint_.half_width_m);
  for (int i = 0; i < sectors; ++i) {
    const double a = -M_PI + 2.0 * M_PI * i / sectors;
    const double ux = std::cos(a), uy = std::sin(a);
    for (const Eigen::Vector2d& p : local_) {
      const double along = p.x() * ux + p.y() * uy;
      const double across = std::abs(-p.x() * uy + p.y() * ux);
      if (along > 0.0 && across < half_w) {
        free[i] = std::min(free[i], std::max(0.0, along - body));
      }
    }
  }
  return free;
}

double ObstacleField::nearestPointDistance(const Eigen::Vector2d& from, double radius_m) const {
  double best2 = radius_m * radius_m;
  bool found = false;
  for (const Eigen::Vector2d& p : local_) {
    const double d2 = (p - from).squaredNorm();
    if (d2 <= best2) {
      best2 = d2;
      found = true;
    }
  }
  return found ? std::sqrt(best2) : std::numeric_limits<double>::infinity();
}

int ObstacleField::countNear(double x_m, double y_m, double radius_m) const {
  int n = 0;
  const double r2 = radius_m * radius_m;
  for (const auto& scan : scans_) {
    for (const Eigen::Vector2d& p : scan) {
      if ((p.x() - x_m) * (p.x() - x_m) + (p.y() - y_m) * (p.y() - y_m) <= r2) {
        ++n;
      }
    }
  }
  return n;
}

}  // namespace go2_control
