// Example 2: load a built-in world and ask how far a hanging tether stays from its obstacles.
#include <cstdio>
#include <filesystem>

#include "marsupial/catenary/curve.hpp"
#include "marsupial/catenary/solver.hpp"
#include "marsupial/maps/builtin_worlds.hpp"
#include "marsupial/maps/clearance.hpp"
#include "marsupial/maps/world.hpp"

int main() {
  namespace maps = marsupial::maps;
  namespace catenary = marsupial::catenary;

  // The open field with pillars, written once as a real OctoMap file.
  const auto dir = std::filesystem::temp_directory_path() / "marsupial_example_worlds";
  const maps::BuiltinWorld scene = maps::MakeBuiltinWorld("open_field", dir);
  std::printf("map %s\n", scene.map_path.c_str());

  // Ground derived from the floor; obstacles are the map without it; field at 0.1 m.
  maps::WorldOptions options;
  options.field.resolution = 0.1;
  const maps::World world = maps::LoadWorld(scene.map_path, scene.workspace, options);
  const maps::MapInfo info = world.obstacles.Info();
  std::printf("obstacles: %zu occupied leaves; ground: %zu cells; field: %zu nodes\n",
              info.occupied_leaves,
              world.ground.cell_count(),
              world.field.node_count());

  // The UGV at its start on the ground, the winch outlet 0.5 m above, the UAV at the goal.
  const Eigen::Vector3d ugv = scene.ugv_start;
  const double ground = world.ground.HeightAt(ugv.x(), ugv.y()).value_or(0.0);
  const Eigen::Vector3d outlet(ugv.x(), ugv.y(), ground + 0.5);
  const Eigen::Vector3d uav = scene.uav_goal;
  std::printf("ground under the UGV at z = %.3f m\n", ground);

  for (const double slack : {1.02, 1.10, 1.25}) {
    const double length = slack * (uav - outlet).norm();
    const catenary::Catenary c =
        catenary::SolveCatenary({.p_WO = outlet, .p_WA = uav, .length = length});
    const auto points = catenary::SamplePoints(c, 200);
    const maps::PolylineClearance fast = maps::FieldPolylineClearance(world.field, points);
    const maps::PolylineClearance exact =
        maps::ExactPolylineClearance(world.obstacles, points, 5.0);
    std::printf(
        "tether %.2f m (x%.2f): sag %.2f m, clearance %.3f m by the field, %.3f m exact, "
        "closest near (%.2f, %.2f, %.2f)\n",
        length,
        slack,
        c.sag,
        fast.distance,
        exact.distance,
        exact.point.x(),
        exact.point.y(),
        exact.point.z());
  }

  // The UAV's clearance as a 0.4 m sphere, and its distance gradient (the way out).
  Eigen::Vector3d gradient;
  const double d = world.field.Distance(uav, &gradient);
  const maps::ShapeClearance sphere = world.collision.Sphere(uav, 0.4, 5.0);
  std::printf(
      "UAV at the goal: %.3f m from obstacles (gradient %.2f, %.2f, %.2f); "
      "0.4 m sphere clear by %.3f m\n",
      d,
      gradient.x(),
      gradient.y(),
      gradient.z(),
      sphere.distance);
  return 0;
}
