// Clearance queries: exact voxel-cube distances, polyline minima and FCL shape queries.
#include "marsupial/maps/clearance.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <limits>

#include <fcl/geometry/octree/octree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/distance.h>

#include "occupancy_map_impl.hpp"

namespace marsupial::maps {
namespace {

// Squared distance from p to the box [lo, hi].
double PointBoxSquared(const Eigen::Vector3d& p,
                       const Eigen::Vector3d& lo,
                       const Eigen::Vector3d& hi) {
  const Eigen::Vector3d d = (lo - p).cwiseMax(p - hi).cwiseMax(0.0);
  return d.squaredNorm();
}

// Squared distance from the segment a + t (b - a), t in [0, 1], to the box [lo, hi]. The squared
// distance is convex and piecewise quadratic in t, with pieces bounded by the parameters where
// the segment crosses a face plane; each piece's minimum is found in closed form.
double SegmentBoxSquared(const Eigen::Vector3d& a,
                         const Eigen::Vector3d& b,
                         const Eigen::Vector3d& lo,
                         const Eigen::Vector3d& hi) {
  const Eigen::Vector3d d = b - a;
  std::array<double, 8> ts{};
  int count = 0;
  ts[count++] = 0.0;
  ts[count++] = 1.0;
  for (int k = 0; k < 3; ++k) {
    if (d[k] == 0.0) continue;
    for (const double plane : {lo[k], hi[k]}) {
      const double t = (plane - a[k]) / d[k];
      if (t > 0.0 && t < 1.0) ts[count++] = t;
    }
  }
  for (int i = 1; i < count; ++i) {
    for (int j = i; j > 0 && ts[j - 1] > ts[j]; --j) std::swap(ts[j - 1], ts[j]);
  }
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < count; ++i) best = std::min(best, PointBoxSquared(a + ts[i] * d, lo, hi));
  for (int i = 0; i + 1 < count; ++i) {
    const double t0 = ts[i];
    const double t1 = ts[i + 1];
    if (t1 <= t0) continue;
    const Eigen::Vector3d mid = a + 0.5 * (t0 + t1) * d;
    double num = 0.0;
    double den = 0.0;
    for (int k = 0; k < 3; ++k) {
      double r0 = 0.0;
      if (mid[k] < lo[k]) {
        r0 = a[k] - lo[k];
      } else if (mid[k] > hi[k]) {
        r0 = a[k] - hi[k];
      } else {
        continue;
      }
      num += r0 * d[k];
      den += d[k] * d[k];
    }
    if (den <= 0.0) continue;
    const double t = std::clamp(-num / den, t0, t1);
    best = std::min(best, PointBoxSquared(a + t * d, lo, hi));
  }
  return best;
}

// Calls visit(lo, hi) for each occupied leaf cube meeting `box`.
template <typename Visit>
void ForEachOccupiedCube(const OccupancyMap& map, const Box& box, Visit&& visit) {
  const octomap::OcTree& tree = *map.impl().tree;
  const double res = tree.getResolution();
  detail::ForEachLeafMeeting(
      tree,
      detail::KeysMeeting(box, res),
      [&](const octomap::OcTreeNode* node, const std::array<int, 3>& lower, int size) {
        if (!tree.isNodeOccupied(node)) return;
        const Eigen::Vector3d lo((lower[0] - detail::kKeyOffset) * res,
                                 (lower[1] - detail::kKeyOffset) * res,
                                 (lower[2] - detail::kKeyOffset) * res);
        visit(lo, Eigen::Vector3d(lo + Eigen::Vector3d::Constant(size * res)));
      });
}

}  // namespace

double ExactPointClearance(const OccupancyMap& map, const Eigen::Vector3d& p, double max_distance) {
  double best = max_distance * max_distance;
  ForEachOccupiedCube(map,
                      Box{p, p}.Inflated(max_distance),
                      [&](const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
                        best = std::min(best, PointBoxSquared(p, lo, hi));
                      });
  return std::sqrt(best);
}

double ExactSegmentClearance(const OccupancyMap& map,
                             const Eigen::Vector3d& a,
                             const Eigen::Vector3d& b,
                             double max_distance) {
  double best = max_distance * max_distance;
  const Box around = Box{a.cwiseMin(b), a.cwiseMax(b)}.Inflated(max_distance);
  const Eigen::Vector3d mid = 0.5 * (a + b);
  const double half_length = 0.5 * (b - a).norm();
  ForEachOccupiedCube(map, around, [&](const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
    // Skip cubes that cannot beat the best so far.
    const double reach = std::sqrt(PointBoxSquared(mid, lo, hi)) - half_length;
    if (reach > 0.0 && reach * reach >= best) return;
    best = std::min(best, SegmentBoxSquared(a, b, lo, hi));
  });
  return std::sqrt(best);
}

PolylineClearance FieldPolylineClearance(const DistanceField& field,
                                         const std::vector<Eigen::Vector3d>& points) {
  assert(!points.empty());
  PolylineClearance result;
  result.distance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double d = field.Distance(points[i]);
    if (d < result.distance) result = {d, i, points[i]};
  }
  return result;
}

PolylineClearance ExactPolylineClearance(const OccupancyMap& map,
                                         const std::vector<Eigen::Vector3d>& points,
                                         double max_distance) {
  assert(!points.empty());
  PolylineClearance result{max_distance, 0, points.front()};
  if (points.size() == 1) {
    result.distance = ExactPointClearance(map, points.front(), max_distance);
    return result;
  }
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const double d = ExactSegmentClearance(map, points[i], points[i + 1], result.distance);
    if (d < result.distance) {
      result.distance = d;
      result.index = i;
      // The nearest point of this segment to the obstacles, to within 1/64 of its length.
      double best = std::numeric_limits<double>::infinity();
      for (int s = 0; s <= 64; ++s) {
        const Eigen::Vector3d p = points[i] + (points[i + 1] - points[i]) * (s / 64.0);
        const double ds = ExactPointClearance(map, p, d + (points[i + 1] - points[i]).norm());
        if (ds < best) {
          best = ds;
          result.point = p;
        }
      }
    }
  }
  return result;
}

struct CollisionChecker::Impl {
  std::shared_ptr<const octomap::OcTree> octree;
  std::shared_ptr<fcl::OcTree<double>> geometry;
  std::unique_ptr<fcl::CollisionObject<double>> object;

  ShapeClearance Query(const std::shared_ptr<fcl::CollisionGeometry<double>>& shape,
                       const fcl::Transform3<double>& X_WS,
                       double max_distance) const {
    ShapeClearance result;
    result.distance = max_distance;
    if (!object) return result;
    fcl::CollisionObject<double> shape_object(shape, X_WS);
    fcl::CollisionRequest<double> collision_request;
    fcl::CollisionResult<double> collision_result;
    fcl::collide(object.get(), &shape_object, collision_request, collision_result);
    if (collision_result.isCollision()) {
      result.collides = true;
      result.distance = 0.0;
      if (collision_result.numContacts() > 0) {
        result.p_obstacle = collision_result.getContact(0).pos;
        result.p_shape = result.p_obstacle;
      }
      return result;
    }
    fcl::DistanceRequest<double> distance_request(true);
    fcl::DistanceResult<double> distance_result;
    fcl::distance(object.get(), &shape_object, distance_request, distance_result);
    if (distance_result.min_distance < max_distance) {
      result.distance = std::max(0.0, distance_result.min_distance);
      result.p_obstacle = distance_result.nearest_points[0];
      result.p_shape = distance_result.nearest_points[1];
    }
    return result;
  }
};

CollisionChecker::CollisionChecker(const OccupancyMap& obstacles)
    : impl_(std::make_unique<Impl>()) {
  impl_->octree = obstacles.impl().tree;
  if (impl_->octree->getRoot() == nullptr) return;
  impl_->geometry = std::make_shared<fcl::OcTree<double>>(impl_->octree);
  impl_->object = std::make_unique<fcl::CollisionObject<double>>(impl_->geometry);
}

CollisionChecker::CollisionChecker(CollisionChecker&&) noexcept = default;
CollisionChecker& CollisionChecker::operator=(CollisionChecker&&) noexcept = default;
CollisionChecker::~CollisionChecker() = default;

ShapeClearance CollisionChecker::Sphere(const Eigen::Vector3d& centre,
                                        double radius,
                                        double max_distance) const {
  fcl::Transform3<double> X_WS = fcl::Transform3<double>::Identity();
  X_WS.translation() = centre;
  return impl_->Query(std::make_shared<fcl::Sphere<double>>(radius), X_WS, max_distance);
}

ShapeClearance CollisionChecker::Box(const Eigen::Isometry3d& X_WB,
                                     const Eigen::Vector3d& size,
                                     double max_distance) const {
  fcl::Transform3<double> X_WS = fcl::Transform3<double>::Identity();
  X_WS.linear() = X_WB.linear();
  X_WS.translation() = X_WB.translation();
  return impl_->Query(std::make_shared<fcl::Box<double>>(size), X_WS, max_distance);
}

ShapeClearance CollisionChecker::Capsule(const Eigen::Vector3d& a,
                                         const Eigen::Vector3d& b,
                                         double radius,
                                         double max_distance) const {
  const Eigen::Vector3d axis = b - a;
  const double length = axis.norm();
  if (length <= 1e-12) return Sphere(a, radius, max_distance);
  fcl::Transform3<double> X_WS = fcl::Transform3<double>::Identity();
  X_WS.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis / length)
                      .toRotationMatrix();
  X_WS.translation() = 0.5 * (a + b);
  return impl_->Query(std::make_shared<fcl::Capsule<double>>(radius, length), X_WS, max_distance);
}

}  // namespace marsupial::maps
