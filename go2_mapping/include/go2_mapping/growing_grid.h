#pragma once
// A dense 2-D array indexed by OctoMap x/y keys that grows (with a margin) to
// include any cell written to. Cells outside the allocated box read as the
// default value. All 2-D layers use it, so layers are key-aligned.
#include <algorithm>
#include <vector>

#include "go2_mapping/cell_box.h"

namespace go2_mapping {

template <typename T>
class GrowingGrid {
 public:
  explicit GrowingGrid(T default_value = T(), int margin_cells = 64)
      : default_(default_value), margin_(margin_cells) {}

  const CellBox& box() const { return box_; }
  T get(int x, int y) const { return box_.contains(x, y) ? data_[index(x, y)] : default_; }
  // Reference to a cell, growing the array if needed.
  T& at(int x, int y) {
    if (!box_.contains(x, y))
      grow(x, y, x, y);
    return data_[index(x, y)];
  }
  // Unchecked access; the cell must lie inside box().
  T& ref(int x, int y) { return data_[index(x, y)]; }
  const T& ref(int x, int y) const { return data_[index(x, y)]; }
  // Makes sure every cell of b is allocated.
  void reserve(const CellBox& b) {
    if (b.empty())
      return;
    if (box_.contains(b.min_x, b.min_y) && box_.contains(b.max_x, b.max_y))
      return;
    grow(b.min_x, b.min_y, b.max_x, b.max_y);
  }
  void clear() {
    box_ = CellBox();
    data_.clear();
  }

 private:
  size_t index(int x, int y) const {
    return static_cast<size_t>(y - box_.min_y) * static_cast<size_t>(box_.width()) +
           static_cast<size_t>(x - box_.min_x);
  }
  void grow(int x0, int y0, int x1, int y1) {
    CellBox nb = box_;
    if (nb.empty()) {
      nb.add(x0, y0);
      nb.add(x1, y1);
    } else {
      nb.add(x0, y0);
      nb.add(x1, y1);
    }
    // Add a margin on the sides that grew so that growth is amortised.
    if (!box_.empty()) {
      if (nb.min_x < box_.min_x)
        nb.min_x -= margin_;
      if (nb.min_y < box_.min_y)
        nb.min_y -= margin_;
      if (nb.max_x > box_.max_x)
        nb.max_x += margin_;
      if (nb.max_y > box_.max_y)
        nb.max_y += margin_;
    } else {
      nb = nb.dilated(margin_);
    }
    std::vector<T> nd(static_cast<size_t>(nb.width()) * static_cast<size_t>(nb.height()), default_);
    if (!box_.empty()) {
      for (int y = box_.min_y; y <= box_.max_y; ++y) {
        const T* src = &data_[index(box_.min_x, y)];
        T* dst = &nd[static_cast<size_t>(y - nb.min_y) * static_cast<size_t>(nb.width()) +
                     static_cast<size_t>(box_.min_x - nb.min_x)];
        std::copy(src, src + box_.width(), dst);
      }
    }
    data_.swap(nd);
    box_ = nb;
  }

  T default_;
  int margin_;
  CellBox box_;
  std::vector<T> data_;
};

}  // namespace go2_mapping
