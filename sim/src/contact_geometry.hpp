// ContactGeometry: what the tether can touch: a ground plane and the map's occupied voxel cubes.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "marsupial/maps/occupancy_map.hpp"
#include "marsupial/sim/model.hpp"

namespace marsupial::sim {

/// An occupied voxel cube.
struct ContactBox {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  ///< [m].
  double size = 0.0;                                 ///< Edge length [m].
  /// Faces whose neighbouring voxel is occupied too, bit 2k towards -axis k and 2k + 1 towards
  /// +axis k: such a face and its edges lie inside the obstacles, not on their surface.
  std::uint8_t covered = 0;

  /// Whether face `face` (2k towards -axis k, 2k + 1 towards +axis k) is covered.
  bool Covered(int face) const { return ((covered >> face) & 1U) != 0; }
};

/// A cache of the voxels around one moving capsule: refilled only when the capsule leaves the
/// region it was filled for.
struct ContactCache {
  Eigen::Vector3d min = Eigen::Vector3d::Constant(1.0);
  Eigen::Vector3d max = Eigen::Vector3d::Zero();  ///< Empty region until first filled.
  std::vector<ContactBox> boxes;
};

/// The ground plane (flat worlds), or the occupied voxels of the model's map (ground included)
/// and of its obstacles where they are not in the map (an explicit obstacles file).
class ContactGeometry {
 public:
  explicit ContactGeometry(const Model& model);

  /// Height of the ground plane [m], or nothing (map worlds and the hanging scene).
  std::optional<double> plane_z() const { return plane_z_; }
  /// Coulomb friction coefficient of every contact.
  double friction() const { return friction_; }
  bool has_map() const { return map_ != nullptr; }
  /// The voxel cubes that come within `margin` [m] of the capsule around [a, b] of radius r;
  /// `cache` keeps the voxels of a region around the capsule between calls.
  void BoxesNear(const Eigen::Vector3d& a,
                 const Eigen::Vector3d& b,
                 double radius,
                 double margin,
                 ContactCache* cache,
                 std::vector<ContactBox>* boxes) const;

 private:
  void MarkCovered(const ContactCache& region, std::vector<ContactBox>* boxes) const;

  const maps::OccupancyMap* map_ = nullptr;    // The world's map, when there is one.
  const maps::OccupancyMap* extra_ = nullptr;  // Its obstacles, when not all in the map.
  std::optional<double> plane_z_;
  double friction_ = 0.5;
};

/// Distance from point p to the segment [a, b] [m].
double PointSegmentDistance(const Eigen::Vector3d& p,
                            const Eigen::Vector3d& a,
                            const Eigen::Vector3d& b);

}  // namespace marsupial::sim
