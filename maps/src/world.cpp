// World: loading a map with its companions and building the shared field, ground and checker.
#include "marsupial/maps/world.hpp"

#include <cmath>
#include <string>
#include <utility>

#include "marsupial/mission/input_error.hpp"

namespace marsupial::maps {
namespace {

std::filesystem::path Companion(const std::filesystem::path& map_path, const std::string& suffix) {
  return map_path.parent_path() /
         (map_path.stem().string() + suffix + map_path.extension().string());
}

}  // namespace

void WorldOptions::Validate() const {
  map.Validate();
  field.Validate();
  ground.Validate();
}

std::filesystem::path ObstaclesPathFor(const std::filesystem::path& map_path) {
  return Companion(map_path, "_obstacles");
}

std::filesystem::path TraversabilityPathFor(const std::filesystem::path& map_path) {
  return Companion(map_path, "_traversability");
}

World LoadWorld(const std::filesystem::path& map_path,
                const Box& workspace,
                const WorldOptions& options) {
  options.Validate();
  workspace.Validate("workspace");
  OccupancyMap map = OccupancyMap::Load(map_path, options.map);
  std::optional<OccupancyMap> obstacles;
  std::optional<OccupancyMap> traversability;
  if (const auto path = ObstaclesPathFor(map_path); std::filesystem::exists(path)) {
    obstacles = OccupancyMap::Load(path, options.map);
  }
  if (const auto path = TraversabilityPathFor(map_path); std::filesystem::exists(path)) {
    traversability = OccupancyMap::Load(path, options.map);
  }
  return MakeWorld(
      std::move(map), std::move(obstacles), std::move(traversability), workspace, options);
}

World MakeWorld(OccupancyMap map,
                std::optional<OccupancyMap> obstacles,
                std::optional<OccupancyMap> traversability,
                const Box& workspace,
                const WorldOptions& options) {
  options.Validate();
  workspace.Validate("workspace");
  Ground ground = traversability ? Ground::FromTraversabilityMap(*traversability, options.ground)
                                 : Ground::Derive(map, options.ground);
  const bool obstacles_in_map = !obstacles || OccupiedWithin(*obstacles, map);
  OccupancyMap without_ground = obstacles ? std::move(*obstacles) : WithoutGround(map, ground);
  DistanceField field = DistanceField::Build(without_ground, workspace, options.field);
  CollisionChecker collision(without_ground);
  VoxelIndex voxels(without_ground, workspace.Inflated(World::kVoxelMargin));
  return World{.map = std::move(map),
               .obstacles = std::move(without_ground),
               .field = std::move(field),
               .ground = std::move(ground),
               .workspace = workspace,
               .collision = std::move(collision),
               .voxels = std::move(voxels),
               .obstacles_in_map = obstacles_in_map};
}

World MakeFlatWorld(const Box& workspace, double resolution, const WorldOptions& options) {
  options.Validate();
  workspace.Validate("workspace");
  OccupancyMap map = OccupancyMap::Empty(resolution, options.map);
  const Box floor = workspace.Inflated(options.field.margin);
  const Eigen::Vector2d cells = (floor.Size().head<2>() / resolution).array() - 0.5;
  const int nx = static_cast<int>(std::ceil(cells.x()));
  const int ny = static_cast<int>(std::ceil(cells.y()));
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      map.SetOccupied({floor.min.x() + (i + 0.5) * resolution,
                       floor.min.y() + (j + 0.5) * resolution,
                       -0.5 * resolution});
    }
  }
  map.Prune();
  // No obstacles and nothing unknown that could count as one.
  OccupancyMap obstacles = OccupancyMap::Empty(resolution, MapOptions{});
  Ground ground = Ground::Flat(floor, 0.0, resolution);
  DistanceField field = DistanceField::Build(obstacles, workspace, options.field);
  CollisionChecker collision(obstacles);
  VoxelIndex voxels(obstacles, workspace.Inflated(World::kVoxelMargin));
  return World{.map = std::move(map),
               .obstacles = std::move(obstacles),
               .field = std::move(field),
               .ground = std::move(ground),
               .workspace = workspace,
               .collision = std::move(collision),
               .voxels = std::move(voxels)};
}

}  // namespace marsupial::maps
