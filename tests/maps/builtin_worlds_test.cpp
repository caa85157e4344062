// Tests of the built-in worlds: real OctoMap files with ground, a clear start and goal.
#include "marsupial/maps/builtin_worlds.hpp"

#include <cstdlib>

#include <gtest/gtest.h>

#include "marsupial/maps/world.hpp"
#include "marsupial/mission/input_error.hpp"

#include "test_maps.hpp"

namespace marsupial::maps {
namespace {

TEST(BuiltinWorlds, NamesAreKnownAndOthersAreRejected) {
  EXPECT_EQ(BuiltinWorldNames().size(), 3u);
  EXPECT_TRUE(IsBuiltinWorld("corridor"));
  EXPECT_FALSE(IsBuiltinWorld("moon"));
  EXPECT_THROW(BuildBuiltinMap("moon"), InputError);
}

TEST(BuiltinWorlds, FilesLoadBackWithTheSameContent) {
  const auto dir = test::ScratchDir("builtin_files");
  for (const std::string& name : BuiltinWorldNames()) {
    SCOPED_TRACE(name);
    const BuiltinWorld world = MakeBuiltinWorld(name, dir);
    EXPECT_EQ(world.map_path, dir / (name + ".bt"));
    const OccupancyMap from_file = OccupancyMap::Load(world.map_path);
    const MapInfo a = from_file.Info();
    const MapInfo b = BuildBuiltinMap(name).Info();
    EXPECT_EQ(a.occupied_leaves, b.occupied_leaves);
    EXPECT_EQ(a.free_leaves, b.free_leaves);
    EXPECT_GT(a.occupied_leaves, 0u);
    EXPECT_DOUBLE_EQ(a.resolution, 0.05);
    EXPECT_TRUE(a.known_bounds.Contains(world.workspace.min));
    EXPECT_TRUE(a.known_bounds.Contains(world.workspace.max));
    // A second call keeps the file.
    const auto written = std::filesystem::last_write_time(world.map_path);
    MakeBuiltinWorld(name, dir);
    EXPECT_EQ(std::filesystem::last_write_time(world.map_path), written);
  }
}

TEST(BuiltinWorlds, StartsAreOnGroundAndGoalsAreClear) {
  const auto dir = test::ScratchDir("builtin_worlds");
  for (const std::string& name : BuiltinWorldNames()) {
    SCOPED_TRACE(name);
    const BuiltinWorld scene = MakeBuiltinWorld(name, dir);
    const World world = LoadWorld(scene.map_path, scene.workspace);
    ASSERT_TRUE(world.ground.HeightAt(scene.ugv_start.x(), scene.ugv_start.y()).has_value());
    EXPECT_NEAR(*world.ground.HeightAt(scene.ugv_start.x(), scene.ugv_start.y()), 0.0, 1e-9);
    EXPECT_TRUE(scene.workspace.Contains(scene.uav_goal));
    EXPECT_GT(world.field.Distance(scene.uav_goal), 0.5);
    EXPECT_EQ(world.map.Query(scene.uav_goal), OccupancyMap::Cell::kFree);
    // The pillars, walls and ceilings are obstacles; the floor is not.
    EXPECT_GT(world.obstacles.Info().occupied_leaves, 0u);
    EXPECT_FALSE(world.obstacles.IsOccupied(scene.ugv_start + Eigen::Vector3d(0, 0, -0.025)));
  }
}

TEST(BuiltinWorlds, OctomapsOwnToolReadsThem) {
  const std::filesystem::path tool = "/usr/bin/convert_octree";
  if (!std::filesystem::exists(tool)) GTEST_SKIP() << "octomap-tools' convert_octree not installed";
  const auto dir = test::ScratchDir("builtin_convert");
  for (const std::string& name : BuiltinWorldNames()) {
    SCOPED_TRACE(name);
    const BuiltinWorld scene = MakeBuiltinWorld(name, dir);
    const auto ot = dir / (name + ".ot");
    const std::string command =
        tool.string() + " " + scene.map_path.string() + " " + ot.string() + " > /dev/null 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0);
    const OccupancyMap converted = OccupancyMap::Load(ot);
    EXPECT_EQ(converted.Info().occupied_leaves,
              OccupancyMap::Load(scene.map_path).Info().occupied_leaves);
  }
}

}  // namespace
}  // namespace marsupial::maps
