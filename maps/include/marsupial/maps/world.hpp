// World: the map, its obstacles, distance field, ground and workspace that every stage shares.
#pragma once

#include <filesystem>
#include <optional>

#include "marsupial/maps/clearance.hpp"
#include "marsupial/maps/distance_field.hpp"
#include "marsupial/maps/drivable_ground.hpp"
#include "marsupial/maps/occupancy_map.hpp"
#include "marsupial/maps/voxel_index.hpp"
#include "marsupial/mission/box.hpp"

namespace marsupial::maps {

/// How a World is built.
struct WorldOptions {
  MapOptions map;
  DistanceFieldOptions field;
  GroundOptions ground;
  /// Throws InputError when an option is out of range.
  void Validate() const;
};

/// Everything the planner, the simulator and the evaluator know about the world; built once and
/// shared read-only. Clearances of the UAV, the tether and the UGV body are measured against
/// `obstacles` (the map without the ground), never against the ground the UGV drives on.
struct World {
  OccupancyMap map;  ///< The full map (ground included).
  /// The map without the ground; derived with unknown space as free, it holds the occupied
  /// voxels alone (its free space reads as unknown).
  OccupancyMap obstacles;
  DistanceField field;         ///< Distances to `obstacles` over `workspace`.
  Ground ground;               ///< Where the UGV may drive.
  Box workspace;               ///< Where the robots may go [m].
  CollisionChecker collision;  ///< Exact shape queries against `obstacles`.
  /// The voxels of `obstacles` within kVoxelMargin of the workspace, for exact body distances.
  VoxelIndex voxels;
  /// Every obstacle voxel is occupied in `map` too (false when an obstacles file holds more).
  bool obstacles_in_map = true;

  static constexpr double kVoxelMargin = 2.0;  ///< [m].
};

/// Loads `map_path` and, beside it, `<stem>_obstacles.bt` and `<stem>_traversability.bt` when they
/// exist (else the ground is derived and the obstacles are the map without it), and builds the
/// distance field over `workspace`. Throws InputError for bad files or options.
World LoadWorld(const std::filesystem::path& map_path,
                const Box& workspace,
                const WorldOptions& options = {});

/// The same from maps in memory.
World MakeWorld(OccupancyMap map,
                std::optional<OccupancyMap> obstacles,
                std::optional<OccupancyMap> traversability,
                const Box& workspace,
                const WorldOptions& options = {});

/// Flat ground at z = 0 over the workspace and no obstacles, on a grid of `resolution` [m].
World MakeFlatWorld(const Box& workspace,
                    double resolution = 0.05,
                    const WorldOptions& options = {});

/// `<stem>_obstacles.bt` and `<stem>_traversability.bt` beside `map_path`.
std::filesystem::path ObstaclesPathFor(const std::filesystem::path& map_path);
std::filesystem::path TraversabilityPathFor(const std::filesystem::path& map_path);

}  // namespace marsupial::maps
