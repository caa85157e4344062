// VoxelIndex: the occupied voxel cubes of a region in (x, y) buckets, for exact body distances.
#pragma once

#include <limits>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "marsupial/maps/occupancy_map.hpp"
#include "marsupial/mission/box.hpp"

namespace marsupial::maps {

/// Exact distances from upright boxes (a rectangle of any heading swept over a height interval,
/// as the UGV body) to the occupied finest voxels of a map inside a region. The squared distance
/// between two such prisms is the squared distance of their (x, y) shapes plus that of their
/// height intervals, and the (x, y) distance of two convex quadrilaterals is 0 when a separating
/// axis test finds them overlapping, else the least vertex-to-edge distance.
class VoxelIndex {
 public:
  /// Collects the occupied voxels of `map` meeting `region` into buckets `bucket` [m] wide.
  VoxelIndex(const OccupancyMap& map, const Box& region, double bucket = 0.5);

  /// Distance [m] from the box of edge lengths `size` centred at `centre` with heading `yaw`
  /// about z (its faces upright) to the nearest collected voxel, 0 when they overlap; `cap`
  /// when nothing is nearer than `cap` [m]. Voxels outside the region are not seen, nor those
  /// whose top is at or below `floor_z` (within kFloorTolerance): for the UGV body, the floor it
  /// stands on and the layers under it are no obstacle.
  double UprightBoxClearance(const Eigen::Vector3d& centre,
                             double yaw,
                             const Eigen::Vector3d& size,
                             double cap,
                             double floor_z = -std::numeric_limits<double>::infinity()) const;

  /// A voxel top this little above the floor still counts as at the floor [m].
  static constexpr double kFloorTolerance = 1e-3;

  std::size_t voxel_count() const { return count_; }

 private:
  struct Cube {
    Eigen::Vector3d lo;
    Eigen::Vector3d hi;
  };
  std::vector<std::vector<Cube>> buckets_;  // x fastest
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  double bucket_ = 0.5;
  int nx_ = 0;
  int ny_ = 0;
  std::size_t count_ = 0;
};

}  // namespace marsupial::maps
