// DistanceField: exact Euclidean distances to occupied voxel surfaces over a box, interpolated.
#pragma once

#include <cstddef>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "marsupial/maps/occupancy_map.hpp"
#include "marsupial/mission/box.hpp"

namespace marsupial::maps {
namespace detail {

/// Memory for large grids: mapped with transparent huge pages where the system allows (fewer TLB
/// misses for the strided and random reads of the field), else from operator new.
void* AllocateGrid(std::size_t bytes);
void FreeGrid(void* memory, std::size_t bytes);

template <typename T>
struct GridAllocator {
  using value_type = T;
  GridAllocator() = default;
  template <typename U>
  // NOLINTNEXTLINE(google-explicit-constructor): allocators of T and U convert implicitly.
  GridAllocator(const GridAllocator<U>&) {}
  T* allocate(std::size_t n) { return static_cast<T*>(AllocateGrid(n * sizeof(T))); }
  void deallocate(T* p, std::size_t n) { FreeGrid(p, n * sizeof(T)); }
  template <typename U>
  bool operator==(const GridAllocator<U>&) const {
    return true;
  }
};

}  // namespace detail

/// How a distance field is built.
struct DistanceFieldOptions {
  double margin = 1.0;  ///< Grid extends this far beyond the box on every side [m], >= 0.
  /// Distances are clamped to this [m], > 0; infinity keeps them all.
  double max_distance = std::numeric_limits<double>::infinity();
  double resolution = 0.0;  ///< Grid spacing [m], >= 0; 0 takes the map's resolution.
  /// Largest grid accepted (4 bytes per node); Build throws InputError beyond it, >= 8.
  std::size_t max_nodes = 400'000'000;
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
  double Distance(const Eigen::Vector3d& p) const { return Distance(p, nullptr); }
  /// The same, with the gradient of the interpolant (zero where the field is flat) when
  /// `gradient` is not null.
  double Distance(const Eigen::Vector3d& p, Eigen::Vector3d* gradient) const {
    const double ux = (p.x() - origin_.x()) * inverse_resolution_;
    const double uy = (p.y() - origin_.y()) * inverse_resolution_;
    const double uz = (p.z() - origin_.z()) * inverse_resolution_;
    if (!(ux >= 0.0 && uy >= 0.0 && uz >= 0.0 && ux <= top_x_ && uy <= top_y_ && uz <= top_z_)) {
      return DistanceOutside(p, gradient);
    }
    return Interpolate(ux, uy, uz, gradient);
  }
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
  // Trilinear interpolation at grid coordinates (u in [0, n - 1] per axis).
  double Interpolate(double ux, double uy, double uz, Eigen::Vector3d* gradient) const {
    const int i = std::min(static_cast<int>(ux), nx_ - 2);
    const int j = std::min(static_cast<int>(uy), ny_ - 2);
    const int k = std::min(static_cast<int>(uz), nz_ - 2);
    const double tx = ux - i;
    const double ty = uy - j;
    const double tz = uz - k;
    const float* c = data_.data() + (static_cast<std::size_t>(i) + stride_y_ * j + stride_z_ * k);
    const double c000 = c[0];
    const double c100 = c[1];
    const double c010 = c[stride_y_];
    const double c110 = c[stride_y_ + 1];
    const double c001 = c[stride_z_];
    const double c101 = c[stride_z_ + 1];
    const double c011 = c[stride_z_ + stride_y_];
    const double c111 = c[stride_z_ + stride_y_ + 1];
    // Along x, then y, then z.
    const double c00 = c000 + tx * (c100 - c000);
    const double c10 = c010 + tx * (c110 - c010);
    const double c01 = c001 + tx * (c101 - c001);
    const double c11 = c011 + tx * (c111 - c011);
    const double c0 = c00 + ty * (c10 - c00);
    const double c1 = c01 + ty * (c11 - c01);
    if (gradient != nullptr) {
      const double dx0 = (c100 - c000) + ty * ((c110 - c010) - (c100 - c000));
      const double dx1 = (c101 - c001) + ty * ((c111 - c011) - (c101 - c001));
      const double dy0 = c10 - c00;
      const double dy1 = c11 - c01;
      *gradient = Eigen::Vector3d(dx0 + tz * (dx1 - dx0), dy0 + tz * (dy1 - dy0), c1 - c0) *
                  inverse_resolution_;
    }
    return c0 + tz * (c1 - c0);
  }
  // The documented answer outside the grid.
  double DistanceOutside(const Eigen::Vector3d& p, Eigen::Vector3d* gradient) const;

  std::vector<float, detail::GridAllocator<float>> data_;  // x fastest, then y, then z.
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  Box bounds_;
  double resolution_ = 1.0;
  double inverse_resolution_ = 1.0;
  double max_distance_ = std::numeric_limits<double>::infinity();
  double top_x_ = 0.0;  // n - 1 per axis, in grid coordinates
  double top_y_ = 0.0;
  double top_z_ = 0.0;
  std::size_t stride_y_ = 0;
  std::size_t stride_z_ = 0;
  int nx_ = 0;
  int ny_ = 0;
  int nz_ = 0;
};

}  // namespace marsupial::maps
