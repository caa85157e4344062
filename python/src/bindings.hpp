// The pieces of the Python module and the handles they share.
#pragma once

#include <chrono>
#include <memory>

#include <pybind11/pybind11.h>

#include "marsupial/maps/world.hpp"
#include "marsupial/mission/scenario.hpp"
#include "marsupial/planner/plan.hpp"

namespace marsupial::python {

namespace py = pybind11;

/// A built world, shared by the Python objects that use it.
struct WorldHandle {
  std::shared_ptr<const maps::World> world;
  double build_s = 0.0;  ///< How long it took to build [s].
};

/// pipeline::LoadWorld(scenario) with the GIL released, timed.
WorldHandle LoadWorldFor(const Scenario& scenario);

/// `overrides` (nested dicts with the scenario file's keys) over `base`, or over the defaults.
/// Relative paths resolve against the working directory; errors name `<dict>`.
Scenario ScenarioFromDict(const py::dict& overrides, const Scenario* base);

/// A planning query's result with the scenario and the world it was planned on.
struct PlanHandle {
  Scenario scenario;
  planner::PlanResult result;
  WorldHandle world;
};

void BindCatenary(py::module_& m);
void BindScenario(py::module_& m);
void BindWorld(py::module_& m);
void BindPlan(py::module_& m);
void BindSimulate(py::module_& m);

}  // namespace marsupial::python
