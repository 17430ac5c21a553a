#pragma once
// How often each 2-D cell was seen by the camera within victim-recognition
// range. A depth pixel (z-depth d, metres, along the optical axis) gives the
// ray p = ((u - cx) d / fx, (v - cy) d / fy, d) in the camera optical frame;
// the part of the ray within max_range_m of the camera is projected onto the
// map plane and every cell it crosses (count_ray_cells) or only its end cell
// counts once per frame. value = 100 - round(100 * min(n, N) / N) with
// N = saturation_count: 0 = seen enough, 100 = never seen; -1 when the cell
// was never seen and the projection does not know it either.
#include <cstdint>

#include <go2_params/pinhole_intrinsics.h>
#include <Eigen/Geometry>

#include "go2_mapping/cell_box.h"
#include "go2_mapping/growing_grid.h"
#include "go2_mapping/mapper_config.h"

namespace go2_mapping {

using PinholeIntrinsics = go2_params::PinholeIntrinsics;  // the repo's one intrinsics struct

struct CoverageStats {
  uint64_t frames = 0;
  uint64_t rays = 0;            // pixels used
  uint64_t invalid_pixels = 0;  // NaN, zero or negative depth
};

class CameraCoverage {
 public:
  CameraCoverage(const CoverageConfig& config, double resolution_m);

  // depth: row-major float metres, row_stride in floats. T_map_camera: pose of
  // the optical frame in the map. Returns the box of cells whose count changed.
  CellBox integrate(const float* depth, int row_stride, const PinholeIntrinsics& k,
                    const Eigen::Isometry3d& T_map_camera);
  uint16_t count(int x, int y) const { return counts_.get(x, y); }
  // projected: the projection's value of the cell (-1 unknown).
  int8_t value(int x, int y, int8_t projected) const;
  const CellBox& extent() const { return extent_; }
  const CoverageStats& stats() const { return stats_; }
  void clear();
  int cellKey(double coord_m) const;  // same rule as OctoMap's coordToKey

 private:
  void visit(int x, int y);
  void traverse(double x0, double y0, double x1, double y1);

  CoverageConfig config_;
  double resolution_m_;
  GrowingGrid<uint16_t> counts_{0, 64};
  GrowingGrid<uint32_t> stamps_{0, 64};
  uint32_t frame_ = 0;
  CellBox extent_, changed_;
  CoverageStats stats_;
};

}  // namespace go2_mapping
