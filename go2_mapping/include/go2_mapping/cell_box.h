#pragma once
// Inclusive 2-D box of grid cells in OctoMap key coordinates (x, y keys).
#include <algorithm>
#include <cstdint>

namespace go2_mapping {

struct CellBox {
  int min_x = 1, min_y = 1, max_x = 0, max_y = 0;  // empty by default

  bool empty() const { return min_x > max_x || min_y > max_y; }
  void add(int x, int y) {
    if (empty()) {
      min_x = max_x = x;
      min_y = max_y = y;
      return;
    }
    min_x = std::min(min_x, x);
    max_x = std::max(max_x, x);
    min_y = std::min(min_y, y);
    max_y = std::max(max_y, y);
  }
  void add(const CellBox& o) {
    if (o.empty())
      return;
    add(o.min_x, o.min_y);
    add(o.max_x, o.max_y);
  }
  CellBox dilated(int r) const {
    if (empty())
      return *this;
    CellBox b = *this;
    b.min_x -= r;
    b.min_y -= r;
    b.max_x += r;
    b.max_y += r;
    return b;
  }
  CellBox intersected(const CellBox& o) const {
    CellBox b;
    if (empty() || o.empty())
      return b;
    b.min_x = std::max(min_x, o.min_x);
    b.min_y = std::max(min_y, o.min_y);
    b.max_x = std::min(max_x, o.max_x);
    b.max_y = std::min(max_y, o.max_y);
    return b;
  }
  bool contains(int x, int y) const {
    return !empty() && x >= min_x && x <= max_x && y >= min_y && y <= max_y;
  }
  long width() const { return empty() ? 0 : max_x - min_x + 1; }
  long height() const { return empty() ? 0 : max_y - min_y + 1; }
};

}  // namespace go2_mapping
