// ROS-free 2-D grid with nav_msgs/OccupancyGrid semantics: row-major cells,
// -1 = unknown, 0..100 = value (occupancy probability, coverage deficit or
// terrain difficulty depending on the layer). Axis-aligned origin (no yaw).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace go2_frontier {

class OccupancyGrid {
 public:
  static constexpr int8_t kUnknown = -1;

  OccupancyGrid() = default;
  // Throws std::invalid_argument on a non-positive size or resolution.
  OccupancyGrid(int width, int height, double resolution_m, const Eigen::Vector2d& origin_m,
                int8_t fill = kUnknown);
  // Adopts `data` (width * height values); throws std::invalid_argument on a size mismatch.
  OccupancyGrid(int width, int height, double resolution_m, const Eigen::Vector2d& origin_m,
                std::vector<int8_t> data);

  int width() const { return width_; }
  int height() const { return height_; }
  int size() const { return width_ * height_; }
  bool empty() const { return data_.empty(); }
  double resolution_m() const { return resolution_m_; }
  const Eigen::Vector2d& origin_m() const { return origin_m_; }

  bool inBounds(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }
  int index(int x, int y) const { return y * width_ + x; }
  int cellX(int idx) const { return idx % width_; }
  int cellY(int idx) const { return idx / width_; }

  int8_t at(int x, int y) const { return data_[index(x, y)]; }
  int8_t& at(int x, int y) { return data_[index(x, y)]; }
  int8_t operator[](int idx) const { return data_[idx]; }
  const std::vector<int8_t>& data() const { return data_; }
  std::vector<int8_t>& data() { return data_; }

  // Cell containing the world point; false when it lies outside the grid.
  bool worldToCell(const Eigen::Vector2d& p_m, int& x, int& y) const;
  // Index of the cell containing the world point; -1 when it lies outside the grid.
  int cellIndex(const Eigen::Vector2d& p_m) const {
    int x = 0;
    int y = 0;
    return worldToCell(p_m, x, y) ? index(x, y) : -1;
  }
  Eigen::Vector2d cellCenter(int x, int y) const {
    return origin_m_ + resolution_m_ * Eigen::Vector2d(x + 0.5, y + 0.5);
  }
  Eigen::Vector2d cellCenter(int idx) const { return cellCenter(cellX(idx), cellY(idx)); }
  // Value at a world point, kUnknown outside the grid.
  int8_t valueAtWorld(const Eigen::Vector2d& p_m) const;
  // Same size, resolution and origin (so cell indices can be shared).
  bool sameGeometry(const OccupancyGrid& other) const;

  // Sets every cell whose centre lies in the axis-aligned box [min, max] (world, metres).
  void fillBox(const Eigen::Vector2d& min_m, const Eigen::Vector2d& max_m, int8_t value);

 private:
  int width_ = 0;
  int height_ = 0;
  double resolution_m_ = 0.0;
  Eigen::Vector2d origin_m_ = Eigen::Vector2d::Zero();
  std::vector<int8_t> data_;
};

}  // namespace go2_frontier
