#include "go2_mapping/tree_comparison.h"

namespace go2_mapping {
namespace {

struct Walker {
  const octomap::OcTree& ta;
  const octomap::OcTree& tb;
  TreeComparison result;

  // a / b: node covering this cube (a leaf node stands for all its voxels), or null = unknown.
  void walk(const octomap::OcTreeNode* a, const octomap::OcTreeNode* b, unsigned depth) {
    if (a == nullptr && b == nullptr)
      return;
    const bool a_leaf = a == nullptr || !ta.nodeHasChildren(a);
    const bool b_leaf = b == nullptr || !tb.nodeHasChildren(b);
    if (a_leaf && b_leaf) {
      const uint64_t voxels = uint64_t(1) << (3 * (16 - depth));
      result.known_either += voxels;
      if (a != nullptr && b != nullptr) {
        if (ta.isNodeOccupied(a) == tb.isNodeOccupied(b))
          result.same_class += voxels;
        if (a->getLogOdds() != b->getLogOdds())
          result.different_value += voxels;
      } else {
        result.different_value += voxels;
      }
      return;
    }
    for (unsigned i = 0; i < 8; ++i) {
      const octomap::OcTreeNode* ca =
          a_leaf ? a : (ta.nodeChildExists(a, i) ? ta.getNodeChild(a, i) : nullptr);
      const octomap::OcTreeNode* cb =
          b_leaf ? b : (tb.nodeChildExists(b, i) ? tb.getNodeChild(b, i) : nullptr);
      walk(ca, cb, depth + 1);
    }
  }
};

}  // namespace

TreeComparison compareTrees(const octomap::OcTree& a, const octomap::OcTree& b) {
  Walker w{a, b, {}};
  w.walk(a.getRoot(), b.getRoot(), 0);
  return w.result;
}

}  // namespace go2_mapping
