#pragma once
// Scan insertion into an octomap::OcTree that yields exactly the tree of
// OcTree::insertPointCloud(scan, origin, max_range) (lazy_eval=false,
// discretize=false): same rays (OcTree::computeRayKeys), same key sets, same
// per-key update, same pruning. It is faster because
//  - keys are deduplicated in 8x8x8-voxel bit blocks (a dense block table
//    over the scan's bounding box) instead of an unordered_set; sorting the
//    few thousand blocks by Morton code and reading their bits in Morton
//    order yields the unique keys already in octree order,
//  - the sorted keys are applied in one post-order pass over the tree
//    instead of one root-to-leaf search + update per key (children are
//    prefetched: the pass is memory bound),
//  - a pruned node whose keys would all be no-ops (already clamped) is
//    skipped as a whole, as OctoMap's early abort does key by key.
// The pass also reports every voxel whose free/occupied/unknown class changed.
#include <cstdint>
#include <vector>

#include <octomap/OcTree.h>

#include "go2_mapping/voxel_change.h"

namespace go2_mapping {

struct InsertStats {
  size_t rays = 0;           // rays cast (hits + free-only + truncated)
  size_t truncated = 0;      // points beyond max range: free space only
  size_t free_keys = 0;      // unique free keys updated (after removing occupied ones)
  size_t occupied_keys = 0;  // unique occupied keys updated
  size_t bbox_overflow = 0;  // keys outside the dedup block table (handled by sorting)
};

class FastScanInserter {
 public:
  // hits: endpoints that mark an obstacle if within max_range_m (else the ray
  // is truncated to max_range_m and only clears space, as OctoMap does).
  // free_only: endpoints that only clear space (e.g. ground points).
  // max_range_m < 0: unlimited. Changes are appended to *changes if non-null.
  InsertStats insert(octomap::OcTree& tree, const octomap::point3d& origin,
                     const std::vector<octomap::point3d>& hits,
                     const std::vector<octomap::point3d>& free_only, double max_range_m,
                     std::vector<VoxelChange>* changes);

 private:
  struct Endpoint {
    octomap::point3d end;
    bool occupied;
  };
  struct Block {  // 8x8x8 voxels, bit i = local Morton index i
    uint64_t free[8];
    uint64_t occ[8];
  };
  void setupBlocks(const octomap::OcTree& tree, const octomap::point3d& origin);
  Block* blockOf(const octomap::OcTreeKey& k);
  void castRay(const octomap::OcTree& tree, const octomap::point3d& origin,
               const octomap::point3d& end);
  void extractSortedCodes();
  void sortAndMergeCodes();
  bool updateLeaf(octomap::OcTreeNode* node, bool node_is_new, uint64_t code);
  bool applyLeaves(octomap::OcTree& tree, octomap::OcTreeNode* node, size_t begin, size_t end);
  bool applyRecursive(octomap::OcTree& tree, octomap::OcTreeNode* node, unsigned depth,
                      bool node_is_new, size_t begin, size_t end);

  // Scratch storage reused between scans.
  std::vector<Endpoint> endpoints_;
  std::vector<uint64_t> codes_, codes_tmp_;  // (morton << 1) | occupied
  std::vector<uint64_t> overflow_codes_;     // keys outside the block table
  std::vector<int32_t> block_index_;         // dense table over the scan box, -1 = none
  std::vector<Block> blocks_;
  std::vector<std::pair<uint64_t, int32_t>> block_order_;  // (block Morton code, index)
  bool use_blocks_ = false;
  int bx0_ = 0, by0_ = 0, bz0_ = 0;  // block table base (block coordinates)
  int nx_ = 0, ny_ = 0, nz_ = 0;
  size_t overflow_ = 0;
  // Per-insert context for the tree pass.
  float hit_log_ = 0, miss_log_ = 0, clamp_min_ = 0, clamp_max_ = 0, occ_thres_ = 0;
  std::vector<VoxelChange>* changes_ = nullptr;
};

// Morton code of a key: bits interleaved z,y,x from the most significant
// level down, so ascending codes are octree depth-first order.
uint64_t mortonEncode(const octomap::OcTreeKey& k);
octomap::OcTreeKey mortonDecode(uint64_t code);

}  // namespace go2_mapping
