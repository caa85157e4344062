// WriteWallMap, WriteWallScenario: a small world with a wall, written for the planning commands.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "marsupial/maps/occupancy_map.hpp"

namespace marsupial::testing {

// Floor (top at z = 0) over [-4, 4] x [-3, 3] and a wall x in [0, 0.3] across it up to
// `wall_height` [m] (0.1 m voxels): the UGV cannot cross it, the UAV and tether must go over.
inline std::filesystem::path WriteWallMap(const std::filesystem::path& path, double wall_height) {
  std::vector<Eigen::Vector3d> occupied;
  for (double x = -3.95; x < 4.0; x += 0.1) {
    for (double y = -2.95; y < 3.0; y += 0.1) {
      occupied.emplace_back(x, y, -0.05);
      if (x > 0.0 && x < 0.3) {
        for (double z = 0.05; z < wall_height; z += 0.1) occupied.emplace_back(x, y, z);
      }
    }
  }
  maps::OccupancyMap::FromVoxels(0.1, occupied).Save(path);
  return path;
}

// A scenario on `map`: the UGV at (-2.5, 0), the UAV's goal `goal` ("[x, y, z]"), an iteration
// stop (deterministic) within `time_limit_s`.
inline std::filesystem::path WriteWallScenario(const std::filesystem::path& path,
                                               const std::filesystem::path& map,
                                               const std::string& goal,
                                               double time_limit_s = 20.0) {
  std::ofstream out(path);
  // The wall is as high as the outlet: robust lengths leave no tether over it (docs/planner.md).
  out << "map: {path: " << map.string() << "}\n"
      << "workspace: {min: [-4, -3, 0], max: [4, 3, 5]}\n"
      << "start: {ugv_position: [-2.5, 0], ugv_yaw: 0}\n"
      << "goal: {uav_position: " << goal << "}\n"
      << "planner: {stop_rule: iterations, iterations: 1500, robust_lengths: false, time_limit: "
      << time_limit_s << "}\n"
      << "seed: 3\n";
  return path;
}

}  // namespace marsupial::testing
