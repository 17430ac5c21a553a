#pragma once
// The ROS-free mapping core: an octomap::OcTree filled by FastScanInserter,
// plus the 2-D layers derived from it (projection, terrain) and the camera
// coverage layer. All cells are addressed by OctoMap x/y keys.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <octomap/OcTree.h>

#include "go2_mapping/camera_coverage.h"
#include "go2_mapping/fast_scan_inserter.h"
#include "go2_mapping/map_projection.h"
#include "go2_mapping/mapper_config.h"
#include "go2_mapping/terrain_layer.h"

namespace go2_mapping {

struct MapperStats {
  uint64_t scans = 0;             // scans inserted
  uint64_t points_received = 0;   // points handed to insertScan
  uint64_t points_inserted = 0;   // points that became rays
  uint64_t points_nonfinite = 0;  // NaN / Inf points skipped
  uint64_t points_outside_z = 0;  // outside pointcloud_min_z .. pointcloud_max_z
  uint64_t points_truncated = 0;  // beyond sensor_model/max_range: free space only
  uint64_t voxel_changes = 0;     // voxels whose class changed
};

struct ScanUpdate {
  InsertStats insert;
  size_t voxel_changes = 0;
  ProjectionUpdate projection;
  CellBox terrain_box;  // cells whose terrain value was recomputed
};

class OccupancyMapper {
 public:
  explicit OccupancyMapper(const MapperConfig& config);  // throws std::invalid_argument

  // points: map frame; ground (optional, same length, non-zero = ground):
  // ground points only clear space. origin: sensor position in the map.
  ScanUpdate insertScan(const octomap::point3d& origin, const std::vector<octomap::point3d>& points,
                        const std::vector<uint8_t>* ground = nullptr);
  // The two halves of insertScan, timed separately by the benchmark.
  InsertStats insertVoxels(const octomap::point3d& origin,
                           const std::vector<octomap::point3d>& points,
                           const std::vector<uint8_t>* ground);
  void updateLayers(ScanUpdate* update);

  CellBox integrateDepth(const float* depth, int row_stride, const PinholeIntrinsics& k,
                         const Eigen::Isometry3d& T_map_camera) {
    const CellBox b = coverage_.integrate(depth, row_stride, k, T_map_camera);
    coverage_box_.add(b);
    return b;
  }
  // Cells whose projection or terrain value may have changed since clearChangedBox().
  const CellBox& lastChangedBox() const { return changed_box_; }
  // Cells whose coverage value may have changed since clearCoverageBox().
  const CellBox& lastCoverageBox() const { return coverage_box_; }
  void clearChangedBox() { changed_box_ = CellBox(); }
  void clearCoverageBox() { coverage_box_ = CellBox(); }

  int8_t projected(int x, int y) const { return projection_.projected(x, y); }
  int8_t terrain(int x, int y) const { return terrain_.value(x, y); }
  int8_t coverage(int x, int y) const { return coverage_.value(x, y, projected(x, y)); }
  // Box of every cell known to any layer (grows only, until reset()).
  CellBox extent() const;
  // Map-frame coordinate of the centre of the cell with this key.
  double keyToCoord(int key) const { return (double(key - 32768) + 0.5) * resolution(); }
  int coordToKey(double c) const { return tree_->coordToKey(c); }
  double resolution() const { return config_.occupancy.resolution_m; }

  const octomap::OcTree& tree() const { return *tree_; }
  const MapProjection& projection() const { return projection_; }
  const TerrainLayer& terrainLayer() const { return terrain_; }
  const CameraCoverage& cameraCoverage() const { return coverage_; }
  const MapperStats& stats() const { return stats_; }
  const MapperConfig& config() const { return config_; }

  void reset();  // empty tree and layers; statistics are kept
  // Rebuilds projection and terrain from the tree (full, not incremental).
  void rebuildLayers();
  // Writes the tree as an OctoMap .bt file (octovis opens it); false on I/O error.
  bool writeBinary(const std::string& path) const;

 private:
  void makeTree();

  MapperConfig config_;
  std::unique_ptr<octomap::OcTree> tree_;
  FastScanInserter inserter_;
  MapProjection projection_;
  TerrainLayer terrain_;
  CameraCoverage coverage_;
  MapperStats stats_;
  std::vector<octomap::point3d> hits_, free_only_;
  std::vector<VoxelChange> changes_;
  CellBox changed_box_, coverage_box_;
};

}  // namespace go2_mapping
