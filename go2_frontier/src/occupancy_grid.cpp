#include "go2_frontier/occupancy_grid.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace go2_frontier {

namespace {
void checkGeometry(int width, int height, double resolution_m) {
  if (width <= 0 || height <= 0) {
    throw std::invalid_argument("OccupancyGrid: width and height must be > 0, got " +
                                std::to_string(width) + " x " + std::to_string(height));
  }
  if (!std::isfinite(resolution_m) || resolution_m <= 0.0) {
    throw std::invalid_argument("OccupancyGrid: resolution must be finite and > 0, got " +
                                std::to_string(resolution_m));
  }
}
}  // namespace

OccupancyGrid::OccupancyGrid(int width, int height, double resolution_m,
                             const Eigen::Vector2d& origin_m, int8_t fill)
    : width_(width), height_(height), resolution_m_(resolution_m), origin_m_(origin_m) {
  checkGeometry(width, height, resolution_m);
  data_.assign(static_cast<size_t>(width) * height, fill);
}

OccupancyGrid::OccupancyGrid(int width, int height, double resolution_m,
                             const Eigen::Vector2d& origin_m, std::vector<int8_t> data)
    : width_(width), height_(height), resolution_m_(resolution_m), origin_m_(origin_m) {
  checkGeometry(width, height, resolution_m);
  if (data.size() != static_cast<size_t>(width) * height) {
    throw std::invalid_argument(
        "OccupancyGrid: data has " + std::to_string(data.size()) +
        " cells, width * height = " + std::to_string(static_cast<size_t>(width) * height));
  }
  data_ = std::move(data);
}

bool OccupancyGrid::worldToCell(const Eigen::Vector2d& p_m, int& x, int& y) const {
  if (data_.empty() || !p_m.allFinite()) {
    return false;
  }
  const double fx = std::floor((p_m.x() - origin_m_.x()) / resolution_m_);
  const double fy = std::floor((p_m.y() - origin_m_.y()) / resolution_m_);
  if (fx < 0 || fy < 0 || fx >= width_ || fy >= height_) {
    return false;
  }
  x = static_cast<int>(fx);
  y = static_cast<int>(fy);
  return true;
}

int8_t OccupancyGrid::valueAtWorld(const Eigen::Vector2d& p_m) const {
  int x = 0;
  int y = 0;
  return worldToCell(p_m, x, y) ? at(x, y) : kUnknown;
}

bool OccupancyGrid::sameGeometry(const OccupancyGrid& other) const {
  return width_ == other.width_ && height_ == other.height_ &&
         std::abs(resolution_m_ - other.resolution_m_) < 1e-9 &&
         (origin_m_ - other.origin_m_).cwiseAbs().maxCoeff() < 1e-6;
}

void OccupancyGrid::fillBox(const Eigen::Vector2d& min_m, const Eigen::Vector2d& max_m,
                            int8_t value) {
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      const Eigen::Vector2d c = cellCenter(x, y);
      if (c.x() >= min_m.x() && c.x() <= max_m.x() && c.y() >= min_m.y() && c.y() <= max_m.y()) {
        at(x, y) = value;
      }
    }
  }
}

}  // namespace go2_frontier
