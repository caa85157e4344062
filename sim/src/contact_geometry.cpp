// The ground plane and the map voxels near a tether element.
#include "contact_geometry.hpp"

#include <algorithm>
#include <cmath>

#include "marsupial/maps/world.hpp"

namespace marsupial::sim {
namespace {

// Voxels are fetched for a region this much larger than the capsule [m], so a moving capsule
// refetches only every few centimetres of travel.
constexpr double kCacheSlack = 0.1;

}  // namespace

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
  }
  // A cube can touch the capsule only if its centre is within its half diagonal plus the reach.
  for (const ContactBox& box : cache->boxes) {
    const double limit = radius + margin + 0.8660254037844386 * box.size;
    if (PointSegmentDistance(box.centre, a, b) <= limit) boxes->push_back(box);
  }
}

}  // namespace marsupial::sim
