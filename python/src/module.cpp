// The compiled core of the Python module `marsupial` (marsupial._core).
#include <fstream>
#include <sstream>
#include <string>

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "marsupial/mission/input_error.hpp"
#include "marsupial/pipeline/evaluate_run.hpp"
#include "marsupial/pipeline/run.hpp"

#include "bindings.hpp"
#include "python_stop.hpp"

namespace marsupial::python {
namespace {

std::string ReadText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), 0, "", "", "cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// metrics.json's text after evaluating the run folder `dir`.
std::string EvaluateDir(const std::filesystem::path& dir) {
  {
    py::gil_scoped_release release;
    pipeline::EvaluateRunFolder(dir);
  }
  return ReadText(dir / "metrics.json");
}

// metrics.json's text after pipeline::Run into `dir`.
std::string RunToDir(const Scenario& scenario,
                     const std::filesystem::path& dir,
                     const WorldHandle* world_in,
                     const py::object& stop) {
  scenario.Validate();
  const WorldHandle world = world_in != nullptr ? *world_in : LoadWorldFor(scenario);
  PythonStop python_stop(stop);
  pipeline::RunOptions options;
  options.output_dir = dir;
  options.should_stop = python_stop.Condition();
  options.world_build_s = world.build_s;
  {
    py::gil_scoped_release release;
    pipeline::Run(scenario, *world.world, options);
  }
  python_stop.RaiseIfFailed();
  return ReadText(dir / "metrics.json");
}

}  // namespace
}  // namespace marsupial::python

PYBIND11_MODULE(_core, m) {
  namespace py = pybind11;
  using namespace marsupial::python;  // NOLINT(google-build-using-namespace): the binding list
  m.doc() = "marsupial's compiled core; import marsupial instead.";
  py::register_exception<marsupial::InputError>(m, "InputError", PyExc_ValueError);
  BindCatenary(m);
  BindScenario(m);
  BindWorld(m);
  BindPlan(m);
  BindSimulate(m);
  m.def("evaluate_dir", &EvaluateDir, py::arg("dir"));
  m.def("run_to_dir",
        &RunToDir,
        py::arg("scenario"),
        py::arg("out_dir"),
        py::arg("world") = nullptr,
        py::arg("stop") = py::none());
}
