// LoadWorld: the scenario's map with its explicit obstacle and ground maps, or flat ground.
#include "marsupial/pipeline/load_world.hpp"

#include <filesystem>
#include <vector>

#include <gtest/gtest.h>

#include "marsupial/maps/occupancy_map.hpp"

namespace marsupial::pipeline {
namespace {

std::filesystem::path Scratch() {
  const auto dir =
      std::filesystem::path(MARSUPIAL_BINARY_DIR) / "test_scratch" / "pipeline_load_world";
  std::filesystem::create_directories(dir);
  return dir;
}

// A floor over [-2, 2]^2 with a block at (1, 1) in the map file, and, as the explicit obstacles,
// a single other block at (-1, -1).
Scenario FloorWithExplicitObstacles() {
  const std::filesystem::path dir = Scratch();
  std::vector<Eigen::Vector3d> map;
  for (double x = -1.95; x < 2.0; x += 0.1)
    for (double y = -1.95; y < 2.0; y += 0.1) map.emplace_back(x, y, -0.05);
  for (double z = 0.05; z < 1.0; z += 0.1) map.emplace_back(1.05, 1.05, z);
  maps::OccupancyMap::FromVoxels(0.1, map).Save(dir / "map.bt");
  std::vector<Eigen::Vector3d> obstacles;
  for (double z = 0.05; z < 1.0; z += 0.1) obstacles.emplace_back(-1.05, -1.05, z);
  maps::OccupancyMap::FromVoxels(0.1, obstacles).Save(dir / "obstacles.bt");
  Scenario s;
  s.map.path = (dir / "map.bt").string();
  s.map.obstacles_path = (dir / "obstacles.bt").string();
  s.workspace = {.min = {-2, -2, 0}, .max = {2, 2, 2}};
  return s;
}

TEST(LoadWorld, ExplicitObstaclesReplaceTheMapsOwn) {
  const Scenario s = FloorWithExplicitObstacles();
  const maps::World world = LoadWorld(s);
  EXPECT_EQ(world.obstacles.Info().occupied_leaves, 10u);
  // The field measures the explicit block, not the map's.
  EXPECT_NEAR(world.field.Distance({-1.05, -1.05, 0.5}), 0.0, 0.11);
  EXPECT_GT(world.field.Distance({1.05, 1.05, 0.5}), 2.0);
  EXPECT_EQ(SimulatedWorld(s, world), &world);
}

TEST(LoadWorld, WithoutExplicitObstaclesTheMapLosesOnlyItsGround) {
  Scenario s = FloorWithExplicitObstacles();
  s.map.obstacles_path.clear();
  const maps::World world = LoadWorld(s);
  EXPECT_NEAR(world.field.Distance({1.05, 1.05, 0.5}), 0.0, 0.11);
  EXPECT_GT(world.field.Distance({-1.05, -1.05, 0.5}), 2.0);
}

TEST(LoadWorld, NoMapIsFlatGroundTheSimulatorDoesNotSee) {
  Scenario s;
  s.workspace = {.min = {-1, -1, 0}, .max = {1, 1, 1}};
  const maps::World world = LoadWorld(s);
  EXPECT_EQ(world.obstacles.Info().occupied_leaves, 0u);
  EXPECT_EQ(world.ground.HeightAt(0.3, -0.2), 0.0);
  EXPECT_EQ(SimulatedWorld(s, world), nullptr);
}

}  // namespace
}  // namespace marsupial::pipeline
