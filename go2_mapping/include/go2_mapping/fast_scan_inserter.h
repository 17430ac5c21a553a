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
//    skipped as a whole, as OctoMap's early abort does key by key,
//  - free keys of voxels already at the lower clamping bound are dropped
//    before the tree pass (OctoMap's early abort makes their update a no-op):
//    the inserter remembers, per 8x8x8 block, which voxels of the tree it
//    last left at clamp_min. That memory is only right while the tree changes
//    through this inserter alone: it is dropped when another tree (or other
//    clamping parameters) is passed, and forget() drops it explicitly (call
//    it after changing the tree any other way).
// The pass also reports every voxel whose free/occupied/unknown class changed.
#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include <octomap/OcTree.h>

#include "go2_mapping/voxel_change.h"

namespace go2_mapping {

struct InsertStats {
  size_t rays = 0;             // rays cast (hits + free-only + truncated)
  size_t truncated = 0;        // points beyond max range: free space only
  size_t free_keys = 0;        // unique free keys updated (after removing occupied ones)
  size_t occupied_keys = 0;    // unique occupied keys updated
  size_t bbox_overflow = 0;    // keys outside the dedup block table (handled by sorting)
  size_t skipped_clamped = 0;  // free keys dropped: voxel already at clamp_min (a no-op)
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
  // Drops the remembered clamped-free voxels (the next scan updates every key).
  void forget();
  // Voxels remembered as clamped free (statistics, tests).
  size_t rememberedClampedFree() const;

 private:
  struct Endpoint {
    octomap::point3d end;
    bool occupied;
  };
  struct Block {  // 8x8x8 voxels, bit i = local Morton index i
    uint64_t free[8];
    uint64_t occ[8];
    const uint64_t* clamped;  // remembered clamped-free bits of this block (never null)
  };
  using ClampedBits = std::array<uint64_t, 8>;
  void setupBlocks(const octomap::OcTree& tree, const octomap::point3d& origin);
  Block* blockOf(const octomap::OcTreeKey& k);
  void castRay(const octomap::OcTree& tree, const octomap::point3d& origin,
               const octomap::point3d& end);
  void extractSortedCodes();
  void sortAndMergeCodes();
  bool updateLeaf(octomap::OcTreeNode* node, bool node_is_new, uint64_t code);
  void rememberClamped(uint64_t code, bool clamped_free);
  void checkTree(const octomap::OcTree& tree);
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
  size_t skipped_ = 0;
  // Per-insert context for the tree pass.
  float hit_log_ = 0, miss_log_ = 0, clamp_min_ = 0, clamp_max_ = 0, occ_thres_ = 0;
  std::vector<VoxelChange>* changes_ = nullptr;
  // Clamped-free voxels per block (key: block Morton code), kept between scans.
  std::unordered_map<uint64_t, ClampedBits> clamped_;
  uint64_t cached_block_ = ~uint64_t(0);
  ClampedBits* cached_bits_ = nullptr;
  const octomap::OcTree* remembered_tree_ = nullptr;
  float remembered_clamp_min_ = 0, remembered_miss_ = 0;
};

// Morton code of a key: bits interleaved z,y,x from the most significant
// level down, so ascending codes are octree depth-first order.
uint64_t mortonEncode(const octomap::OcTreeKey& k);
octomap::OcTreeKey mortonDecode(uint64_t code);

}  // namespace go2_mapping
