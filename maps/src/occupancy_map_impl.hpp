// The octree behind OccupancyMap and a key-box traversal shared by the module's sources.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>

#include <Eigen/Core>
#include <octomap/OcTree.h>

#include "marsupial/maps/occupancy_map.hpp"

namespace marsupial::maps {

struct OccupancyMap::Impl {
  std::shared_ptr<octomap::OcTree> tree;
  MapOptions options;
};

namespace detail {

constexpr int kTreeDepth = 16;
constexpr int kKeyOffset =
    32768;  // octomap's tree_max_val: key of the voxel whose lower face is 0.

/// Inclusive ranges of finest-voxel keys per axis.
struct KeyBox {
  std::array<int, 3> min{0, 0, 0};
  std::array<int, 3> max{-1, -1, -1};
  bool IsEmpty() const { return min[0] > max[0] || min[1] > max[1] || min[2] > max[2]; }
};

/// Every key of the tree.
inline KeyBox AllKeys() {
  KeyBox keys;
  keys.min = {0, 0, 0};
  keys.max = {2 * kKeyOffset - 1, 2 * kKeyOffset - 1, 2 * kKeyOffset - 1};
  return keys;
}

/// The key of the finest voxel holding coordinate `x` [m] (not clamped).
inline int CoordToKey(double x, double resolution) {
  return static_cast<int>(std::floor(x / resolution)) + kKeyOffset;
}
/// The centre of the finest voxel with key `k` [m].
inline double KeyToCoord(int k, double resolution) { return (k - kKeyOffset + 0.5) * resolution; }

/// The keys of the finest voxels whose cubes meet `box`, clamped to the tree.
inline KeyBox KeysMeeting(const Box& box, double resolution) {
  KeyBox keys;
  if (box.IsEmpty()) return keys;
  for (int a = 0; a < 3; ++a) {
    const double lo = std::clamp(box.min[a] / resolution, -1.0e6, 1.0e6);
    const double hi = std::clamp(box.max[a] / resolution, -1.0e6, 1.0e6);
    keys.min[a] = std::max(0, static_cast<int>(std::floor(lo)) + kKeyOffset);
    keys.max[a] = std::min(2 * kKeyOffset - 1, static_cast<int>(std::floor(hi)) + kKeyOffset);
  }
  return keys;
}

/// Calls visit(node, lower_key, size_in_keys) for every leaf meeting `keys`, depth first.
template <typename Visit>
void ForEachLeafMeeting(const octomap::OcTree& tree,
                        const octomap::OcTreeNode* node,
                        const std::array<int, 3>& lower,
                        int size,
                        const KeyBox& keys,
                        Visit&& visit) {
  for (int a = 0; a < 3; ++a) {
    if (lower[a] > keys.max[a] || lower[a] + size - 1 < keys.min[a]) return;
  }
  if (!tree.nodeHasChildren(node)) {
    visit(node, lower, size);
    return;
  }
  const int half = size / 2;
  for (unsigned i = 0; i < 8; ++i) {
    if (!tree.nodeChildExists(node, i)) continue;
    const std::array<int, 3> child{lower[0] + ((i & 1U) ? half : 0),
                                   lower[1] + ((i & 2U) ? half : 0),
                                   lower[2] + ((i & 4U) ? half : 0)};
    ForEachLeafMeeting(tree, tree.getNodeChild(node, i), child, half, keys, visit);
  }
}

/// The same over the whole tree's leaves meeting `keys`.
template <typename Visit>
void ForEachLeafMeeting(const octomap::OcTree& tree, const KeyBox& keys, Visit&& visit) {
  if (tree.getRoot() == nullptr || keys.IsEmpty()) return;
  ForEachLeafMeeting(tree, tree.getRoot(), {0, 0, 0}, 2 * kKeyOffset, keys, visit);
}

/// Calls visit(ix, iy, iz) for every finest key of the leaf [lower, lower + size) inside `keys`.
template <typename Visit>
void ForEachKeyOfLeaf(const std::array<int, 3>& lower,
                      int size,
                      const KeyBox& keys,
                      Visit&& visit) {
  const int x0 = std::max(lower[0], keys.min[0]);
  const int x1 = std::min(lower[0] + size - 1, keys.max[0]);
  const int y0 = std::max(lower[1], keys.min[1]);
  const int y1 = std::min(lower[1] + size - 1, keys.max[1]);
  const int z0 = std::max(lower[2], keys.min[2]);
  const int z1 = std::min(lower[2] + size - 1, keys.max[2]);
  for (int z = z0; z <= z1; ++z) {
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) visit(x, y, z);
    }
  }
}

}  // namespace detail
}  // namespace marsupial::maps
