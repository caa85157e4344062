// marsupial.Scenario: scenario files, dicts with the file's keys, and built-in scenarios.
#include <string>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>
#include <yaml-cpp/yaml.h>

#include "marsupial/mission/input_error.hpp"
#include "marsupial/mission/scenario_io.hpp"
#include "marsupial/pipeline/builtin_scenario.hpp"

#include "bindings.hpp"

namespace marsupial::python {
namespace {

constexpr const char* kDictSource = "<dict>";

// A Python value as YAML: None, bool, numbers, strings and paths, sequences and dicts.
YAML::Node ToYaml(py::handle value) {
  if (py::hasattr(value, "tolist")) return ToYaml(value.attr("tolist")());
  if (value.is_none()) return YAML::Node(YAML::NodeType::Null);
  if (py::isinstance<py::bool_>(value)) return YAML::Node(value.cast<bool>() ? "true" : "false");
  if (py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value)) {
    return YAML::Node(py::repr(value).cast<std::string>());
  }
  if (py::isinstance<py::dict>(value)) {
    YAML::Node node(YAML::NodeType::Map);
    for (const auto& [key, item] : value.cast<py::dict>()) {
      node[py::str(key).cast<std::string>()] = ToYaml(item);
    }
    return node;
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    YAML::Node node(YAML::NodeType::Sequence);
    for (const py::handle item : value) node.push_back(ToYaml(item));
    return node;
  }
  return YAML::Node(py::str(py::module_::import("os").attr("fspath")(value)).cast<std::string>());
}

// Sets `overrides` into `node`, block by block: dicts merge into maps, anything else replaces.
void Merge(YAML::Node node, const py::dict& overrides) {
  for (const auto& [key_object, value] : overrides) {
    const std::string key = py::str(key_object);
    if (py::isinstance<py::dict>(value) && node[key].IsMap()) {
      Merge(node[key], value.cast<py::dict>());
    } else {
      node[key] = ToYaml(value);
    }
  }
}

}  // namespace

Scenario ScenarioFromDict(const py::dict& overrides, const Scenario* base) {
  YAML::Node root =
      base != nullptr ? YAML::Load(FormatScenario(*base)) : YAML::Node(YAML::NodeType::Map);
  Merge(root, overrides);
  YAML::Emitter out;
  out << root;
  try {
    return ParseScenario(out.c_str(), kDictSource);
  } catch (const InputError& e) {
    // Lines of the text made from the dict mean nothing to the caller.
    throw InputError(e.source(), 0, e.field(), e.value(), e.rule());
  }
}

void BindScenario(py::module_& m) {
  py::class_<Scenario>(m,
                       "Scenario",
                       "Everything one planning and simulation run needs (docs/scenario.md): map, "
                       "workspace, start, goal, robots, tether, planner, optimiser, simulator, "
                       "evaluation, seed.")
      .def(py::init<>(), "The defaults: flat ground, no obstacles.")
      .def_static("load",
                  &LoadScenario,
                  py::arg("path"),
                  "Reads and validates a scenario file; relative paths resolve against its "
                  "folder. Raises InputError naming the file, line, field, value and rule.")
      .def_static(
          "from_dict",
          [](const py::dict& d, const Scenario* base) { return ScenarioFromDict(d, base); },
          py::arg("d"),
          py::arg("base") = nullptr,
          "A scenario from nested dicts with the scenario file's keys, over `base` or the\n"
          "defaults (e.g. {'planner': {'time_limit': 2.0}}). Relative paths resolve against\n"
          "the working directory. Raises InputError naming '<dict>'.")
      .def_static(
          "builtin",
          [](const std::string& name) { return pipeline::BuiltinScenario(name, "name"); },
          py::arg("name"),
          "The scenario of a built-in world ('open_field', 'corridor', 'room'): its map, "
          "workspace, start and goal.")
      .def(
          "replace",
          [](const Scenario& self, const py::dict& d) { return ScenarioFromDict(d, &self); },
          py::arg("d"),
          "A copy with the keys of `d` set, as Scenario.from_dict(d, base=self).")
      .def("validate",
           &Scenario::Validate,
           "Raises InputError naming the block and field of the first broken rule.")
      .def("to_yaml", &FormatScenario, "The fully resolved scenario in the file format.")
      .def(
          "save",
          [](const Scenario& s, const std::filesystem::path& path) { SaveScenario(path, s); },
          py::arg("path"),
          "Writes to_yaml() to `path`.")
      .def_readwrite("seed", &Scenario::seed, "Seed of every random choice in the run.")
      .def_property_readonly(
          "map_path",
          [](const Scenario& s) { return s.map.path; },
          "The map: an octree file, 'builtin:<name>', or '' for flat ground.")
      .def_property_readonly(
          "workspace",
          [](const Scenario& s) {
            return py::make_tuple(
                py::make_tuple(s.workspace.min.x(), s.workspace.min.y(), s.workspace.min.z()),
                py::make_tuple(s.workspace.max.x(), s.workspace.max.y(), s.workspace.max.z()));
          },
          "((x, y, z) min, (x, y, z) max) where the UAV may fly [m].")
      .def("__eq__", [](const Scenario& a, const Scenario& b) { return a == b; })
      .def("__repr__", [](const Scenario& s) {
        return "<marsupial.Scenario map='" + s.map.path + "' seed=" + std::to_string(s.seed) + ">";
      });
}

}  // namespace marsupial::python
