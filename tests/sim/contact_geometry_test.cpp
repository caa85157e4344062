// Tests of what the tether can touch: the map's voxels and obstacles that only an obstacles file
// holds, each cube once.
#include "contact_geometry.hpp"

#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include "marsupial/maps/occupancy_map.hpp"
#include "marsupial/maps/world.hpp"
#include "marsupial/sim/model.hpp"

namespace marsupial::sim {
namespace {

using Eigen::Vector3d;

constexpr double kResolution = 0.1;

// Centres of a floor of cubes over [0, 2] x [0, 2] at z in [0, 0.1].
std::vector<Vector3d> Floor() {
  std::vector<Vector3d> centres;
  for (int ix = 0; ix < 20; ++ix) {
    for (int iy = 0; iy < 20; ++iy) centres.emplace_back((ix + 0.5) * 0.1, (iy + 0.5) * 0.1, 0.05);
  }
  return centres;
}

// Centres of a 3 x 3 x 3 block of cubes over [1, 1.3] x [1, 1.3] x [0.5, 0.8].
std::vector<Vector3d> Block() {
  std::vector<Vector3d> centres;
  for (int ix = 0; ix < 3; ++ix) {
    for (int iy = 0; iy < 3; ++iy) {
      for (int iz = 0; iz < 3; ++iz) {
        centres.emplace_back(1.05 + 0.1 * ix, 1.05 + 0.1 * iy, 0.55 + 0.1 * iz);
      }
    }
  }
  return centres;
}

Box Workspace() {
  Box workspace;
  workspace.min = Vector3d(0.0, 0.0, 0.0);
  workspace.max = Vector3d(2.0, 2.0, 1.5);
  return workspace;
}

// The cubes BoxesNear returns for a capsule through the block, with a generous margin.
std::vector<ContactBox> NearBlock(const maps::World& world) {
  const Model model = MakeModel(RobotConfig{}, TetherConfig{}, SimConfig{}, &world);
  const ContactGeometry geometry(model);
  ContactCache cache;
  std::vector<ContactBox> boxes;
  geometry.BoxesNear(
      Vector3d(0.8, 1.15, 0.65), Vector3d(1.5, 1.15, 0.65), 0.01, 0.2, &cache, &boxes);
  return boxes;
}

TEST(ContactGeometry, ObstaclesOnlyInTheObstaclesFileAreTouched) {
  std::vector<Vector3d> obstacles = Block();
  maps::World world = maps::MakeWorld(maps::OccupancyMap::FromVoxels(kResolution, Floor()),
                                      maps::OccupancyMap::FromVoxels(kResolution, obstacles),
                                      std::nullopt,
                                      Workspace());
  // The capsule runs through the block 0.55 m above the floor's top, beyond its 0.3 m reach of
  // any floor cube, so the cubes near it are the block's 27.
  EXPECT_EQ(NearBlock(world).size(), 27U);
}

TEST(ContactGeometry, ObstaclesInTheMapAreTouchedOnce) {
  std::vector<Vector3d> map = Floor();
  const std::vector<Vector3d> block = Block();
  map.insert(map.end(), block.begin(), block.end());
  maps::World world = maps::MakeWorld(maps::OccupancyMap::FromVoxels(kResolution, map),
                                      maps::OccupancyMap::FromVoxels(kResolution, block),
                                      std::nullopt,
                                      Workspace());
  EXPECT_EQ(NearBlock(world).size(), 27U);
}

}  // namespace
}  // namespace marsupial::sim
