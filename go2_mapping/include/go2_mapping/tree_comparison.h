#pragma once
// Voxel-by-voxel comparison of two OcTrees of the same resolution (pruned
// nodes count as all the voxels they cover).
#include <cstdint>

#include <octomap/OcTree.h>

namespace go2_mapping {

struct TreeComparison {
  uint64_t known_either = 0;     // voxels known (free or occupied) in at least one tree
  uint64_t same_class = 0;       // of those, voxels with the same free/occupied class in both
  uint64_t different_value = 0;  // voxels whose log-odds differ (or known in one tree only)
  double agreement() const {
    return known_either == 0 ? 1.0 : double(same_class) / double(known_either);
  }
};

TreeComparison compareTrees(const octomap::OcTree& a, const octomap::OcTree& b);

}  // namespace go2_mapping
