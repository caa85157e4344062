// marsupial.simulate and marsupial.Run: a mission flown from Python, its series as arrays.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "marsupial/eval/build_info.hpp"
#include "marsupial/eval/csv_recorder.hpp"
#include "marsupial/eval/plan_file.hpp"
#include "marsupial/eval/summary_file.hpp"
#include "marsupial/mission/enum_names.hpp"
#include "marsupial/mission/input_error.hpp"
#include "marsupial/mission/mission_io.hpp"
#include "marsupial/mission/scenario_io.hpp"
#include "marsupial/pipeline/load_world.hpp"
#include "marsupial/sim/model.hpp"
#include "marsupial/sim/simulation.hpp"

#include "arrays.hpp"
#include "bindings.hpp"
#include "python_stop.hpp"

namespace marsupial::python {
namespace {

// Keeps every row a simulation streams.
class MemoryRecorder final : public sim::Recorder {
 public:
  void Uav(const sim::UavRow& row) override { uav.push_back(row); }
  void Ugv(const sim::UgvRow& row) override { ugv.push_back(row); }
  void Event(const sim::EventRow& row) override { events.push_back(row); }
  void Tether(double t, const std::vector<sim::TetherJointRow>& joints) override {
    tether_t.push_back(t);
    tether.push_back(joints);
  }
  void Flush() override {}

  /// Streams the rows again, to the CSV files of a run folder.
  void Replay(sim::Recorder& to) const {
    for (const sim::UavRow& row : uav) to.Uav(row);
    for (const sim::UgvRow& row : ugv) to.Ugv(row);
    for (const sim::EventRow& row : events) to.Event(row);
    for (std::size_t i = 0; i < tether.size(); ++i) to.Tether(tether_t[i], tether[i]);
    to.Flush();
  }

  std::vector<sim::UavRow> uav;
  std::vector<sim::UgvRow> ugv;
  std::vector<sim::EventRow> events;
  std::vector<double> tether_t;
  std::vector<std::vector<sim::TetherJointRow>> tether;
};

/// A flown mission: the scenario and mission it flew, every row, and where it was saved.
struct RunHandle {
  Scenario scenario;
  Mission mission;
  std::shared_ptr<MemoryRecorder> rows = std::make_shared<MemoryRecorder>();
  sim::SimSummary summary;
  std::optional<std::filesystem::path> dir;
};

// Columns of rows: one value (n,) or a fixed-size vector (n, k) per row.
template <class Row, class F>
py::array_t<double> Series(const std::vector<Row>& rows, F value) {
  py::array_t<double> out = NewArray(rows.size());
  double* p = out.mutable_data();
  for (std::size_t i = 0; i < rows.size(); ++i) p[i] = static_cast<double>(value(rows[i]));
  return out;
}
template <int K, class Row, class F>
py::array_t<double> Series(const std::vector<Row>& rows, F value) {
  py::array_t<double> out = NewArray(rows.size(), K);
  double* p = out.mutable_data();
  for (const Row& row : rows) {
    const Eigen::Matrix<double, K, 1> v = value(row);
    for (int k = 0; k < K; ++k) *p++ = v[k];
  }
  return out;
}

py::dict UavSeries(const std::vector<sim::UavRow>& r) {
  using R = sim::UavRow;
  py::dict d;
  d["t"] = Series(r, [](const R& x) { return x.t; });
  d["p"] = Series<3>(r, [](const R& x) { return x.p_WA; });
  d["v"] = Series<3>(r, [](const R& x) { return x.v_WA; });
  d["a"] = Series<3>(r, [](const R& x) { return x.a_WA; });
  d["q"] = Series<4>(r, [](const R& x) {
    return Eigen::Vector4d(x.q_WA.w(), x.q_WA.x(), x.q_WA.y(), x.q_WA.z());
  });
  d["target"] = Series<3>(r, [](const R& x) { return x.target; });
  d["waypoint"] = Series(r, [](const R& x) { return x.waypoint; });
  d["thrust"] = Series(r, [](const R& x) { return x.thrust; });
  d["tension"] = Series(r, [](const R& x) { return x.tension; });
  d["airborne"] =
      Series(r, [](const R& x) { return x.airborne ? 1.0 : 0.0; }).attr("astype")("bool");
  return d;
}

py::dict UgvSeries(const std::vector<sim::UgvRow>& r) {
  using R = sim::UgvRow;
  py::dict d;
  d["t"] = Series(r, [](const R& x) { return x.t; });
  d["p"] = Series<3>(r, [](const R& x) { return x.p_WG; });
  d["yaw"] = Series(r, [](const R& x) { return x.yaw; });
  d["v"] = Series<2>(r, [](const R& x) { return x.v_WG; });
  d["yaw_rate"] = Series(r, [](const R& x) { return x.yaw_rate; });
  d["target"] = Series<2>(r, [](const R& x) { return x.target; });
  d["waypoint"] = Series(r, [](const R& x) { return x.waypoint; });
  d["tether_length"] = Series(r, [](const R& x) { return x.tether_length; });
  d["tether_rate"] = Series(r, [](const R& x) { return x.tether_rate; });
  d["target_length"] = Series(r, [](const R& x) { return x.target_length; });
  d["tension_uav"] = Series(r, [](const R& x) { return x.tension_uav; });
  d["tension_drum"] = Series(r, [](const R& x) { return x.tension_drum; });
  d["tether_contacts"] = Series(r, [](const R& x) { return x.tether_contacts; });
  return d;
}

py::dict EventSeries(const std::vector<sim::EventRow>& r) {
  using R = sim::EventRow;
  std::vector<std::string_view> names;
  std::vector<std::string_view> details;
  std::size_t width = 1;
  for (const R& row : r) {
    names.push_back(EnumName(row.event));
    details.push_back(row.detail);
    width = std::max(width, row.detail.size());
  }
  py::dict d;
  d["t"] = Series(r, [](const R& x) { return x.t; });
  d["event"] = NewStringArray(names, 24);
  d["waypoint"] = Series(r, [](const R& x) { return x.waypoint; });
  d["value"] = Series(r, [](const R& x) { return x.value; });
  d["detail"] = NewStringArray(details, width);
  return d;
}

// (frames, joints, 3) positions with NaN on the drum, the on_drum mask, the tensions and the
// rest lengths.
py::dict TetherSeries(const MemoryRecorder& rows) {
  std::size_t joints = 0;
  for (const auto& frame : rows.tether) joints = std::max(joints, frame.size());
  const std::size_t frames = rows.tether.size();
  py::array_t<double> p = NewArray(frames, joints, 3);
  py::array_t<double> tension = NewArray(frames, joints);
  py::array_t<double> rest = NewArray(frames, joints);
  py::array_t<bool> on_drum({static_cast<py::ssize_t>(frames), static_cast<py::ssize_t>(joints)});
  double* pp = p.mutable_data();
  double* tp = tension.mutable_data();
  double* rp = rest.mutable_data();
  bool* dp = on_drum.mutable_data();
  constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
  for (const auto& frame : rows.tether) {
    for (std::size_t j = 0; j < joints; ++j) {
      const bool present = j < frame.size();
      const bool drum = !present || frame[j].on_drum;
      for (int k = 0; k < 3; ++k) *pp++ = drum ? kNan : frame[j].p_W[k];
      *tp++ = present ? frame[j].tension : kNan;
      *rp++ = present ? frame[j].rest_length : kNan;
      *dp++ = drum;
    }
  }
  py::dict d;
  d["t"] = Series(rows.tether_t, [](double t) { return t; });
  d["joints"] = p;
  d["on_drum"] = on_drum;
  d["tension"] = tension;
  d["rest_length"] = rest;
  return d;
}

py::dict SummaryDict(const sim::SimSummary& s) {
  py::dict d;
  d["status"] = std::string(sim::SimStatusName(s.status));
  d["sim_time_s"] = s.sim_time_s;
  d["wall_time_s"] = s.wall_time_s;
  d["real_time_factor"] = s.real_time_factor;
  d["targets_total"] = s.targets_total;
  d["targets_reached"] = s.targets_reached;
  d["targets_missed"] = s.targets_missed;
  d["backend"] = std::string(EnumName(s.backend));
  d["tracking"] = std::string(EnumName(s.tracking));
  d["step_s"] = s.step_s;
  d["steps"] = s.steps;
  d["message"] = s.message;
  return d;
}

std::ofstream OpenCsv(const std::filesystem::path& path) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error("cannot write " + path.string());
  return out;
}

// Writes the run folder `marsupial simulate` writes: config, mission, CSV files, summary.
std::filesystem::path Save(RunHandle& run, const std::filesystem::path& dir) {
  {
    py::gil_scoped_release release;
    std::filesystem::create_directories(dir);
    SaveScenario(dir / "config.yaml", run.scenario);
    SaveMission(dir / "mission.yaml", run.mission);
    std::ofstream uav = OpenCsv(dir / "uav.csv");
    std::ofstream ugv = OpenCsv(dir / "ugv.csv");
    std::ofstream events = OpenCsv(dir / "events.csv");
    std::ofstream tether = OpenCsv(dir / "tether.csv");
    eval::CsvRecorder csv(uav, ugv, events, tether);
    run.rows->Replay(csv);
    eval::WriteSummaryFile(dir / "summary.json",
                           {.summary = run.summary,
                            .winch_mode = run.scenario.sim.winch_mode,
                            .build = eval::CurrentBuild()});
  }
  run.dir = std::filesystem::absolute(dir);
  return *run.dir;
}

RunHandle Simulate(const py::object& mission_or_plan,
                   const std::optional<Scenario>& scenario_in,
                   const WorldHandle* world_in,
                   const py::object& stop,
                   const py::kwargs& sim_overrides) {
  RunHandle run;
  std::optional<WorldHandle> world;
  if (world_in != nullptr) world = *world_in;
  if (py::isinstance<PlanHandle>(mission_or_plan)) {
    const PlanHandle& plan = mission_or_plan.cast<const PlanHandle&>();
    if (plan.result.status != planner::PlanStatus::kSolved) {
      throw InputError(
          "plan", std::string(planner::ToString(plan.result.status)), "must be solved to be flown");
    }
    run.mission = eval::ToMission(plan.result);
    run.scenario = scenario_in ? *scenario_in : plan.scenario;
    if (!world && !scenario_in) world = plan.world;
  } else {
    run.mission = LoadMission(
        py::str(py::module_::import("os").attr("fspath")(mission_or_plan)).cast<std::string>());
    run.scenario = scenario_in ? *scenario_in : Scenario{};
  }
  if (!sim_overrides.empty()) {
    py::dict sim;
    sim["sim"] = sim_overrides;
    run.scenario = ScenarioFromDict(sim, &run.scenario);
  }
  // The field covers every waypoint, as in `marsupial simulate`; config.yaml records it.
  for (const Waypoint& w : run.mission.waypoints) {
    run.scenario.workspace = run.scenario.workspace.Including(w.p_WG).Including(w.p_WA);
  }
  run.scenario.Validate();
  run.mission.Validate();
  if (!world && !run.scenario.map.path.empty()) world = LoadWorldFor(run.scenario);
  const maps::World* simulated =
      world ? pipeline::SimulatedWorld(run.scenario, *world->world) : nullptr;
  PythonStop python_stop(stop);
  {
    py::gil_scoped_release release;
    const sim::Model model =
        sim::MakeModel(run.scenario.robot, run.scenario.tether, run.scenario.sim, simulated);
    sim::SimulationOptions options;
    options.should_stop = python_stop.Condition();
    if (run.scenario.start.p_WA) options.uav_start = *run.scenario.start.p_WA;
    run.summary = sim::Simulate(model, run.mission, std::move(options), run.rows.get());
  }
  python_stop.RaiseIfFailed();
  return run;
}

}  // namespace

void BindSimulate(py::module_& m) {
  py::class_<RunHandle>(m,
                        "Run",
                        "A flown mission: the recorded series as arrays (time t [s], positions "
                        "[m], velocities [m/s], tensions [N], angles [rad]) and the summary.")
      .def_property_readonly(
          "status",
          [](const RunHandle& r) { return std::string(sim::SimStatusName(r.summary.status)); },
          "'completed', 'timed_out', 'diverged' or 'interrupted'.")
      .def_property_readonly(
          "summary", [](const RunHandle& r) { return SummaryDict(r.summary); }, "summary.json.")
      .def_property_readonly(
          "uav",
          [](const RunHandle& r) { return UavSeries(r.rows->uav); },
          "uav.csv as arrays: t, p, v, a, q (w, x, y, z), target, waypoint, thrust, tension, "
          "airborne.")
      .def_property_readonly(
          "ugv",
          [](const RunHandle& r) { return UgvSeries(r.rows->ugv); },
          "ugv.csv as arrays: t, p, yaw, v, yaw_rate, target, waypoint, tether_length, "
          "tether_rate, target_length, tension_uav, tension_drum, tether_contacts.")
      .def_property_readonly(
          "events",
          [](const RunHandle& r) { return EventSeries(r.rows->events); },
          "events.csv as arrays: t, event (str), waypoint, value, detail (str).")
      .def_property_readonly(
          "tether",
          [](const RunHandle& r) { return TetherSeries(*r.rows); },
          "tether.csv as arrays: t (F,), joints (F, J, 3) with NaN where on the drum, on_drum "
          "(F, J), tension (F, J) [N], rest_length (F, J) [m] to the next joint; joint 0 at the "
          "UAV.")
      .def_property_readonly(
          "scenario", [](const RunHandle& r) { return r.scenario; }, "The scenario flown.")
      .def_property_readonly(
          "dir", [](const RunHandle& r) { return r.dir; }, "The run folder once saved, else None.")
      .def("save",
           &Save,
           py::arg("dir"),
           "Writes the run folder (config.yaml, mission.yaml, CSV files, summary.json) into "
           "`dir`, created when missing; returns its absolute path.")
      .def("__repr__", [](const RunHandle& r) {
        return "<marsupial.Run " + std::string(sim::SimStatusName(r.summary.status)) + ", " +
               std::to_string(r.summary.targets_reached) + " of " +
               std::to_string(r.summary.targets_total) + " targets>";
      });
  m.def("simulate",
        &Simulate,
        py::arg("mission_or_plan"),
        py::arg("scenario") = py::none(),
        py::kw_only(),
        py::arg("world") = nullptr,
        py::arg("stop") = py::none(),
        "Flies a solved Plan (in its scenario and world) or a mission file (in `scenario`, else\n"
        "the defaults on flat ground). Keyword arguments set keys of the scenario's sim block\n"
        "(backend='exact', step=0.002, ...). Releases the GIL; Ctrl-C raises\n"
        "KeyboardInterrupt within about 0.1 s; `stop()` returning True ends the run as\n"
        "'interrupted'. Raises InputError for bad input.");
}

}  // namespace marsupial::python
