// Clearance queries: exact distances from points, segments, polylines and footprints to obstacles.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "marsupial/maps/distance_field.hpp"
#include "marsupial/maps/occupancy_map.hpp"

namespace marsupial::maps {

/// Exact distance [m] from `p` to the nearest occupied voxel cube of `map` (0 inside one),
/// searching only within `max_distance` [m]; returns max_distance when nothing is nearer.
double ExactPointClearance(const OccupancyMap& map, const Eigen::Vector3d& p, double max_distance);
/// Exact distance [m] from the segment [a, b] to the nearest occupied voxel cube, capped at
/// `max_distance` as above.
double ExactSegmentClearance(const OccupancyMap& map,
                             const Eigen::Vector3d& a,
                             const Eigen::Vector3d& b,
                             double max_distance);

/// The smallest clearance along a polyline and where it is.
struct PolylineClearance {
  double distance = 0.0;  ///< [m].
  std::size_t index = 0;  ///< Point (field) or segment start (exact) where it occurs.
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< The point where it occurs [m].
};
/// Minimum of the interpolated field over the points (a sampled catenary). Precondition: points
/// not empty.
PolylineClearance FieldPolylineClearance(const DistanceField& field,
                                         const std::vector<Eigen::Vector3d>& points);
/// Exact minimum over the polyline's segments (a single point when there is one), capped at
/// `max_distance` [m]. Precondition: points not empty.
PolylineClearance ExactPolylineClearance(const OccupancyMap& map,
                                         const std::vector<Eigen::Vector3d>& points,
                                         double max_distance);

/// A clearance between a shape and the obstacles, from FCL.
struct ShapeClearance {
  bool collides = false;  ///< The shape overlaps an occupied voxel.
  double distance = 0.0;  ///< Separation [m] when not colliding (capped at max_distance), else 0.
  Eigen::Vector3d p_shape = Eigen::Vector3d::Zero();     ///< Nearest point on the shape [m].
  Eigen::Vector3d p_obstacle = Eigen::Vector3d::Zero();  ///< Nearest obstacle point [m].
};

/// Exact shape-against-octree queries (FCL 0.7 on the occupied leaves' cubes; unknown space is
/// not an obstacle here). Shares the map's octree, so it stays valid when the map is moved.
class CollisionChecker {
 public:
  explicit CollisionChecker(const OccupancyMap& obstacles);
  CollisionChecker(CollisionChecker&&) noexcept;
  CollisionChecker& operator=(CollisionChecker&&) noexcept;
  ~CollisionChecker();

  /// A sphere of `radius` [m] at `centre` [m].
  ShapeClearance Sphere(const Eigen::Vector3d& centre, double radius, double max_distance) const;
  /// A box of edge lengths `size` [m] centred at X_WB (pose of box frame B in world W).
  ShapeClearance Box(const Eigen::Isometry3d& X_WB,
                     const Eigen::Vector3d& size,
                     double max_distance) const;
  /// A capsule around the segment [a, b] with `radius` [m].
  ShapeClearance Capsule(const Eigen::Vector3d& a,
                         const Eigen::Vector3d& b,
                         double radius,
                         double max_distance) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace marsupial::maps
