#pragma once
// Per-column record of the octree: for each 2-D cell (x, y key) two 64-bit
// masks say which voxels of a 64-voxel z window are occupied / free. Kept up
// to date from the VoxelChanges of each scan, so the 2-D projection and the
// terrain layer are updated only where the 3-D map changed.
#include <cstdint>
#include <vector>

#include <octomap/OcTree.h>

#include "go2_mapping/cell_box.h"
#include "go2_mapping/growing_grid.h"
#include "go2_mapping/voxel_change.h"

namespace go2_mapping {

struct ColumnMasks {
  uint64_t occupied = 0;
  uint64_t free = 0;
  uint32_t stamp = 0;  // last apply() batch that touched the column
};

struct CellXY {
  int x, y;
};

// What one apply() changed in 2-D.
struct ProjectionUpdate {
  CellBox touched;                         // columns with any voxel change in the window
  std::vector<CellXY> projection_changed;  // projected() value changed
  std::vector<CellXY> terrain_changed;     // ground height or obstacle status changed
};

class MapProjection {
 public:
  // Heights in the map frame; a voxel is in a band when its z extent overlaps
  // (min_z, max_z), as in octomap_server.
  MapProjection(double resolution_m, double occupancy_min_z_m, double occupancy_max_z_m,
                double terrain_min_z_m, double terrain_max_z_m);

  // Applies voxel class changes; reports which cells changed in 2-D.
  void apply(const std::vector<VoxelChange>& changes, ProjectionUpdate* update);
  // Rebuilds every column from the tree (after loading a map, or in tests).
  void rebuild(const octomap::OcTree& tree);
  void clear();

  // 100 occupied, 0 free, -1 unknown (octomap_server's projected_map rule).
  int8_t projected(int x, int y) const { return projectedOf(columns_.get(x, y)); }
  int8_t projectedOf(const ColumnMasks& m) const {
    if (m.occupied & band_mask_)
      return 100;
    if (m.free & band_mask_)
      return 0;
    return -1;
  }
  // Window bit of the ground voxel of a column, -1 if none.
  int groundBitOf(const ColumnMasks& m) const {
    const uint64_t g = m.occupied & terrain_mask_;
    return g == 0 ? -1 : 63 - __builtin_clzll(g);
  }
  // Height of the top face of the voxel of window bit b [m].
  double bitTopZ(int b) const { return double(window_base_key_ + b - 32768 + 1) * resolution_m_; }
  // Top of the highest occupied voxel in the terrain band (metres), false if none.
  bool groundHeight(int x, int y, double* z_m) const;
  // Window bit of the ground voxel, -1 if none.
  int groundBit(int x, int y) const { return groundBitOf(columns_.get(x, y)); }
  ColumnMasks masks(int x, int y) const { return columns_.get(x, y); }
  // Box of all columns that ever held a known voxel in the window.
  const CellBox& extent() const { return extent_; }
  double resolution() const { return resolution_m_; }
  int windowBaseKey() const { return window_base_key_; }

 private:
  void setVoxel(int x, int y, int z_key, VoxelClass c);
  struct Touched {
    int x, y;
    int8_t projected;
    int ground_bit;
  };
  std::vector<Touched> touched_;
  uint32_t batch_ = 0;

  double resolution_m_;
  int window_base_key_;  // z key of mask bit 0
  uint64_t band_mask_ = 0, terrain_mask_ = 0;
  GrowingGrid<ColumnMasks> columns_;
  CellBox extent_;
};

}  // namespace go2_mapping
