#include "go2_mapping/fast_scan_inserter.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>

namespace go2_mapping {
namespace {

constexpr unsigned kTreeDepth = 16;
// Largest block table (8^3-voxel blocks); bigger scan boxes fall back to sort+unique.
constexpr size_t kMaxBlockTable = size_t(1) << 22;
// Clamped-free bits of a block nothing is remembered for.
constexpr uint64_t kNoClampedBits[8] = {0, 0, 0, 0, 0, 0, 0, 0};

uint64_t spreadBits(uint64_t v) {  // 16 bits -> every third bit of 48
  v &= 0xffff;
  v = (v | (v << 16)) & 0x0000ff0000ffULL;
  v = (v | (v << 8)) & 0x00f00f00f00fULL;
  v = (v | (v << 4)) & 0x0c30c30c30c3ULL;
  v = (v | (v << 2)) & 0x249249249249ULL;
  return v;
}

uint16_t compactBits(uint64_t v) {
  v &= 0x249249249249ULL;
  v = (v | (v >> 2)) & 0x0c30c30c30c3ULL;
  v = (v | (v >> 4)) & 0x00f00f00f00fULL;
  v = (v | (v >> 8)) & 0x0000ff0000ffULL;
  v = (v | (v >> 16)) & 0xffffULL;
  return static_cast<uint16_t>(v);
}

inline bool isNoOp(float value, float update, float clamp_min, float clamp_max) {
  // OctoMap's early abort in OccupancyOcTreeBase::updateNode.
  return (update >= 0 && value >= clamp_max) || (update <= 0 && value <= clamp_min);
}

}  // namespace

uint64_t mortonEncode(const octomap::OcTreeKey& k) {
  return spreadBits(k[0]) | (spreadBits(k[1]) << 1) | (spreadBits(k[2]) << 2);
}

octomap::OcTreeKey mortonDecode(uint64_t code) {
  return octomap::OcTreeKey(compactBits(code), compactBits(code >> 1), compactBits(code >> 2));
}

void FastScanInserter::setupBlocks(const octomap::OcTree& tree, const octomap::point3d& origin) {
  const octomap::OcTreeKey ko = tree.coordToKey(origin);
  int lo[3] = {ko[0], ko[1], ko[2]};
  int hi[3] = {ko[0], ko[1], ko[2]};
  for (const Endpoint& e : endpoints_) {
    const octomap::OcTreeKey k = tree.coordToKey(e.end);
    for (int i = 0; i < 3; ++i) {
      lo[i] = std::min<int>(lo[i], k[i]);
      hi[i] = std::max<int>(hi[i], k[i]);
    }
  }
  // DDA rounding may step one voxel past an end key; keep a margin.
  bx0_ = (lo[0] - 2) >> 3;
  by0_ = (lo[1] - 2) >> 3;
  bz0_ = (lo[2] - 2) >> 3;
  nx_ = ((hi[0] + 2) >> 3) - bx0_ + 1;
  ny_ = ((hi[1] + 2) >> 3) - by0_ + 1;
  nz_ = ((hi[2] + 2) >> 3) - bz0_ + 1;
  const size_t cells = size_t(nx_) * size_t(ny_) * size_t(nz_);
  use_blocks_ = cells <= kMaxBlockTable;
  blocks_.clear();
  if (use_blocks_)
    block_index_.assign(cells, -1);
}

inline FastScanInserter::Block* FastScanInserter::blockOf(const octomap::OcTreeKey& k) {
  const unsigned x = unsigned((int(k[0]) >> 3) - bx0_), y = unsigned((int(k[1]) >> 3) - by0_),
                 z = unsigned((int(k[2]) >> 3) - bz0_);
  if (!use_blocks_ || x >= unsigned(nx_) || y >= unsigned(ny_) || z >= unsigned(nz_)) {
    return nullptr;
  }
  int32_t& idx = block_index_[(size_t(z) * size_t(ny_) + y) * size_t(nx_) + x];
  if (idx < 0) {
    idx = int32_t(blocks_.size());
    blocks_.push_back(Block{});
    const octomap::OcTreeKey bk(uint16_t(x + unsigned(bx0_)), uint16_t(y + unsigned(by0_)),
                                uint16_t(z + unsigned(bz0_)));
    const auto it = clamped_.find(mortonEncode(bk));
    blocks_.back().clamped = it != clamped_.end() ? it->second.data() : kNoClampedBits;
  }
  return &blocks_[size_t(idx)];
}

namespace {
inline unsigned localMorton(const octomap::OcTreeKey& k) {
  static constexpr unsigned kSpread[8] = {0, 1, 8, 9, 64, 65, 72, 73};
  return kSpread[k[0] & 7] | (kSpread[k[1] & 7] << 1) | (kSpread[k[2] & 7] << 2);
}
}  // namespace

// OcTreeBaseImpl::computeRayKeys (OctoMap 1.9, Amanatides & Woo DDA) with the
// same arithmetic, marking keys directly instead of filling a KeyRay: the
// keys are identical, so is the map.
void FastScanInserter::castRay(const octomap::OcTree& tree, const octomap::point3d& origin,
                               const octomap::point3d& end) {
  octomap::OcTreeKey key_origin, key_end;
  if (!tree.coordToKeyChecked(origin, key_origin) || !tree.coordToKeyChecked(end, key_end)) {
    return;
  }
  if (key_origin == key_end)
    return;
  // Free bit words of the block of the last marked key (blocks_ only grows
  // inside blockOf(), so the pointer stays valid until the next lookup).
  uint64_t* bits = nullptr;
  if (Block* b = blockOf(key_origin)) {
    bits = b->free;
    const unsigned l = localMorton(key_origin);
    bits[l >> 6] |= uint64_t(1) << (l & 63);
  } else {
    overflow_codes_.push_back(mortonEncode(key_origin) << 1);
  }
  octomap::point3d direction = (end - origin);
  const float length = float(direction.norm());
  direction /= length;
  int step[3];
  double t_max[3];
  double t_delta[3];
  const octomap::OcTreeKey current_key = key_origin;
  const double resolution = tree.getResolution();
  for (unsigned i = 0; i < 3; ++i) {
    if (direction(i) > 0.0) {
      step[i] = 1;
    } else if (direction(i) < 0.0) {
      step[i] = -1;
    } else {
      step[i] = 0;
    }
    if (step[i] != 0) {
      double voxel_border = tree.keyToCoord(current_key[i]);
      voxel_border += float(step[i] * resolution * 0.5);
      t_max[i] = (voxel_border - origin(i)) / direction(i);
      t_delta[i] = resolution / std::fabs(direction(i));
    } else {
      t_max[i] = std::numeric_limits<double>::max();
      t_delta[i] = std::numeric_limits<double>::max();
    }
  }
  // Scalars instead of indexed arrays keep the loop in registers; the
  // operations and their order are those of computeRayKeys. The ray's current
  // block (its free bit words) is looked up again only after a step crosses a
  // block face, and only when a key in the new block is marked.
  double tx = t_max[0], ty = t_max[1], tz = t_max[2];
  const double dx = t_delta[0], dy = t_delta[1], dz = t_delta[2];
  int kx = current_key[0], ky = current_key[1], kz = current_key[2];
  const int ex = key_end[0], ey = key_end[1], ez = key_end[2];
  const int wrap_x = step[0] > 0 ? 0 : 7, wrap_y = step[1] > 0 ? 0 : 7,
            wrap_z = step[2] > 0 ? 0 : 7;  // local coordinate after crossing a face
  bool block_changed = false;
  while (true) {
    if (tx < ty) {
      if (tx < tz) {
        kx = uint16_t(kx + step[0]);
        tx += dx;
        block_changed |= (kx & 7) == wrap_x;
      } else {
        kz = uint16_t(kz + step[2]);
        tz += dz;
        block_changed |= (kz & 7) == wrap_z;
      }
    } else if (ty < tz) {
      ky = uint16_t(ky + step[1]);
      ty += dy;
      block_changed |= (ky & 7) == wrap_y;
    } else {
      kz = uint16_t(kz + step[2]);
      tz += dz;
      block_changed |= (kz & 7) == wrap_z;
    }
    if (kx == ex && ky == ey && kz == ez)
      break;
    const double dist_from_origin = std::min(std::min(tx, ty), tz);
    if (dist_from_origin > length)
      break;
    const octomap::OcTreeKey k(static_cast<uint16_t>(kx), static_cast<uint16_t>(ky),
                               static_cast<uint16_t>(kz));
    if (block_changed || bits == nullptr) {
      Block* b = blockOf(k);
      bits = b != nullptr ? b->free : nullptr;
      block_changed = false;
    }
    if (bits == nullptr) {
      overflow_codes_.push_back(mortonEncode(k) << 1);
    } else {
      const unsigned l = localMorton(k);
      bits[l >> 6] |= uint64_t(1) << (l & 63);
    }
  }
}

void FastScanInserter::extractSortedCodes() {
  block_order_.clear();
  for (int z = 0; z < nz_; ++z) {
    for (int y = 0; y < ny_; ++y) {
      for (int x = 0; x < nx_; ++x) {
        const int32_t idx = block_index_[(size_t(z) * size_t(ny_) + y) * size_t(nx_) + x];
        if (idx < 0)
          continue;
        const octomap::OcTreeKey bk(uint16_t(x + bx0_), uint16_t(y + by0_), uint16_t(z + bz0_));
        block_order_.emplace_back(mortonEncode(bk), idx);
      }
    }
  }
  std::sort(block_order_.begin(), block_order_.end());
  for (const auto& bo : block_order_) {
    const Block& b = blocks_[size_t(bo.second)];
    const uint64_t base = bo.first << 9;
    for (unsigned w = 0; w < 8; ++w) {
      const uint64_t occ = b.occ[w];
      // A free update of a voxel at clamp_min is a no-op (OctoMap's early abort).
      const uint64_t free = b.free[w] & ~occ;
      skipped_ += size_t(__builtin_popcountll(free & b.clamped[w]));
      uint64_t any = occ | (free & ~b.clamped[w]);  // occupied wins over free (computeUpdate)
      while (any) {
        const unsigned bit = unsigned(__builtin_ctzll(any));
        any &= any - 1;
        codes_.push_back(((base | (w * 64 + bit)) << 1) | ((occ >> bit) & 1));
      }
    }
  }
}

void FastScanInserter::sortAndMergeCodes() {
  // LSD radix sort, 8-bit digits over the 49 used bits; digits that are the
  // same for every code (high bits of a local scan) are skipped.
  constexpr int kPasses = 7;
  const size_t n = codes_.size();
  if (n < 2)
    return;
  std::array<std::array<size_t, 256>, kPasses> hist{};
  for (uint64_t c : codes_) {
    for (int p = 0; p < kPasses; ++p)
      ++hist[p][(c >> (8 * p)) & 0xff];
  }
  codes_tmp_.resize(n);
  uint64_t* src = codes_.data();
  uint64_t* dst = codes_tmp_.data();
  for (int p = 0; p < kPasses; ++p) {
    auto& h = hist[p];
    if (h[(src[0] >> (8 * p)) & 0xff] == n)
      continue;  // constant digit
    size_t sum = 0;
    for (size_t& b : h) {
      const size_t c = b;
      b = sum;
      sum += c;
    }
    for (size_t i = 0; i < n; ++i)
      dst[h[(src[i] >> (8 * p)) & 0xff]++] = src[i];
    std::swap(src, dst);
  }
  if (src != codes_.data())
    codes_.swap(codes_tmp_);
  // Merge duplicates (only from overflow keys): occupied wins over free, as in
  // OctoMap's computeUpdate. Sorted order puts the free (flag 0) entry first.
  size_t out = 0;
  for (size_t i = 0; i < n;) {
    size_t j = i + 1;
    while (j < n && (codes_[j] >> 1) == (codes_[i] >> 1))
      ++j;
    codes_[out++] = codes_[j - 1];
    i = j;
  }
  codes_.resize(out);
}

inline bool FastScanInserter::updateLeaf(octomap::OcTreeNode* node, bool node_is_new,
                                         uint64_t code) {
  const bool occ = code & 1;
  const float update = occ ? hit_log_ : miss_log_;
  VoxelClass before = VoxelClass::kUnknown;
  float v = 0.0f;  // a new node starts at log-odds 0
  if (!node_is_new) {
    v = node->getLogOdds();
    if (isNoOp(v, update, clamp_min_, clamp_max_)) {
      if (v <= clamp_min_)
        rememberClamped(code, true);
      return false;
    }
    before = v >= occ_thres_ ? VoxelClass::kOccupied : VoxelClass::kFree;
  }
  // OccupancyOcTreeBase::updateNodeLogOdds inlined: add, then clamp.
  v += update;
  if (v < clamp_min_)
    v = clamp_min_;
  else if (v > clamp_max_)
    v = clamp_max_;
  node->setLogOdds(v);
  rememberClamped(code, v <= clamp_min_);
  const VoxelClass after = v >= occ_thres_ ? VoxelClass::kOccupied : VoxelClass::kFree;
  if (changes_ && before != after)
    changes_->push_back(VoxelChange{mortonDecode(code >> 1), before, after});
  return true;
}

bool FastScanInserter::applyLeaves(octomap::OcTree& tree, octomap::OcTreeNode* node, size_t begin,
                                   size_t end) {
  // The parent of voxels: each code is one child (unique, sorted), no
  // partitioning or recursion needed.
  for (size_t i = begin; i < end; ++i) {
    const unsigned pos = unsigned(codes_[i] >> 1) & 7;
    if (tree.nodeChildExists(node, pos))
      __builtin_prefetch(tree.getNodeChild(node, pos));
  }
  bool changed = false;
  for (size_t i = begin; i < end; ++i) {
    const unsigned pos = unsigned(codes_[i] >> 1) & 7;
    if (tree.nodeChildExists(node, pos)) {
      changed |= updateLeaf(tree.getNodeChild(node, pos), false, codes_[i]);
    } else {
      changed |= updateLeaf(tree.createNodeChild(node, pos), true, codes_[i]);
    }
  }
  return changed;
}

bool FastScanInserter::applyRecursive(octomap::OcTree& tree, octomap::OcTreeNode* node,
                                      unsigned depth, bool node_is_new, size_t begin, size_t end) {
  if (depth == kTreeDepth)  // voxel: exactly one (unique) code
    return updateLeaf(node, node_is_new, codes_[begin]);
  bool changed = false;
  if (!node_is_new && !tree.nodeHasChildren(node)) {
    // A pruned node: skip it when every update below it is a no-op (OctoMap
    // aborts those key by key without expanding), else expand as OctoMap does.
    const float v = node->getLogOdds();
    bool all_noop = true;
    for (size_t i = begin; i < end && all_noop; ++i) {
      all_noop = isNoOp(v, (codes_[i] & 1) ? hit_log_ : miss_log_, clamp_min_, clamp_max_);
    }
    if (all_noop) {
      if (v <= clamp_min_) {  // every update here is a miss on clamped-free voxels
        for (size_t i = begin; i < end; ++i)
          rememberClamped(codes_[i], true);
      }
      return false;
    }
    tree.expandNode(node);
    changed = true;
  }
  if (depth == kTreeDepth - 1) {
    changed |= applyLeaves(tree, node, begin, end);
    if (changed && !tree.pruneNode(node))
      node->updateOccupancyChildren();
    return changed;
  }
  // Split [begin, end) into the (at most 8) child ranges first, so that the
  // existing children can be prefetched before descending (memory-bound pass).
  const unsigned shift = 3 * (kTreeDepth - 1 - depth) + 1;
  size_t bounds[9];
  unsigned child_pos[8];
  unsigned n_children = 0;
  size_t i = begin;
  while (i < end) {
    const unsigned pos = (codes_[i] >> shift) & 7;
    size_t j = i + 1;
    if (end - i > 16) {
      j = std::partition_point(codes_.begin() + i, codes_.begin() + end,
                               [&](uint64_t c) { return ((c >> shift) & 7) == pos; }) -
          codes_.begin();
    } else {
      while (j < end && ((codes_[j] >> shift) & 7) == pos)
        ++j;
    }
    bounds[n_children] = i;
    child_pos[n_children++] = pos;
    if (tree.nodeChildExists(node, pos))
      __builtin_prefetch(tree.getNodeChild(node, pos));
    i = j;
  }
  bounds[n_children] = end;
  for (unsigned c = 0; c < n_children; ++c) {
    const unsigned pos = child_pos[c];
    bool child_new = false;
    if (!tree.nodeChildExists(node, pos)) {
      tree.createNodeChild(node, pos);
      child_new = true;
    }
    changed |= applyRecursive(tree, tree.getNodeChild(node, pos), depth + 1, child_new, bounds[c],
                              bounds[c + 1]);
  }
  if (changed && !tree.pruneNode(node))
    node->updateOccupancyChildren();
  return changed;
}

void FastScanInserter::forget() {
  clamped_.clear();
  cached_block_ = ~uint64_t(0);
  cached_bits_ = nullptr;
  remembered_tree_ = nullptr;
}

size_t FastScanInserter::rememberedClampedFree() const {
  size_t n = 0;
  for (const auto& kv : clamped_) {
    for (uint64_t w : kv.second)
      n += size_t(__builtin_popcountll(w));
  }
  return n;
}

void FastScanInserter::checkTree(const octomap::OcTree& tree) {
  // The memory holds for the tree and the lower clamping bound it was made with, and
  // only while a miss lowers log-odds (then a miss on a clamp_min voxel is a no-op).
  const float clamp_min = tree.getClampingThresMinLog(), miss = tree.getProbMissLog();
  if (&tree != remembered_tree_ || clamp_min != remembered_clamp_min_ || miss != remembered_miss_ ||
      miss > 0.0f || tree.getRoot() == nullptr) {
    forget();
  }
  remembered_tree_ = &tree;
  remembered_clamp_min_ = clamp_min;
  remembered_miss_ = miss;
}

// Codes arrive in Morton order, so the voxels of one block come together: one
// lookup per block.
inline void FastScanInserter::rememberClamped(uint64_t code, bool clamped_free) {
  const uint64_t key = code >> 1;
  const uint64_t block = key >> 9;
  if (block != cached_block_) {
    if (!clamped_free) {
      const auto it = clamped_.find(block);
      if (it == clamped_.end())
        return;  // nothing remembered: nothing to clear
      cached_bits_ = &it->second;
    } else {
      cached_bits_ = &clamped_.try_emplace(block, ClampedBits{}).first->second;
    }
    cached_block_ = block;
  }
  const unsigned l = unsigned(key & 511);
  const uint64_t bit = uint64_t(1) << (l & 63);
  if (clamped_free)
    (*cached_bits_)[l >> 6] |= bit;
  else
    (*cached_bits_)[l >> 6] &= ~bit;
}

InsertStats FastScanInserter::insert(octomap::OcTree& tree, const octomap::point3d& origin,
                                     const std::vector<octomap::point3d>& hits,
                                     const std::vector<octomap::point3d>& free_only,
                                     double max_range_m, std::vector<VoxelChange>* changes) {
  InsertStats stats;
  endpoints_.clear();
  endpoints_.reserve(hits.size() + free_only.size());
  // Same arithmetic as OccupancyOcTreeBase::computeUpdate.
  for (const octomap::point3d& p : hits) {
    if (max_range_m < 0.0 || (p - origin).norm() <= max_range_m) {
      endpoints_.push_back({p, true});
    } else {
      const octomap::point3d direction = (p - origin).normalized();
      endpoints_.push_back({origin + direction * float(max_range_m), false});
      ++stats.truncated;
    }
  }
  for (const octomap::point3d& p : free_only) {
    if (max_range_m > 0.0 && (p - origin).norm() > max_range_m) {
      endpoints_.push_back({origin + (p - origin).normalized() * float(max_range_m), false});
      ++stats.truncated;
    } else {
      endpoints_.push_back({p, false});
    }
  }
  stats.rays = endpoints_.size();
  checkTree(tree);
  skipped_ = 0;
  codes_.clear();
  overflow_codes_.clear();
  setupBlocks(tree, origin);
  for (const Endpoint& e : endpoints_) {
    octomap::OcTreeKey k;
    if (!e.occupied || !tree.coordToKeyChecked(e.end, k))
      continue;
    if (Block* b = blockOf(k)) {
      const unsigned l = localMorton(k);
      b->occ[l >> 6] |= uint64_t(1) << (l & 63);
    } else {
      overflow_codes_.push_back((mortonEncode(k) << 1) | 1);
    }
  }
  for (const Endpoint& e : endpoints_)
    castRay(tree, origin, e.end);
  if (use_blocks_)
    extractSortedCodes();
  overflow_ = overflow_codes_.size();
  if (!overflow_codes_.empty()) {
    codes_.insert(codes_.end(), overflow_codes_.begin(), overflow_codes_.end());
    sortAndMergeCodes();
  }
  stats.bbox_overflow = overflow_;
  stats.skipped_clamped = skipped_;
  for (uint64_t c : codes_)
    (c & 1) ? ++stats.occupied_keys : ++stats.free_keys;
  if (codes_.empty())
    return stats;

  hit_log_ = tree.getProbHitLog();
  miss_log_ = tree.getProbMissLog();
  clamp_min_ = tree.getClampingThresMinLog();
  clamp_max_ = tree.getClampingThresMaxLog();
  occ_thres_ = tree.getOccupancyThresLog();
  changes_ = changes;
  size_t first = 0;
  if (tree.getRoot() == nullptr) {
    // An empty tree: let OctoMap create the root with the first key.
    const octomap::OcTreeKey k = mortonDecode(codes_[0] >> 1);
    const octomap::OcTreeNode* n = tree.updateNode(k, bool(codes_[0] & 1), false);
    if (changes_) {
      changes_->push_back(
          VoxelChange{k, VoxelClass::kUnknown,
                      tree.isNodeOccupied(n) ? VoxelClass::kOccupied : VoxelClass::kFree});
    }
    first = 1;
  }
  if (first < codes_.size())
    applyRecursive(tree, tree.getRoot(), 0, false, first, codes_.size());
  changes_ = nullptr;
  cached_block_ = ~uint64_t(0);  // the next scan may forget() and rehash
  cached_bits_ = nullptr;
  return stats;
}

}  // namespace go2_mapping
