// Tests of what the tether can touch: the map's voxels and obstacles that only an obstacles file
// holds, each cube once.
#include "contact_geometry.hpp"

#include <algorithm>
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

// The cubes BoxesNear returns for a capsule through the block within `margin` [m] (generous),
// and the region it fetched into `cache`.
std::vector<ContactBox> NearBlock(const maps::World& world,
                                  double margin = 0.2,
                                  ContactCache* cache = nullptr) {
  const Model model = MakeModel(RobotConfig{}, TetherConfig{}, SimConfig{}, &world);
  const ContactGeometry geometry(model);
  ContactCache own;
  std::vector<ContactBox> boxes;
  geometry.BoxesNear(Vector3d(0.8, 1.15, 0.65),
                     Vector3d(1.5, 1.15, 0.65),
                     0.01,
                     margin,
                     cache != nullptr ? cache : &own,
                     &boxes);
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

// Whether `centres` holds a cube at `p`.
bool Holds(const std::vector<Vector3d>& centres, const Vector3d& p) {
  return std::any_of(
      centres.begin(), centres.end(), [&](const Vector3d& c) { return (c - p).norm() < 1e-9; });
}

// Every cube of the cache's region, at its border too, has its covered faces exactly where the
// voxel list holds a neighbour.
void ExpectCoveredFacesOf(const maps::World& world, const std::vector<Vector3d>& all) {
  ContactCache cache;
  NearBlock(world, 0.6, &cache);
  ASSERT_GT(cache.boxes.size(), 27U);
  for (const ContactBox& box : cache.boxes) {
    for (int bit = 0; bit < 6; ++bit) {
      Vector3d neighbour = box.centre;
      neighbour[bit / 2] += (bit % 2 == 0 ? -1.0 : 1.0) * kResolution;
      EXPECT_EQ((box.covered >> bit) & 1U, Holds(all, neighbour) ? 1U : 0U)
          << "cube at " << box.centre.transpose() << ", face " << bit;
    }
  }
}

TEST(ContactGeometry, CoveredFacesAreThoseNextToAnOccupiedCube) {
  std::vector<Vector3d> all = Floor();
  const std::vector<Vector3d> block = Block();
  all.insert(all.end(), block.begin(), block.end());
  const maps::World in_map = maps::MakeWorld(
      maps::OccupancyMap::FromVoxels(kResolution, all), std::nullopt, std::nullopt, Workspace());
  ExpectCoveredFacesOf(in_map, all);
  // The block only in the obstacles file.
  const maps::World apart = maps::MakeWorld(maps::OccupancyMap::FromVoxels(kResolution, Floor()),
                                            maps::OccupancyMap::FromVoxels(kResolution, block),
                                            std::nullopt,
                                            Workspace());
  ExpectCoveredFacesOf(apart, all);
}

}  // namespace
}  // namespace marsupial::sim
