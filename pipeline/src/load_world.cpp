// LoadWorld: a scenario's map, companions, ground and distance field.
#include "marsupial/pipeline/load_world.hpp"

#include <filesystem>
#include <optional>
#include <utility>

#include "marsupial/maps/builtin_worlds.hpp"
#include "marsupial/mission/input_error.hpp"

namespace marsupial::pipeline {
namespace {

bool HasGroundInside(const maps::Ground& ground, const Box& workspace) {
  for (const Eigen::Vector3d& p : ground.SurfaceVoxelCentres()) {
    if (p.x() >= workspace.min.x() && p.x() <= workspace.max.x() && p.y() >= workspace.min.y() &&
        p.y() <= workspace.max.y()) {
      return true;
    }
  }
  return false;
}

// A map on which no UGV can stand inside the workspace is bad input, not a refused query.
maps::World RequireDrivableGround(const Scenario& scenario, maps::World world) {
  if (!HasGroundInside(world.ground, scenario.workspace)) {
    throw InputError(
        scenario.map.path,
        0,
        "ground",
        std::to_string(world.ground.cell_count()) + " drivable cells, none inside the workspace",
        "the map needs drivable ground inside the workspace");
  }
  return world;
}

maps::World BuildWorld(const Scenario& scenario) {
  const MapConfig& map = scenario.map;
  maps::WorldOptions options;
  options.map.unknown = map.unknown_space;
  if (map.path.empty()) return maps::MakeFlatWorld(scenario.workspace, 0.05, options);
  std::filesystem::path path = map.path;
  if (map.IsBuiltin()) {
    path = maps::MakeBuiltinWorld(map.BuiltinName(), maps::DefaultBuiltinWorldDir()).map_path;
  }
  if (map.obstacles_path.empty() && map.traversability_path.empty()) {
    return maps::LoadWorld(path, scenario.workspace, options);
  }
  std::optional<maps::OccupancyMap> obstacles;
  std::optional<maps::OccupancyMap> traversability;
  if (!map.obstacles_path.empty()) {
    obstacles = maps::OccupancyMap::Load(map.obstacles_path, options.map);
  }
  if (!map.traversability_path.empty()) {
    traversability = maps::OccupancyMap::Load(map.traversability_path, options.map);
  }
  return maps::MakeWorld(maps::OccupancyMap::Load(path, options.map),
                         std::move(obstacles),
                         std::move(traversability),
                         scenario.workspace,
                         options);
}

}  // namespace

maps::World LoadWorld(const Scenario& scenario) {
  return RequireDrivableGround(scenario, BuildWorld(scenario));
}

const maps::World* SimulatedWorld(const Scenario& scenario, const maps::World& world) {
  return scenario.map.path.empty() ? nullptr : &world;
}

}  // namespace marsupial::pipeline
