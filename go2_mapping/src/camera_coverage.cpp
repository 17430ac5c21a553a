#include "go2_mapping/camera_coverage.h"

#include <algorithm>
#include <cmath>

namespace go2_mapping {

CameraCoverage::CameraCoverage(const CoverageConfig& config, double resolution_m)
    : config_(config), resolution_m_(resolution_m) {}

int CameraCoverage::cellKey(double coord_m) const {
  return int(std::floor(coord_m * (1.0 / resolution_m_))) + 32768;
}

void CameraCoverage::clear() {
  counts_.clear();
  stamps_.clear();
  extent_ = CellBox();
  stats_ = CoverageStats();
}

int8_t CameraCoverage::value(int x, int y, int8_t projected) const {
  const int n = counts_.get(x, y);
  if (n == 0 && projected < 0)
    return -1;
  const int sat = config_.saturation_count;
  return int8_t(100 - (100 * std::min(n, sat) + sat / 2) / sat);
}

inline void CameraCoverage::visit(int x, int y) {
  uint32_t& s = stamps_.at(x, y);
  if (s == frame_)
    return;  // once per frame
  s = frame_;
  uint16_t& c = counts_.at(x, y);
  if (c < 65535)
    ++c;
  extent_.add(x, y);
  changed_.add(x, y);
}

// 2-D Amanatides & Woo traversal of the segment, every cell it crosses.
void CameraCoverage::traverse(double x0, double y0, double x1, double y1) {
  int cx = cellKey(x0), cy = cellKey(y0);
  const int ex = cellKey(x1), ey = cellKey(y1);
  visit(cx, cy);
  const double dx = x1 - x0, dy = y1 - y0;
  const int sx = dx > 0 ? 1 : (dx < 0 ? -1 : 0), sy = dy > 0 ? 1 : (dy < 0 ? -1 : 0);
  const double r = resolution_m_;
  auto border = [&](int key, int step) { return (double(key - 32768) + (step > 0 ? 1 : 0)) * r; };
  double tx = sx != 0 ? (border(cx, sx) - x0) / dx : 2.0;
  double ty = sy != 0 ? (border(cy, sy) - y0) / dy : 2.0;
  const double tdx = sx != 0 ? r / std::abs(dx) : 2.0, tdy = sy != 0 ? r / std::abs(dy) : 2.0;
  int guard = std::abs(ex - cx) + std::abs(ey - cy) + 2;
  while ((cx != ex || cy != ey) && guard-- > 0) {
    if (tx < ty) {
      if (tx > 1.0)
        break;
      cx += sx;
      tx += tdx;
    } else {
      if (ty > 1.0)
        break;
      cy += sy;
      ty += tdy;
    }
    visit(cx, cy);
  }
}

CellBox CameraCoverage::integrate(const float* depth, int row_stride, const PinholeIntrinsics& k,
                                  const Eigen::Isometry3d& T_map_camera) {
  ++frame_;
  if (frame_ == 0) {  // stamp wrap-around: forget old stamps
    stamps_.clear();
    frame_ = 1;
  }
  changed_ = CellBox();
  ++stats_.frames;
  const Eigen::Vector3d o = T_map_camera.translation();
  const Eigen::Matrix3d R = T_map_camera.linear();
  const int stride = config_.pixel_stride;
  for (int v = stride / 2; v < k.height; v += stride) {
    const float* row = depth + size_t(v) * size_t(row_stride);
    for (int u = stride / 2; u < k.width; u += stride) {
      const float d = row[u];
      if (std::isnan(d) || d <= 0.0f) {
        ++stats_.invalid_pixels;
        continue;
      }
      ++stats_.rays;
      // +Inf = no return: the ray is free up to the recognition range.
      const Eigen::Vector3d ray((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0);
      const double range_per_depth = ray.norm();
      const double range = std::isinf(d) ? config_.max_range_m : double(d) * range_per_depth;
      if (range < config_.min_range_m)
        continue;
      const bool end_seen = range <= config_.max_range_m;
      const double used = std::min(range, config_.max_range_m);
      const Eigen::Vector3d end = o + R * (ray * (used / range_per_depth));
      if (config_.count_ray_cells) {
        traverse(o.x(), o.y(), end.x(), end.y());
      } else if (end_seen) {
        visit(cellKey(end.x()), cellKey(end.y()));
      }
    }
  }
  return changed_;
}

}  // namespace go2_mapping
