// Tests of World: companions found beside the map, derived ground and obstacles, flat worlds.
#include "marsupial/maps/world.hpp"

#include <gtest/gtest.h>

#include "marsupial/mission/input_error.hpp"

#include "test_maps.hpp"

namespace marsupial::maps {
namespace {

// A floor (top at z = 0) and one 1 m pillar at (0.55, 0.55).
OccupancyMap FloorAndPillar() {
  std::vector<Eigen::Vector3d> occupied;
  for (double x = -1.95; x < 2.0; x += 0.1) {
    for (double y = -1.95; y < 2.0; y += 0.1) occupied.emplace_back(x, y, -0.05);
  }
  for (double z = 0.05; z < 1.0; z += 0.1) occupied.emplace_back(0.55, 0.55, z);
  return OccupancyMap::FromVoxels(0.1, occupied);
}

TEST(World, DerivedObstaclesLeaveTheGroundOut) {
  const Box workspace{{-1.5, -1.5, 0.0}, {1.5, 1.5, 2.0}};
  const World world = MakeWorld(FloorAndPillar(), std::nullopt, std::nullopt, workspace);
  EXPECT_EQ(world.ground.source(), GroundSource::kDerived);
  EXPECT_NEAR(*world.ground.HeightAt(-1.0, -1.0), 0.0, 1e-9);
  // Just above the floor the clearance is to the pillar, not to the floor below.
  const Eigen::Vector3d p(-1.0, 0.55, 0.05);
  EXPECT_NEAR(world.field.Distance(p), 1.5, 0.05);
  EXPECT_NEAR(ExactPointClearance(world.obstacles, p, 5.0), 1.5, 1e-9);
  EXPECT_TRUE(world.map.IsOccupied({-1.0, 0.55, -0.05}));
  EXPECT_FALSE(world.obstacles.IsOccupied({-1.0, 0.55, -0.05}));
  EXPECT_TRUE(world.collision.Sphere({0.55, 0.55, 0.5}, 0.1, 1.0).collides);
  EXPECT_EQ(world.workspace.max, workspace.max);
}

TEST(World, LoadWorldFindsTheCompanionFiles) {
  const auto dir = test::ScratchDir("world_companions");
  FloorAndPillar().Save(dir / "tiny.bt");
  // Companions: obstacles hold only the pillar; traversability a raised strip at z = 0.5.
  std::vector<Eigen::Vector3d> pillar;
  for (double z = 0.05; z < 1.0; z += 0.1) pillar.emplace_back(0.55, 0.55, z);
  OccupancyMap::FromVoxels(0.1, pillar).Save(ObstaclesPathFor(dir / "tiny.bt"));
  OccupancyMap::FromVoxels(0.1, {{-1.05, -1.05, 0.45}})
      .Save(TraversabilityPathFor(dir / "tiny.bt"));
  EXPECT_EQ(ObstaclesPathFor(dir / "tiny.bt").filename(), "tiny_obstacles.bt");
  const World world = LoadWorld(dir / "tiny.bt", Box{{-1, -1, 0}, {1, 1, 1}});
  EXPECT_EQ(world.ground.source(), GroundSource::kTraversabilityMap);
  EXPECT_EQ(world.ground.cell_count(), 1u);
  EXPECT_NEAR(*world.ground.HeightAt(-1.05, -1.05), 0.5, 1e-9);
  // The obstacles come from the companion: the floor is not in them.
  EXPECT_EQ(world.obstacles.Info().occupied_leaves, 10u);  // the pillar's ten voxels
  EXPECT_GT(world.map.Info().occupied_leaves, 10u);
  EXPECT_FALSE(world.obstacles.IsOccupied({-1.05, 0.55, -0.05}));
  EXPECT_TRUE(world.map.IsOccupied({-1.05, 0.55, -0.05}));
  EXPECT_NEAR(world.field.Distance({-0.05, 0.55, 0.5}), 0.55, 1e-6);
  EXPECT_TRUE(world.obstacles_in_map);
}

TEST(World, KnowsWhenAnObstaclesFileHoldsMoreThanTheMap) {
  const Box workspace{{-1.5, -1.5, 0.0}, {1.5, 1.5, 2.0}};
  // The pillar's voxels and one more, at (-0.55, -0.55, 0.55), that the map lacks.
  std::vector<Eigen::Vector3d> obstacles;
  for (double z = 0.05; z < 1.0; z += 0.1) obstacles.emplace_back(0.55, 0.55, z);
  const World within = MakeWorld(
      FloorAndPillar(), OccupancyMap::FromVoxels(0.1, obstacles), std::nullopt, workspace);
  EXPECT_TRUE(within.obstacles_in_map);
  obstacles.emplace_back(-0.55, -0.55, 0.55);
  const World beyond = MakeWorld(
      FloorAndPillar(), OccupancyMap::FromVoxels(0.1, obstacles), std::nullopt, workspace);
  EXPECT_FALSE(beyond.obstacles_in_map);
  EXPECT_TRUE(MakeWorld(FloorAndPillar(), std::nullopt, std::nullopt, workspace).obstacles_in_map);
}

TEST(World, BadInputsAreInputErrors) {
  EXPECT_THROW(LoadWorld("/nonexistent.bt", Box{{0, 0, 0}, {1, 1, 1}}), InputError);
  EXPECT_THROW(MakeWorld(FloorAndPillar(), std::nullopt, std::nullopt, Box{{0, 0, 0}, {-1, 1, 1}}),
               InputError);
  WorldOptions options;
  options.field.margin = -1;
  EXPECT_THROW(options.Validate(), InputError);
}

TEST(World, FlatWorldHasGroundEverywhereAndNoObstacles) {
  const World world = MakeFlatWorld(Box{{-2, -2, 0}, {2, 2, 3}});
  EXPECT_NEAR(*world.ground.HeightAt(1.9, -1.9), 0.0, 1e-9);
  EXPECT_FALSE(world.collision.Sphere({0, 0, 1}, 0.5, 2.0).collides);
  EXPECT_GT(world.field.Distance({0, 0, 1}), 3.0);
}

TEST(World, RealStageMapUsesItsCompanions) {
  if (!std::filesystem::exists(test::SharedMap("stage_1.bt"))) {
    GTEST_SKIP() << "shared maps absent at " << test::SharedMap("");
  }
  // stage_1_workspace.yaml: x -9..5, y -5..5, z 0..10.
  const World world = LoadWorld(test::SharedMap("stage_1.bt"), Box{{-9, -5, 0}, {5, 5, 10}});
  EXPECT_EQ(world.ground.source(), GroundSource::kTraversabilityMap);
  EXPECT_EQ(world.obstacles.Info().occupied_leaves, 16175u);
  ASSERT_TRUE(world.ground.HeightAt(0.0, 0.0).has_value());
  // The UAV start of test_1 (0.2, 0, 1.2) is clear of the obstacles.
  EXPECT_GT(world.field.Distance({0.2, 0.0, 1.2}), 0.3);
}

}  // namespace
}  // namespace marsupial::maps
