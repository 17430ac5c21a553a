#pragma once
// Traversal difficulty per 2-D cell (0 easy .. 100 untraversable, -1 unknown)
// from the ground height g (top of the highest occupied voxel in the terrain
// band) of the cell and its neighbours:
//   step_m   = max |g(n) - g(c)| over the 8 neighbours n,
//   rough_m  = standard deviation of g over the 3x3 neighbourhood,
//   slope_deg = atan |grad g| of the least-squares plane over the 5x5 neighbourhood,
//   difficulty = round(100 * max(ramp(step), ramp(rough), ramp(slope))),
//   ramp(v) = clamp((v - free) / (max - free), 0, 1) with the TerrainConfig limits.
// Neighbours that are obstacles in the projection are left out (they are
// obstacles, not steps); an obstacle cell itself is 100.
#include <cstdint>

#include "go2_mapping/cell_box.h"
#include "go2_mapping/growing_grid.h"
#include "go2_mapping/map_projection.h"
#include "go2_mapping/mapper_config.h"

namespace go2_mapping {

struct TerrainTerms {
  bool known = false;
  double step_m = 0, rough_m = 0, slope_deg = 0;
  int difficulty = -1;
};

class TerrainLayer {
 public:
  explicit TerrainLayer(const TerrainConfig& config) : config_(config), values_(-1, 64) {}

  // Recomputes the cells whose value can depend on the changed columns
  // (those within kRadius); returns the box of recomputed cells.
  CellBox update(const MapProjection& projection, const std::vector<CellXY>& changed_columns);
  // Recomputes every cell of box.
  void recompute(const MapProjection& projection, const CellBox& box);
  TerrainTerms terms(const MapProjection& projection, int x, int y) const;
  int8_t value(int x, int y) const { return values_.get(x, y); }
  void clear() { values_.clear(); }
  // Neighbourhood radius in cells (the 5x5 slope fit).
  static constexpr int kRadius = 2;

 private:
  TerrainConfig config_;
  GrowingGrid<int8_t> values_;
  GrowingGrid<uint32_t> stamps_{0, 64};
  uint32_t batch_ = 0;
};

}  // namespace go2_mapping
