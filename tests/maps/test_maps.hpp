// Helpers shared by the maps tests: shared-data paths and tiny maps built in code.
#pragma once

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "marsupial/maps/occupancy_map.hpp"
#include "marsupial/mission/box.hpp"

namespace marsupial::maps::test {

/// A file in the shared evaluation maps folder.
inline std::filesystem::path SharedMap(const std::string& name) {
  return std::filesystem::path(MARSUPIAL_SHARED_DATA_DIR) / "maps" / name;
}

/// A fresh scratch folder under the build tree.
inline std::filesystem::path ScratchDir(const std::string& name) {
  const auto dir = std::filesystem::path(MARSUPIAL_BINARY_DIR) / "test_scratch" / "maps" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// Exact distance from p to the cube of edge `size` centred at c.
inline double CubeDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& c, double size) {
  return ((p - c).cwiseAbs().array() - 0.5 * size).cwiseMax(0.0).matrix().norm();
}

/// Occupied finest voxel centres of a map, for brute-force checks.
inline std::vector<Eigen::Vector3d> OccupiedCentres(const OccupancyMap& map) {
  std::vector<Eigen::Vector3d> centres;
  map.ForEachOccupiedVoxel(Box{Eigen::Vector3d::Constant(-1e3), Eigen::Vector3d::Constant(1e3)},
                           [&](const Eigen::Vector3d& c, double) { centres.push_back(c); });
  return centres;
}

/// Brute-force distance from p to the nearest of the voxel cubes.
inline double BruteDistance(const Eigen::Vector3d& p,
                            const std::vector<Eigen::Vector3d>& centres,
                            double size) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& c : centres) best = std::min(best, CubeDistance(p, c, size));
  return best;
}

/// A 2 x 2 m floor (two voxels thick, top at z = 0), a 1 m pillar and a table 0.3 m high.
inline OccupancyMap FloorWithPillarAndTable() {
  std::vector<Eigen::Vector3d> occupied;
  for (double x = -0.95; x < 1.0; x += 0.1) {
    for (double y = -0.95; y < 1.0; y += 0.1) {
      occupied.emplace_back(x, y, -0.05);
      occupied.emplace_back(x, y, -0.15);
    }
  }
  for (double z = 0.05; z < 1.0; z += 0.1) occupied.emplace_back(0.55, 0.55, z);  // pillar
  occupied.emplace_back(-0.55, -0.55, 0.25);                                      // table top
  return OccupancyMap::FromVoxels(0.1, occupied);
}

}  // namespace marsupial::maps::test
