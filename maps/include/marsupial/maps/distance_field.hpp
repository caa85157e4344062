// DistanceField: exact Euclidean distances to occupied voxel surfaces over a box, interpolated.
#pragma once

#include <cstddef>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "marsupial/maps/box.hpp"
#include "marsupial/maps/occupancy_map.hpp"

namespace marsupial::maps {

/// How a distance field is built.
struct DistanceFieldOptions {
  double margin = 1.0;  ///< Grid extends this far beyond the box on every side [m], >= 0.
  /// Distances are clamped to this [m], > 0; infinity keeps them all.
  double max_distance = std::numeric_limits<double>::infinity();
  double resolution = 0.0;  ///< Grid spacing [m], >= 0; 0 takes the map's resolution.
  /// Throws InputError when an option is out of range.
  void Validate() const;
};

/// Euclidean distance [m] from grid nodes to the nearest occupied voxel cube's surface (0 inside
/// occupied voxels), computed exactly at the nodes by a separable linear-time transform
/// (Felzenszwalb and Huttenlocher 2012, "Distance transforms of sampled functions") and
/// interpolated trilinearly between them. Grid nodes sit on the map's voxel centres.
/// Outside the grid the answer is the distance at the nearest grid point plus the distance to it
/// (an upper bound of the true distance, continuous across the grid's boundary).
class DistanceField {
 public:
  /// Builds the field over `box` grown by options.margin; obstacles are map's occupied voxels
  /// (and unknown ones when map.options().unknown is kOccupied). Throws InputError for bad
  /// options or an empty box.
  static DistanceField Build(const OccupancyMap& map,
                             const Box& box,
                             const DistanceFieldOptions& options = {});

  DistanceField() = default;

  /// Trilinearly interpolated distance at `p` [m].
  double Distance(const Eigen::Vector3d& p) const;
  /// The same, with the gradient of the interpolant (zero where the field is flat).
  double Distance(const Eigen::Vector3d& p, Eigen::Vector3d* gradient) const;
  /// The exact value stored at node (i, j, k) [m].
  double NodeDistance(int i, int j, int k) const {
    return data_[static_cast<std::size_t>(i) +
                 static_cast<std::size_t>(nx_) *
                     (static_cast<std::size_t>(j) + static_cast<std::size_t>(ny_) * k)];
  }
  /// The position of node (i, j, k) [m].
  Eigen::Vector3d NodePosition(int i, int j, int k) const {
    return origin_ + resolution_ * Eigen::Vector3d(i, j, k);
  }

  /// The region the grid covers: from the first to the last node [m].
  const Box& bounds() const { return bounds_; }
  double resolution() const { return resolution_; }
  double max_distance() const { return max_distance_; }
  Eigen::Vector3i dimensions() const { return {nx_, ny_, nz_}; }
  std::size_t node_count() const { return data_.size(); }
  /// Bytes held by the grid.
  std::size_t memory_bytes() const { return data_.size() * sizeof(float); }

 private:
  double Interpolate(const Eigen::Vector3d& p, Eigen::Vector3d* gradient) const;

  std::vector<float> data_;  // x fastest, then y, then z.
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  Box bounds_;
  double resolution_ = 1.0;
  double inverse_resolution_ = 1.0;
  double max_distance_ = std::numeric_limits<double>::infinity();
  int nx_ = 0;
  int ny_ = 0;
  int nz_ = 0;
};

}  // namespace marsupial::maps
