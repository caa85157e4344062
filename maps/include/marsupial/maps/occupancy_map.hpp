// OccupancyMap: an OctoMap occupancy octree loaded from .bt/.ot files, with checked input.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "marsupial/mission/box.hpp"
#include "marsupial/mission/unknown_space.hpp"

namespace marsupial::maps {

/// How a map is read and queried.
struct MapOptions {
  UnknownSpace unknown = UnknownSpace::kFree;  ///< The reference planner treated unknown as free.
  /// Throws InputError when an option is out of range.
  void Validate() const;
};

/// What `marsupial map info` prints.
struct MapInfo {
  double resolution = 0.0;             ///< Finest voxel edge [m].
  std::size_t occupied_leaves = 0;     ///< Occupied leaves (of any size) in the tree.
  std::size_t free_leaves = 0;         ///< Free leaves (of any size) in the tree.
  Box occupied_bounds = Box::Empty();  ///< Bounding box of the occupied voxels' cubes [m].
  Box known_bounds = Box::Empty();     ///< Bounding box of all known (occupied or free) cubes [m].
  double occupied_volume = 0.0;        ///< [m^3].
  double free_volume = 0.0;            ///< [m^3].
};

/// An occupancy octree (OctoMap) with occupied, free and unknown space. Move-only.
class OccupancyMap {
 public:
  /// What a point of space is known to be.
  enum class Cell { kFree, kOccupied, kUnknown };

  /// Reads a .bt (binary) or .ot (full) OctoMap file; validates the header and the whole bit
  /// stream first, so no file can crash the reader. Throws InputError (source = path, field
  /// "file", "header" or "data") for a missing file, a non-octree, truncated or corrupt data,
  /// or a map with no occupied voxel.
  static OccupancyMap Load(const std::filesystem::path& path, const MapOptions& options = {});
  /// The same checks and reading over a file's contents in memory; `source` names them in errors.
  static OccupancyMap FromBytes(const std::string& bytes,
                                const std::string& source,
                                const MapOptions& options = {});
  /// A map from the centres of finest voxels [m] at `resolution` [m]; for tests and built-in
  /// worlds.
  static OccupancyMap FromVoxels(double resolution,
                                 const std::vector<Eigen::Vector3d>& occupied_centres,
                                 const std::vector<Eigen::Vector3d>& free_centres = {},
                                 const MapOptions& options = {});
  /// An empty map (all unknown) at `resolution` [m], filled by SetOccupied / SetFree.
  static OccupancyMap Empty(double resolution, const MapOptions& options = {});

  OccupancyMap(OccupancyMap&&) noexcept;
  OccupancyMap& operator=(OccupancyMap&&) noexcept;
  ~OccupancyMap();
  /// A deep copy.
  OccupancyMap Clone() const;

  /// Finest voxel edge [m].
  double resolution() const;
  const MapOptions& options() const;
  /// Leaf counts and bounding boxes (walks the tree).
  MapInfo Info() const;

  /// Occupied, free or unknown at `p` [m].
  Cell Query(const Eigen::Vector3d& p) const;
  /// Occupied, or unknown when options().unknown is kOccupied.
  bool IsOccupied(const Eigen::Vector3d& p) const;
  /// The centre of the finest voxel holding `p` [m].
  Eigen::Vector3d VoxelCentre(const Eigen::Vector3d& p) const;

  /// Calls `visit(centre, size)` for every occupied finest-resolution voxel whose cube meets
  /// `box`; coarser leaves are expanded into finest voxels.
  void ForEachOccupiedVoxel(
      const Box& box,
      const std::function<void(const Eigen::Vector3d& centre, double size)>& visit) const;
  /// The same for free (known, not occupied) voxels.
  void ForEachFreeVoxel(
      const Box& box,
      const std::function<void(const Eigen::Vector3d& centre, double size)>& visit) const;
  /// Calls `visit(centre, size)` for every occupied leaf (not expanded) of the whole tree.
  void ForEachOccupiedLeaf(
      const std::function<void(const Eigen::Vector3d& centre, double size)>& visit) const;

  /// Marks the finest voxel holding `p` occupied / free.
  void SetOccupied(const Eigen::Vector3d& p);
  void SetFree(const Eigen::Vector3d& p);
  /// Merges equal children into their parent (smaller files, same content).
  void Prune();

  /// Writes a .bt file (occupied/free bits, OctoMap's binary format) atomically.
  /// Throws std::runtime_error naming the path when it cannot be written.
  void Save(const std::filesystem::path& path) const;

  struct Impl;
  /// The octree inside (maps/src only).
  const Impl& impl() const { return *impl_; }

 private:
  explicit OccupancyMap(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

/// True when every occupied voxel of `inner` is occupied in `outer` (same resolution).
bool OccupiedWithin(const OccupancyMap& inner, const OccupancyMap& outer);

}  // namespace marsupial::maps
