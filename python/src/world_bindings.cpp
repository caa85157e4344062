// marsupial.World: the pipeline's world of a scenario, map or built-in world, and its queries.
#include <chrono>
#include <string>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "marsupial/maps/builtin_worlds.hpp"
#include "marsupial/maps/clearance.hpp"
#include "marsupial/mission/input_error.hpp"
#include "marsupial/mission/scenario_io.hpp"
#include "marsupial/pipeline/builtin_scenario.hpp"
#include "marsupial/pipeline/load_world.hpp"

#include "arrays.hpp"
#include "bindings.hpp"

namespace marsupial::python {
namespace {

Box ToBox(const py::handle& value) {
  const Points corners = ToPoints(value, "workspace");
  if (corners.count != 2) throw InputError("workspace", "", "must be two corners (min, max)");
  return {.min = corners[0], .max = corners[1]};
}

// The scenario a World.load source names: a Scenario, a scenario file (.yaml/.yml), a built-in
// world ("open_field" or "builtin:open_field"), or an octree map file.
Scenario SourceScenario(const py::handle& source) {
  if (py::isinstance<Scenario>(source)) return source.cast<Scenario>();
  const std::string text = py::str(py::module_::import("os").attr("fspath")(source));
  const std::string builtin = text.starts_with(MapConfig::kBuiltinPrefix)
                                  ? text.substr(MapConfig::kBuiltinPrefix.size())
                                  : text;
  if (maps::IsBuiltinWorld(builtin)) return pipeline::BuiltinScenario(builtin, "source");
  if (text.ends_with(".yaml") || text.ends_with(".yml")) return LoadScenario(text);
  Scenario scenario;
  scenario.map.path = std::filesystem::absolute(text).string();
  return scenario;
}

WorldHandle Load(const py::handle& source, const py::object& workspace) {
  Scenario scenario = SourceScenario(source);
  if (!workspace.is_none()) scenario.workspace = ToBox(workspace);
  scenario.Validate();
  return LoadWorldFor(scenario);
}

const maps::World& Get(const WorldHandle& w) { return *w.world; }

py::array_t<double> Distance(const WorldHandle& w, const py::object& points_in) {
  const Points points = ToPoints(points_in, "points");
  py::array_t<double> out = NewArray(points.count);
  double* d = out.mutable_data();
  const maps::DistanceField& field = Get(w).field;
  py::gil_scoped_release release;
  for (std::size_t i = 0; i < points.count; ++i) d[i] = field.Distance(points[i]);
  return out;
}

py::tuple DistanceAndGradient(const WorldHandle& w, const py::object& points_in) {
  const Points points = ToPoints(points_in, "points");
  py::array_t<double> distance = NewArray(points.count);
  py::array_t<double> gradient = NewArray(points.count, 3);
  double* d = distance.mutable_data();
  double* g = gradient.mutable_data();
  const maps::DistanceField& field = Get(w).field;
  {
    py::gil_scoped_release release;
    Eigen::Vector3d grad;
    for (std::size_t i = 0; i < points.count; ++i) {
      d[i] = field.Distance(points[i], &grad);
      g[3 * i] = grad.x();
      g[3 * i + 1] = grad.y();
      g[3 * i + 2] = grad.z();
    }
  }
  return py::make_tuple(distance, gradient);
}

py::array_t<double> ExactClearance(const WorldHandle& w,
                                   const py::object& points_in,
                                   double max_distance) {
  if (!(max_distance > 0.0)) {
    throw InputError("max_distance", NumberText(max_distance), "must be > 0");
  }
  const Points points = ToPoints(points_in, "points");
  py::array_t<double> out = NewArray(points.count);
  double* d = out.mutable_data();
  const maps::OccupancyMap& obstacles = Get(w).obstacles;
  py::gil_scoped_release release;
  for (std::size_t i = 0; i < points.count; ++i) {
    d[i] = maps::ExactPointClearance(obstacles, points[i], max_distance);
  }
  return out;
}

py::array_t<double> BoxArray(const Box& box) { return ToArray({box.min, box.max}); }

py::dict Info(const WorldHandle& w) {
  const maps::World& world = Get(w);
  const Eigen::Vector3i n = world.field.dimensions();
  py::dict info;
  info["workspace"] = BoxArray(world.workspace);
  info["field_bounds"] = BoxArray(world.field.bounds());
  info["field_resolution"] = world.field.resolution();
  info["field_dimensions"] = py::make_tuple(n.x(), n.y(), n.z());
  info["field_nodes"] = world.field.node_count();
  info["field_bytes"] = world.field.memory_bytes();
  info["map_resolution"] = world.map.resolution();
  info["exact_voxels"] = world.voxels.voxel_count();
  info["obstacles_in_map"] = world.obstacles_in_map;
  info["build_s"] = w.build_s;
  return info;
}

}  // namespace

WorldHandle LoadWorldFor(const Scenario& scenario) {
  py::gil_scoped_release release;
  const auto start = std::chrono::steady_clock::now();
  auto world = std::make_shared<const maps::World>(pipeline::LoadWorld(scenario));
  const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
  return {std::move(world), took.count()};
}

void BindWorld(py::module_& m) {
  py::class_<WorldHandle>(m,
                          "World",
                          "A built world: map, obstacles, distance field over the workspace, "
                          "drivable ground. Lengths in metres, world frame, z up.")
      .def_static("load",
                  &Load,
                  py::arg("source"),
                  py::arg("workspace") = py::none(),
                  "Builds the world of `source` as the pipeline's LoadWorld does: a Scenario, a\n"
                  "scenario file (.yaml/.yml), a built-in world ('open_field' or\n"
                  "'builtin:open_field'), or an octree map file (.bt/.ot). `workspace`, two\n"
                  "corners (min, max) [m], replaces the scenario's. Raises InputError for a bad\n"
                  "file or option.")
      .def("info", &Info, "Workspace and field bounds [m], resolutions [m], sizes, build time [s].")
      .def("distance",
           &Distance,
           py::arg("points"),
           "(N,) interpolated field distances [m] to the obstacles at (N, 3) points [m].")
      .def("distance_and_gradient",
           &DistanceAndGradient,
           py::arg("points"),
           "((N,) distances [m], (N, 3) gradients [m/m]) of the interpolated field.")
      .def("exact_clearance",
           &ExactClearance,
           py::arg("points"),
           py::arg("max_distance") = maps::World::kVoxelMargin,
           "(N,) exact distances [m] from (N, 3) points [m] to the nearest obstacle voxel cube, "
           "0 inside one; `max_distance` [m] where nothing is nearer.");
}

}  // namespace marsupial::python
