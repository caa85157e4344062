// The ground plane and the map voxels near a tether element.
#include "contact_geometry.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "marsupial/maps/world.hpp"

namespace marsupial::sim {
namespace {

// Voxels are fetched for a region this much larger than the capsule [m], so a moving capsule
// refetches only every few centimetres of travel.
constexpr double kCacheSlack = 0.1;

using Key = std::array<std::int64_t, 3>;

Key KeyOf(const Eigen::Vector3d& centre, double resolution) {
  return {std::llround(centre.x() / resolution - 0.5),
          std::llround(centre.y() / resolution - 0.5),
          std::llround(centre.z() / resolution - 0.5)};
}

}  // namespace

// Each box's face neighbours: among the region's own boxes where the neighbour lies inside the
// region, else asked of the maps.
void ContactGeometry::MarkCovered(const ContactCache& region,
                                  std::vector<ContactBox>* boxes) const {
  const double resolution = map_->resolution();
  std::vector<Key> keys;
  keys.reserve(boxes->size());
  for (const ContactBox& box : *boxes) keys.push_back(KeyOf(box.centre, resolution));
  std::vector<Key> sorted = keys;
  std::sort(sorted.begin(), sorted.end());
  auto occupied = [&](const Eigen::Vector3d& p) {
    return map_->Query(p) == maps::OccupancyMap::Cell::kOccupied ||
           (extra_ != nullptr && extra_->Query(p) == maps::OccupancyMap::Cell::kOccupied);
  };
  for (std::size_t k = 0; k < boxes->size(); ++k) {
    ContactBox& box = (*boxes)[k];
    box.covered = 0;
    for (int axis = 0; axis < 3; ++axis) {
      for (int side = 0; side < 2; ++side) {
        const int step = side == 0 ? -1 : 1;
        Eigen::Vector3d neighbour = box.centre;
        neighbour[axis] += step * resolution;
        bool covered = false;
        if ((neighbour.array() > region.min.array()).all() &&
            (neighbour.array() < region.max.array()).all()) {
          Key key = keys[k];
          key[axis] += step;
          covered = std::binary_search(sorted.begin(), sorted.end(), key);
        } else {
          covered = occupied(neighbour);
        }
        if (covered) box.covered |= static_cast<std::uint8_t>(1U << (2 * axis + side));
      }
    }
  }
}

ContactGeometry::ContactGeometry(const Model& model) : friction_(model.tether.friction) {
  if (model.world != nullptr) {
    map_ = &model.world->map;
    if (!model.world->obstacles_in_map) extra_ = &model.world->obstacles;
  } else if (model.ground_plane) {
    plane_z_ = 0.0;
  }
}

double PointSegmentDistance(const Eigen::Vector3d& p,
                            const Eigen::Vector3d& a,
                            const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double ab2 = ab.squaredNorm();
  double t = ab2 > 0.0 ? (p - a).dot(ab) / ab2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return (a + t * ab - p).norm();
}

void ContactGeometry::BoxesNear(const Eigen::Vector3d& a,
                                const Eigen::Vector3d& b,
                                double radius,
                                double margin,
                                ContactCache* cache,
                                std::vector<ContactBox>* boxes) const {
  boxes->clear();
  if (map_ == nullptr) return;
  const maps::OccupancyMap& map = *map_;
  const double half_voxel = 0.5 * map.resolution();
  const double reach = radius + margin + half_voxel;
  const Eigen::Vector3d lo = a.cwiseMin(b).array() - reach;
  const Eigen::Vector3d hi = a.cwiseMax(b).array() + reach;
  const bool inside =
      (lo.array() >= cache->min.array()).all() && (hi.array() <= cache->max.array()).all();
  if (!inside) {
    cache->min = lo.array() - kCacheSlack;
    cache->max = hi.array() + kCacheSlack;
    cache->boxes.clear();
    Box region;
    region.min = cache->min;
    region.max = cache->max;
    map.ForEachOccupiedVoxel(region, [&](const Eigen::Vector3d& centre, double size) {
      cache->boxes.push_back({centre, size});
    });
    if (extra_ != nullptr) {
      extra_->ForEachOccupiedVoxel(region, [&](const Eigen::Vector3d& centre, double size) {
        if (map.Query(centre) != maps::OccupancyMap::Cell::kOccupied)
          cache->boxes.push_back({centre, size});
      });
    }
    MarkCovered(*cache, &cache->boxes);
  }
  // A cube can touch the capsule only if it meets the capsule's bounding box grown by the margin
  // and its centre is within its half diagonal plus the reach.
  const Eigen::Array3d near_lo = a.cwiseMin(b).array() - (radius + margin);
  const Eigen::Array3d near_hi = a.cwiseMax(b).array() + (radius + margin);
  for (const ContactBox& box : cache->boxes) {
    const double half = 0.5 * box.size;
    if ((box.centre.array() + half < near_lo).any() || (box.centre.array() - half > near_hi).any())
      continue;
    const double limit = radius + margin + 0.8660254037844386 * box.size;
    if (PointSegmentDistance(box.centre, a, b) <= limit) boxes->push_back(box);
  }
}

}  // namespace marsupial::sim
