// Tests of WithoutGround: the floor, its runs and its noise go; what stands on it stays.
#include <algorithm>
#include <array>

#include <gtest/gtest.h>

#include "marsupial/maps/drivable_ground.hpp"

#include "test_maps.hpp"

namespace marsupial::maps {
namespace {

TEST(WithoutGround, RemovesTheFloorAndKeepsThePillar) {
  const OccupancyMap map = test::FloorWithPillarAndTable();
  const Ground ground = Ground::Derive(map, {.ugv_height = 0.4});
  const OccupancyMap obstacles = WithoutGround(map, ground);
  EXPECT_FALSE(obstacles.IsOccupied({0.05, 0.05, -0.05}));
  EXPECT_FALSE(obstacles.IsOccupied({0.05, 0.05, -0.15}));
  EXPECT_TRUE(obstacles.IsOccupied({0.55, 0.55, 0.55}));
  EXPECT_TRUE(obstacles.IsOccupied({-0.55, -0.55, 0.25}));
}

TEST(WithoutGround, RemovesGroundNoiseBesideTheSurface) {
  std::vector<Eigen::Vector3d> occupied;
  for (double x = -0.95; x < 1.0; x += 0.1) {
    for (double y = -0.95; y < 1.0; y += 0.1) occupied.emplace_back(x, y, -0.05);
  }
  // A column whose floor voxel lies under a low ledge: not ground, yet its floor is noise.
  occupied.emplace_back(0.05, 0.05, 0.25);
  const OccupancyMap map = OccupancyMap::FromVoxels(0.1, occupied);
  const Ground ground = Ground::Derive(map, {.ugv_height = 0.4});
  ASSERT_FALSE(ground.IsDrivable(0.05, 0.05));
  const OccupancyMap obstacles = WithoutGround(map, ground);
  EXPECT_FALSE(obstacles.IsOccupied({0.05, 0.05, -0.05}));
  EXPECT_TRUE(obstacles.IsOccupied({0.05, 0.05, 0.25}));
  const OccupancyMap kept_noise = WithoutGround(map, ground, 0.0);
  EXPECT_TRUE(kept_noise.IsOccupied({0.05, 0.05, -0.05}));
}

// A floor two voxels thick with a pillar, a table and a bump on it, under free space.
OccupancyMap RoomWithFreeSpace(UnknownSpace unknown) {
  std::vector<Eigen::Vector3d> occupied;
  std::vector<Eigen::Vector3d> free;
  for (double x = -0.95; x < 1.0; x += 0.1) {
    for (double y = -0.95; y < 1.0; y += 0.1) {
      occupied.emplace_back(x, y, -0.05);
      occupied.emplace_back(x, y, -0.15);
      for (double z = 0.05; z < 1.0; z += 0.1) free.emplace_back(x, y, z);
    }
  }
  for (double z = 0.05; z < 1.0; z += 0.1) occupied.emplace_back(0.55, 0.55, z);
  occupied.emplace_back(-0.55, -0.55, 0.25);
  occupied.emplace_back(-0.25, 0.45, 0.05);
  return OccupancyMap::FromVoxels(0.1, occupied, free, {.unknown = unknown});
}

std::vector<std::array<double, 3>> Sorted(const std::vector<Eigen::Vector3d>& centres) {
  std::vector<std::array<double, 3>> out;
  for (const Eigen::Vector3d& c : centres) out.push_back({c.x(), c.y(), c.z()});
  std::sort(out.begin(), out.end());
  return out;
}

// Unknown space as free keeps only the obstacles; as occupied, a copy of the map with the ground
// made free. Both remove the same voxels.
TEST(WithoutGround, EitherUnknownSpaceRemovesTheSameVoxels) {
  const OccupancyMap as_free = RoomWithFreeSpace(UnknownSpace::kFree);
  const OccupancyMap as_occupied = RoomWithFreeSpace(UnknownSpace::kOccupied);
  const Ground ground = Ground::Derive(as_free, {.ugv_height = 0.4});
  const OccupancyMap from_free = WithoutGround(as_free, ground);
  const OccupancyMap from_occupied = WithoutGround(as_occupied, ground);
  const auto kept = Sorted(test::OccupiedCentres(from_free));
  EXPECT_EQ(kept, Sorted(test::OccupiedCentres(from_occupied)));
  EXPECT_LT(kept.size(), test::OccupiedCentres(as_free).size());
  EXPECT_TRUE(from_free.IsOccupied({0.55, 0.55, 0.55}));
  EXPECT_TRUE(from_free.IsOccupied({-0.55, -0.55, 0.25}));
  EXPECT_FALSE(from_free.IsOccupied({-0.25, 0.45, 0.05}));
  EXPECT_FALSE(from_free.IsOccupied({0.05, 0.05, -0.15}));
  EXPECT_EQ(from_free.Info().free_leaves, 0u);
  EXPECT_EQ(from_occupied.Query({0.05, 0.05, 0.55}), OccupancyMap::Cell::kFree);
  EXPECT_EQ(from_occupied.Query({0.05, 0.05, -0.05}), OccupancyMap::Cell::kFree);
  EXPECT_EQ(from_occupied.Query({0.05, 0.05, -0.25}), OccupancyMap::Cell::kUnknown);
  EXPECT_TRUE(from_occupied.IsOccupied({0.05, 0.05, -0.25}));
}

}  // namespace
}  // namespace marsupial::maps
