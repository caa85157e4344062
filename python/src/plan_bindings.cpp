// marsupial.plan and marsupial.Plan: a planning query from Python and what it produced.
#include <string>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "marsupial/eval/plan_file.hpp"

#include "arrays.hpp"
#include "bindings.hpp"
#include "python_stop.hpp"

namespace marsupial::python {
namespace {

using planner::PlannedWaypoint;

template <class F>
py::array_t<double> Column1(const PlanHandle& plan, F value) {
  const std::vector<PlannedWaypoint>& w = plan.result.waypoints;
  py::array_t<double> out = NewArray(w.size());
  double* p = out.mutable_data();
  for (std::size_t i = 0; i < w.size(); ++i) p[i] = value(w[i]);
  return out;
}

template <class F>
py::array_t<double> Column3(const PlanHandle& plan, F value) {
  std::vector<Eigen::Vector3d> points;
  points.reserve(plan.result.waypoints.size());
  for (const PlannedWaypoint& w : plan.result.waypoints) points.push_back(value(w));
  return ToArray(points);
}

PlanHandle Plan(const Scenario& scenario_in,
                const WorldHandle* world,
                const std::optional<std::uint64_t>& seed,
                const py::object& stop) {
  Scenario scenario = scenario_in;
  if (seed) scenario.seed = *seed;
  scenario.Validate();
  PlanHandle plan{.scenario = scenario,
                  .result = {},
                  .world = world != nullptr ? *world : LoadWorldFor(scenario)};
  PythonStop python_stop(stop);
  {
    py::gil_scoped_release release;
    plan.result =
        planner::Plan(plan.scenario, *plan.world.world, {.should_stop = python_stop.Condition()});
  }
  python_stop.RaiseIfFailed();
  return plan;
}

py::dict Figures(const planner::PathFigures& f) {
  py::dict d;
  d["ugv_length"] = f.ugv_length;
  d["uav_length"] = f.uav_length;
  d["duration_s"] = f.duration_s;
  d["turning_angle"] = f.turning_angle;
  d["smoothness"] = f.smoothness;
  d["min_tether_length"] = f.min_tether_length;
  d["max_tether_length"] = f.max_tether_length;
  d["min_slack_ratio"] = f.min_slack_ratio;
  d["violations"] = f.violations;
  return d;
}

}  // namespace

void BindPlan(py::module_& m) {
  py::class_<PlanHandle>(m,
                         "Plan",
                         "A planning query's result: status, reason and the timed waypoints, one "
                         "row each (empty unless solved). Lengths [m], angles [rad], times [s], "
                         "tensions [N].")
      .def_property_readonly(
          "status",
          [](const PlanHandle& p) { return std::string(planner::ToString(p.result.status)); },
          "'solved', 'no_solution', 'interrupted', ... (docs/formats.md).")
      .def_property_readonly(
          "solved",
          [](const PlanHandle& p) { return p.result.status == planner::PlanStatus::kSolved; },
          "status == 'solved'.")
      .def_property_readonly(
          "reason",
          [](const PlanHandle& p) { return p.result.reason; },
          "One line: what was done, or what went wrong with the numbers.")
      .def_property_readonly(
          "times",
          [](const PlanHandle& p) {
            return Column1(p, [](const PlannedWaypoint& w) { return w.time_s; });
          },
          "(N,) arrival times from the start [s].")
      .def_property_readonly(
          "ugv",
          [](const PlanHandle& p) {
            return Column3(p, [](const PlannedWaypoint& w) { return w.p_WG; });
          },
          "(N, 3) UGV pose points on the ground [m].")
      .def_property_readonly(
          "ugv_yaw",
          [](const PlanHandle& p) {
            return Column1(p, [](const PlannedWaypoint& w) { return w.yaw_WG; });
          },
          "(N,) UGV headings about z [rad].")
      .def_property_readonly(
          "uav",
          [](const PlanHandle& p) {
            return Column3(p, [](const PlannedWaypoint& w) { return w.p_WA; });
          },
          "(N, 3) UAV positions [m].")
      .def_property_readonly(
          "lengths",
          [](const PlanHandle& p) {
            return Column1(p, [](const PlannedWaypoint& w) { return w.tether_length; });
          },
          "(N,) tether lengths from the winch outlet [m].")
      .def_property_readonly(
          "tension_uav",
          [](const PlanHandle& p) {
            return Column1(p, [](const PlannedWaypoint& w) { return w.predicted_tension_uav_n; });
          },
          "(N,) planned catenary's tension at the UAV [N].")
      .def_property_readonly(
          "tension_outlet",
          [](const PlanHandle& p) {
            return Column1(p,
                           [](const PlannedWaypoint& w) { return w.predicted_tension_outlet_n; });
          },
          "(N,) planned catenary's tension at the winch outlet [N].")
      .def_property_readonly(
          "planning_time_s",
          [](const PlanHandle& p) { return p.result.planning_time_s; },
          "Sampling search and post-processing [s].")
      .def_property_readonly(
          "optimization_time_s",
          [](const PlanHandle& p) { return p.result.optimization_time_s; },
          "Optimisation and its re-check [s].")
      .def_property_readonly(
          "iterations",
          [](const PlanHandle& p) { return p.result.iterations; },
          "Sampling planner iterations.")
      .def_property_readonly(
          "figures",
          [](const PlanHandle& p) {
            const planner::PathFigures& out = planner::OutputFigures(p.result);
            return Figures(out);
          },
          "Figures of the output path: lengths [m], duration [s], turning [rad], ...")
      .def_property_readonly(
          "scenario", [](const PlanHandle& p) { return p.scenario; }, "The scenario planned.")
      .def_property_readonly(
          "world", [](const PlanHandle& p) { return p.world; }, "The world planned on.")
      .def(
          "save",
          [](const PlanHandle& p, const std::filesystem::path& dir) {
            std::filesystem::create_directories(dir);
            return eval::WritePlanFiles(dir, p.scenario, p.result, p.world.build_s);
          },
          py::arg("dir"),
          "Writes plan.json and, when solved, plan.yaml into `dir` (created when missing); "
          "returns the paths written.")
      .def("__repr__", [](const PlanHandle& p) {
        return "<marsupial.Plan " + std::string(planner::ToString(p.result.status)) + ", " +
               std::to_string(p.result.waypoints.size()) + " waypoints>";
      });
  m.def("plan",
        &Plan,
        py::arg("scenario"),
        py::arg("world") = nullptr,
        py::arg("seed") = py::none(),
        py::arg("stop") = py::none(),
        "Plans `scenario` on `world` (World.load(scenario) when None) with `seed` in place of\n"
        "scenario.seed when given. Releases the GIL; Ctrl-C raises KeyboardInterrupt within\n"
        "about 0.1 s, and `stop()` (polled every 50 ms) returning True ends it with status\n"
        "'interrupted'. Expected failures are statuses. Raises InputError for bad input.");
}

}  // namespace marsupial::python
