// WithoutGround: a map less its ground's voxels (each surface cell's run and the ground noise).
#include <algorithm>
#include <cstdint>
#include <vector>

#include "marsupial/maps/drivable_ground.hpp"

#include "occupancy_map_impl.hpp"

namespace marsupial::maps {
namespace {

// Finest-voxel keys (16 bits per axis) packed so that sorted order is (x, y, z).
using PackedKey = std::uint64_t;

PackedKey Pack(int x, int y, int z) {
  return (static_cast<PackedKey>(x) << 32U) | (static_cast<PackedKey>(y) << 16U) |
         static_cast<PackedKey>(z);
}

octomap::OcTreeKey Unpack(PackedKey key) {
  return {static_cast<octomap::key_type>(key >> 32U),
          static_cast<octomap::key_type>((key >> 16U) & 0xffffU),
          static_cast<octomap::key_type>(key & 0xffffU)};
}

PackedKey PackCentre(const Eigen::Vector3d& p, double resolution) {
  return Pack(detail::CoordToKey(p.x(), resolution),
              detail::CoordToKey(p.y(), resolution),
              detail::CoordToKey(p.z(), resolution));
}

bool Contains(const std::vector<PackedKey>& sorted, PackedKey key) {
  return std::binary_search(sorted.begin(), sorted.end(), key);
}

bool Occupied(const octomap::OcTree& tree, int x, int y, int z) {
  const octomap::OcTreeNode* node = tree.search(octomap::OcTreeKey(x, y, z));
  return node != nullptr && tree.isNodeOccupied(node);
}

// Each surface cell's occupied run from its top voxel down, sorted.
std::vector<PackedKey> SurfaceRuns(const OccupancyMap& map, const Ground& ground) {
  const octomap::OcTree& tree = *map.impl().tree;
  const double res = map.resolution();
  std::vector<PackedKey> runs;
  for (const Eigen::Vector3d& centre : ground.SurfaceVoxelCentres()) {
    const int x = detail::CoordToKey(centre.x(), res);
    const int y = detail::CoordToKey(centre.y(), res);
    for (int z = detail::CoordToKey(centre.z(), res); z >= 0 && Occupied(tree, x, y, z); --z) {
      runs.push_back(Pack(x, y, z));
    }
  }
  std::sort(runs.begin(), runs.end());
  runs.erase(std::unique(runs.begin(), runs.end()), runs.end());
  return runs;
}

// Occupied voxels, less `runs`, whose vertical run lies within `noise_height` of the top face of
// a surface cell within `noise_radius` of their column.
std::vector<PackedKey> GroundNoise(const OccupancyMap& map,
                                   const Ground& ground,
                                   const std::vector<PackedKey>& runs,
                                   double noise_height,
                                   double noise_radius) {
  std::vector<PackedKey> noise;
  if (noise_height <= 0.0 || ground.empty()) return noise;
  const double res = map.resolution();
  const auto occupied = [&](const Eigen::Vector3d& p) {
    const PackedKey key = PackCentre(p, res);
    return map.Query(p) == OccupancyMap::Cell::kOccupied && !Contains(runs, key);
  };
  const int reach = static_cast<int>(std::floor(noise_radius / res + 1e-9));
  const Box& b = ground.bounds();
  const Box band{Eigen::Vector3d(b.min.x(), b.min.y(), b.min.z() - noise_height),
                 Eigen::Vector3d(b.max.x(), b.max.y(), b.max.z() + noise_height)};
  map.ForEachOccupiedVoxel(band, [&](const Eigen::Vector3d& c, double size) {
    const PackedKey key = PackCentre(c, res);
    if (Contains(runs, key)) return;
    const double bottom = c.z() - 0.5 * size;
    const double top = c.z() + 0.5 * size;
    for (int dy = -reach; dy <= reach; ++dy) {
      for (int dx = -reach; dx <= reach; ++dx) {
        const std::optional<double> h = ground.HeightAt(c.x() + dx * res, c.y() + dy * res);
        if (h && bottom >= *h - noise_height - 1e-9 && top <= *h + noise_height + 1e-9) {
          // Noise only when the run of occupied voxels it belongs to also ends in the band
          // (not the foot of a pillar or a wall).
          Eigen::Vector3d above = c + Eigen::Vector3d(0.0, 0.0, res);
          double run_top = top;
          while (run_top <= *h + noise_height + 1e-9 && occupied(above)) {
            run_top += res;
            above.z() += res;
          }
          if (run_top <= *h + noise_height + 1e-9) noise.push_back(key);
          return;
        }
      }
    }
  });
  return noise;
}

// The occupied voxels of `map` not in `removed`, alone in a new tree: when unknown space counts
// as free, free and unknown space need not be told apart, and a tree of the obstacles alone is a
// fraction of the map's size.
OccupancyMap OccupiedExcept(const OccupancyMap& map, const std::vector<PackedKey>& removed) {
  const octomap::OcTree& source = *map.impl().tree;
  OccupancyMap out = OccupancyMap::Empty(map.resolution(), map.options());
  octomap::OcTree& tree = *out.impl().tree;
  const float occupied = tree.getClampingThresMaxLog();
  const detail::KeyBox all = detail::AllKeys();
  detail::ForEachLeafMeeting(
      source, all, [&](const octomap::OcTreeNode* node, const std::array<int, 3>& lower, int size) {
        if (!source.isNodeOccupied(node)) return;
        detail::ForEachKeyOfLeaf(lower, size, all, [&](int x, int y, int z) {
          if (!Contains(removed, Pack(x, y, z))) {
            tree.setNodeValue(octomap::OcTreeKey(x, y, z), occupied, true);
          }
        });
      });
  tree.updateInnerOccupancy();
  out.Prune();
  return out;
}

// A copy of `map` with the voxels in `removed` made free.
OccupancyMap FreedIn(const OccupancyMap& map, const std::vector<PackedKey>& removed) {
  OccupancyMap out = map.Clone();
  octomap::OcTree& tree = *out.impl().tree;
  const float free = tree.getClampingThresMinLog();
  for (const PackedKey key : removed) tree.setNodeValue(Unpack(key), free, true);
  tree.updateInnerOccupancy();
  out.Prune();
  return out;
}

}  // namespace

OccupancyMap WithoutGround(const OccupancyMap& map,
                           const Ground& ground,
                           double noise_height,
                           double noise_radius) {
  std::vector<PackedKey> removed = SurfaceRuns(map, ground);
  const std::vector<PackedKey> noise =
      GroundNoise(map, ground, removed, noise_height, noise_radius);
  removed.insert(removed.end(), noise.begin(), noise.end());
  std::sort(removed.begin(), removed.end());
  return map.options().unknown == UnknownSpace::kFree ? OccupiedExcept(map, removed)
                                                      : FreedIn(map, removed);
}

}  // namespace marsupial::maps
