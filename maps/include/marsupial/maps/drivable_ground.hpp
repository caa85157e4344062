// Ground: the surface the UGV drives on, as surface heights per (x, y) column.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "marsupial/maps/occupancy_map.hpp"
#include "marsupial/mission/box.hpp"

namespace marsupial::maps {

/// How the ground is derived from a map that has no traversability companion.
struct GroundOptions {
  double ugv_height = 0.5;  ///< Headroom free of occupied voxels needed above the surface [m], > 0.
  double max_step = 0.1;    ///< Largest height change between neighbouring columns [m], >= 0.
  /// Throws InputError when an option is out of range.
  void Validate() const;
};

/// Where a Ground came from.
enum class GroundSource { kTraversabilityMap, kDerived };

/// Drivable surface cells on the map's (x, y) grid; a column may hold several levels (a floor
/// under a bridge). Heights are the top faces of the surface voxels [m].
class Ground {
 public:
  /// Every occupied voxel of a traversability map (`<map>_traversability.bt`) is a surface cell;
  /// per column, only the tops of vertical runs count. options.max_step sets HeightBelow's slack.
  static Ground FromTraversabilityMap(const OccupancyMap& traversability,
                                      const GroundOptions& options = {});
  /// Derived from a full map: per column, the top of the lowest run of occupied voxels with
  /// options.ugv_height of non-occupied space above it; then only the largest region connected
  /// through neighbouring columns whose heights differ by at most options.max_step is kept.
  static Ground Derive(const OccupancyMap& map, const GroundOptions& options = {});

  Ground() = default;

  /// The highest surface at (x, y) [m], or nullopt where there is none.
  std::optional<double> HeightAt(double x, double y) const;
  /// The lowest surface at (x, y) [m], or nullopt where there is none.
  std::optional<double> LowestAt(double x, double y) const;
  /// The highest surface at (x, y) no higher than z + max_step [m] (the level a UGV at height z
  /// stands on), or nullopt.
  std::optional<double> HeightBelow(double x, double y, double z) const;
  /// True when (x, y) has a surface.
  bool IsDrivable(double x, double y) const;
  /// A uniformly random point on the surface (x, y inside a surface cell, z its height) [m].
  /// Precondition: !empty().
  Eigen::Vector3d SampleDrivable(std::mt19937_64& rng) const;

  bool empty() const { return cells_.empty(); }
  /// Number of surface cells (all levels).
  std::size_t cell_count() const { return cells_.size(); }
  double resolution() const { return resolution_; }
  GroundSource source() const { return source_; }
  /// Bounding box of the surface cells' top faces (z min..max of the heights) [m].
  const Box& bounds() const { return bounds_; }
  /// A flat surface at height z [m] over `box`'s (x, y) extent, on a grid of `resolution` [m].
  static Ground Flat(const Box& box, double z, double resolution);

  /// The surface voxels' centres [m], one per surface cell.
  std::vector<Eigen::Vector3d> SurfaceVoxelCentres() const;

 private:
  struct Cell {
    std::int32_t ix = 0;
    std::int32_t iy = 0;
    float height = 0.0f;  // top face [m]
  };
  void Index();
  const Cell* FindColumn(double x, double y, std::size_t* count) const;

  std::vector<Cell> cells_;  // sorted by (iy, ix, height)
  // Column lookup: a dense (x, y) grid over bounds_ of first-cell indices, -1 when empty.
  std::vector<std::int32_t> column_first_;
  std::vector<std::uint16_t> column_count_;
  std::int32_t ix0_ = 0;
  std::int32_t iy0_ = 0;
  std::int32_t nx_ = 0;
  std::int32_t ny_ = 0;
  double resolution_ = 0.0;
  double max_step_ = 0.1;
  Box bounds_ = Box::Empty();
  GroundSource source_ = GroundSource::kDerived;
};

/// The map without the ground: for every surface cell, the run of occupied voxels from its top
/// down is removed, and so is ground noise: every occupied voxel whose vertical run lies within
/// `noise_height` [m] above or below the top face of a surface cell within `noise_radius` [m] of
/// its column (isolated returns of a scanned floor, lower than a UGV's ground gap; the feet of
/// taller things stay). Used when no `<map>_obstacles.bt` is given. With unknown space as free
/// the result holds the remaining occupied voxels alone; else it is the map with those removed
/// made free.
OccupancyMap WithoutGround(const OccupancyMap& map,
                           const Ground& ground,
                           double noise_height = 0.1,
                           double noise_radius = 0.25);

}  // namespace marsupial::maps
