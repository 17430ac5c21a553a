#include "go2_mapping/map_projection.h"

#include <cmath>

namespace go2_mapping {
namespace {

constexpr int kKeyOffset = 32768;  // OctoMap's tree_max_val for depth 16

// Mask of window bits whose voxel z extent overlaps (min_z, max_z).
uint64_t bandMask(int base_key, double res, double min_z, double max_z) {
  uint64_t m = 0;
  for (int b = 0; b < 64; ++b) {
    const double center = (double(base_key + b - kKeyOffset) + 0.5) * res;
    if (center + 0.5 * res > min_z && center - 0.5 * res < max_z)
      m |= uint64_t(1) << b;
  }
  return m;
}

}  // namespace

MapProjection::MapProjection(double res, double occ_min_z, double occ_max_z, double ter_min_z,
                             double ter_max_z)
    : resolution_m_(res), columns_(ColumnMasks(), 64) {
  const double lo = std::min(occ_min_z, ter_min_z);
  window_base_key_ = int(std::floor(lo / res)) + kKeyOffset - 1;
  band_mask_ = bandMask(window_base_key_, res, occ_min_z, occ_max_z);
  terrain_mask_ = bandMask(window_base_key_, res, ter_min_z, ter_max_z);
}

void MapProjection::clear() {
  columns_.clear();
  extent_ = CellBox();
}

inline void MapProjection::setVoxel(int x, int y, int z_key, VoxelClass c) {
  const unsigned b = unsigned(z_key - window_base_key_);
  if (b >= 64)
    return;
  ColumnMasks& m = columns_.at(x, y);  // may grow the grid: no references kept across calls
  const uint64_t bit = uint64_t(1) << b;
  m.occupied &= ~bit;
  m.free &= ~bit;
  if (c == VoxelClass::kOccupied)
    m.occupied |= bit;
  if (c == VoxelClass::kFree)
    m.free |= bit;
  if (c != VoxelClass::kUnknown)
    extent_.add(x, y);
}

void MapProjection::apply(const std::vector<VoxelChange>& changes, ProjectionUpdate* update) {
  ++batch_;
  touched_.clear();
  for (const VoxelChange& ch : changes) {
    const unsigned b = unsigned(int(ch.key[2]) - window_base_key_);
    if (b >= 64)
      continue;
    const int x = ch.key[0], y = ch.key[1];
    ColumnMasks& m = columns_.at(x, y);
    if (m.stamp != batch_) {
      m.stamp = batch_;
      touched_.push_back({x, y, projectedOf(m), groundBitOf(m)});
    }
    const uint64_t bit = uint64_t(1) << b;
    m.occupied &= ~bit;
    m.free &= ~bit;
    if (ch.after == VoxelClass::kOccupied)
      m.occupied |= bit;
    if (ch.after == VoxelClass::kFree)
      m.free |= bit;
    if (ch.after != VoxelClass::kUnknown)
      extent_.add(x, y);
  }
  if (update == nullptr)
    return;
  for (const Touched& t : touched_) {
    update->touched.add(t.x, t.y);
    const int8_t p = projected(t.x, t.y);
    if (p != t.projected)
      update->projection_changed.push_back({t.x, t.y});
    if (groundBit(t.x, t.y) != t.ground_bit || ((p == 100) != (t.projected == 100))) {
      update->terrain_changed.push_back({t.x, t.y});
    }
  }
}

void MapProjection::rebuild(const octomap::OcTree& tree) {
  clear();
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    const octomap::OcTreeKey k = it.getIndexKey();
    const int n = 1 << (16 - it.getDepth());
    const VoxelClass c = tree.isNodeOccupied(*it) ? VoxelClass::kOccupied : VoxelClass::kFree;
    for (int dz = 0; dz < n; ++dz) {
      const unsigned b = unsigned(int(k[2]) + dz - window_base_key_);
      if (b >= 64)
        continue;
      for (int dy = 0; dy < n; ++dy) {
        for (int dx = 0; dx < n; ++dx)
          setVoxel(k[0] + dx, k[1] + dy, k[2] + dz, c);
      }
    }
  }
}

bool MapProjection::groundHeight(int x, int y, double* z_m) const {
  const uint64_t m = columns_.get(x, y).occupied & terrain_mask_;
  if (m == 0)
    return false;
  const int top_bit = 63 - __builtin_clzll(m);
  *z_m = bitTopZ(top_bit);
  return true;
}

}  // namespace go2_mapping
