// Built-in worlds: procedural scenes written as real OctoMap files, so a default run needs no data.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "marsupial/maps/occupancy_map.hpp"
#include "marsupial/mission/box.hpp"

namespace marsupial::maps {

/// A built-in scene: its map file, workspace and a planning query.
struct BuiltinWorld {
  std::string name;
  std::string description;
  std::filesystem::path map_path;                       ///< `<dir>/<name>.bt`.
  Box workspace;                                        ///< [m].
  Eigen::Vector3d ugv_start = Eigen::Vector3d::Zero();  ///< UGV position on the ground [m].
  double ugv_start_yaw = 0.0;                           ///< [rad].
  Eigen::Vector3d uav_goal = Eigen::Vector3d::Zero();   ///< [m].
};

/// "open_field" (pillars), "corridor" (narrow corridor with an arch), "room" (room with a doorway).
std::vector<std::string> BuiltinWorldNames();
/// True when `name` is one of BuiltinWorldNames().
bool IsBuiltinWorld(const std::string& name);
/// The scene's map, built in memory (0.05 m voxels; occupied floor at z in [-0.05, 0], free
/// space above it up to the workspace top). Throws InputError for an unknown name.
OccupancyMap BuildBuiltinMap(const std::string& name);
/// Writes `<dir>/<name>.bt` unless it already exists and returns the scene. Throws InputError for
/// an unknown name, std::runtime_error when the file cannot be written.
BuiltinWorld MakeBuiltinWorld(const std::string& name, const std::filesystem::path& dir);
/// $MARSUPIAL_WORLD_DIR, else $XDG_CACHE_HOME/marsupial/worlds, else ~/.cache/marsupial/worlds.
std::filesystem::path DefaultBuiltinWorldDir();

}  // namespace marsupial::maps
