// `marsupial run`: plan a scenario, simulate the plan, evaluate the run and write its report.
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "marsupial/cli/command.hpp"
#include "marsupial/cli/commands.hpp"
#include "marsupial/eval/evaluate.hpp"
#include "marsupial/eval/metrics_json.hpp"
#include "marsupial/maps/builtin_worlds.hpp"
#include "marsupial/maps/world.hpp"
#include "marsupial/mission/atomic_file.hpp"
#include "marsupial/mission/input_error.hpp"
#include "marsupial/mission/mission_io.hpp"
#include "marsupial/mission/scenario_io.hpp"
#include "marsupial/planner/plan.hpp"
#include "marsupial/sim/model.hpp"
#include "marsupial/sim/simulation.hpp"

#include "run_files.hpp"
#include "sim_flags.hpp"

namespace marsupial::cli {
namespace {

using Clock = std::chrono::steady_clock;

constexpr const char* kDefaultWorld = "open_field";

struct RunFlags {
  std::string scenario;
  std::string world;
  std::string output = "run";
  SimFlags sim;
};

double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

// Progress lines on a terminal only; nothing when stderr is a file or a pipe.
class Progress {
 public:
  Progress() : enabled_(isatty(STDERR_FILENO) == 1) {}
  void Stage(const std::string& text) const {
    if (enabled_) std::cerr << "\r\033[K" << text << "\n";
  }
  void Line(const std::string& text) const {
    if (enabled_) std::cerr << "\r\033[K" << text << std::flush;
  }
  void Done() const {
    if (enabled_) std::cerr << "\r\033[K";
  }
  bool enabled() const { return enabled_; }

 private:
  bool enabled_;
};

// While alive, redraws "<what>: <elapsed> s<suffix>" four times a second on a terminal.
class ElapsedTicker {
 public:
  ElapsedTicker(const Progress& progress, std::string what, std::string suffix) {
    if (!progress.enabled()) return;
    thread_ = std::jthread([&progress, what = std::move(what), suffix = std::move(suffix)](
                               const std::stop_token& stop) {
      const auto start = Clock::now();
      while (!stop.stop_requested()) {
        progress.Line(fmt::format("{}: {:.1f} s{}", what, Seconds(start), suffix));
        std::this_thread::sleep_for(std::chrono::milliseconds(250));
      }
      progress.Done();
    });
  }

 private:
  std::jthread thread_;
};

// Passes rows on to the CSV files and shows simulated time against the mission's length.
class ProgressRecorder final : public sim::Recorder {
 public:
  ProgressRecorder(sim::Recorder& inner, const Progress& progress, double mission_time_s)
      : inner_(inner), progress_(progress), mission_time_s_(mission_time_s), start_(Clock::now()) {}
  void Uav(const sim::UavRow& row) override {
    inner_.Uav(row);
    if (!progress_.enabled()) return;
    const auto now = Clock::now();
    if (now - last_ < std::chrono::milliseconds(250)) return;
    last_ = now;
    const double wall = Seconds(start_);
    const double rate = wall > 0 ? row.t / wall : 0.0;
    std::string line = fmt::format("simulating: {:.1f} s simulated", row.t);
    if (mission_time_s_ > 0) {
      line += fmt::format(" of about {:.0f} s planned, waypoint {}", mission_time_s_, row.waypoint);
      if (rate > 0 && row.t < mission_time_s_) {
        line += fmt::format(", ETA {:.0f} s", (mission_time_s_ - row.t) / rate);
      }
    }
    line += fmt::format(" (x{:.1f} real time)", rate);
    progress_.Line(line);
  }
  void Ugv(const sim::UgvRow& row) override { inner_.Ugv(row); }
  void Event(const sim::EventRow& row) override { inner_.Event(row); }
  void Tether(double t, const std::vector<sim::TetherJointRow>& joints) override {
    inner_.Tether(t, joints);
  }
  void Flush() override { inner_.Flush(); }

 private:
  sim::Recorder& inner_;
  const Progress& progress_;
  double mission_time_s_;
  Clock::time_point start_;
  Clock::time_point last_{};
};

// The scenario of a built-in world: its map, workspace, start and goal, defaults elsewhere.
Scenario BuiltinScenario(const std::string& name) {
  if (!maps::IsBuiltinWorld(name)) {
    std::string names;
    for (const std::string& n : maps::BuiltinWorldNames()) names += (names.empty() ? "" : "|") + n;
    throw InputError("--world", name, "must be one of " + names);
  }
  const maps::BuiltinWorld world = maps::MakeBuiltinWorld(name, maps::DefaultBuiltinWorldDir());
  Scenario s;
  s.map.path = "builtin:" + name;
  s.workspace = {world.workspace.min, world.workspace.max};
  s.start.p_WG_xy = world.ugv_start.head<2>();
  s.start.yaw_WG = world.ugv_start_yaw;
  s.goal.p_WA = world.uav_goal;
  return s;
}

maps::World LoadWorld(const Scenario& scenario) {
  std::optional<maps::World> world = eval::LoadScenarioWorld(scenario);
  if (world) return std::move(*world);
  maps::WorldOptions options;
  return maps::MakeFlatWorld({scenario.workspace.min, scenario.workspace.max}, 0.05, options);
}

// Leaves metrics.json and report.html naming the stage that failed.
ExitCode Fail(const std::filesystem::path& dir,
              eval::RunStage stage,
              const std::string& reason,
              const Scenario& scenario) {
  eval::RunOutcome outcome;
  outcome.ok = false;
  outcome.failed = true;
  outcome.stage = stage;
  outcome.reason = reason;
  outcome.folder = dir.string();
  outcome.winch_mode = std::string(EnumName(scenario.sim.winch_mode));
  outcome.backend = std::string(EnumName(scenario.sim.backend));
  outcome.wall_time = NAN;
  outcome.real_time_factor = NAN;
  WriteFileAtomically(dir / "metrics.json", eval::FormatFailureJson(outcome));
  eval::WriteFailureReport(dir, outcome);
  std::cerr << "marsupial run: " << eval::ToString(stage) << " failed: " << reason << "\n";
  return ExitCode::kExpectedFailure;
}

std::ofstream OpenCsv(const std::filesystem::path& path) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error("cannot write " + path.string());
  return out;
}

ExitCode RunAll(const RunFlags& flags) {
  if (!flags.scenario.empty() && !flags.world.empty()) {
    throw InputError("--world", flags.world, "cannot be given with a scenario file");
  }
  Scenario scenario = flags.scenario.empty()
                          ? BuiltinScenario(flags.world.empty() ? kDefaultWorld : flags.world)
                          : LoadScenario(flags.scenario);
  // The plan is timed: auto tracking follows its law.
  ApplySimFlags(flags.sim, true, &scenario.sim);
  scenario.Validate();

  const Progress progress;
  const std::filesystem::path dir = flags.output;
  std::filesystem::create_directories(dir);
  SaveScenario(dir / "config.yaml", scenario);

  // Plan.
  const auto t_world = Clock::now();
  const maps::World world = [&] {
    const ElapsedTicker ticker(
        progress,
        fmt::format("loading the world ({})",
                    scenario.map.path.empty() ? "flat ground" : scenario.map.path),
        " (map, ground and distance field)");
    return LoadWorld(scenario);
  }();
  const double world_build_s = Seconds(t_world);
  progress.Stage(fmt::format("world ready in {:.1f} s", world_build_s));
  const planner::PlanResult plan = [&] {
    const ElapsedTicker ticker(
        progress,
        fmt::format("planning with {}", EnumName(scenario.planner.planner)),
        fmt::format(" (time limit {:.0f} s)", scenario.planner.time_limit_s));
    return planner::Plan(scenario, world);
  }();
  WriteFileAtomically(dir / "plan.json", PlanJson(scenario, plan, world_build_s).dump(2) + "\n");
  if (plan.status != planner::PlanStatus::kSolved) {
    return Fail(dir,
                eval::RunStage::kPlan,
                std::string(planner::ToString(plan.status)) + ": " + plan.reason,
                scenario);
  }
  const Mission mission = ToMission(plan);
  SaveMission(dir / "plan.yaml", mission);
  SaveMission(dir / "mission.yaml", mission);
  progress.Stage(fmt::format("planned {} waypoints in {:.2f} s: {}",
                             mission.waypoints.size(),
                             plan.planning_time_s + plan.optimization_time_s,
                             plan.reason));
  if (StopRequested()) return StopExitCode();

  // Simulate.
  const sim::Model model = sim::MakeModel(scenario.robot, scenario.tether, scenario.sim, &world);
  sim::SimSummary summary;
  {
    std::ofstream uav = OpenCsv(dir / "uav.csv");
    std::ofstream ugv = OpenCsv(dir / "ugv.csv");
    std::ofstream events = OpenCsv(dir / "events.csv");
    std::ofstream tether = OpenCsv(dir / "tether.csv");
    sim::CsvRecorder csv(uav, ugv, events, tether);
    const double mission_time_s = mission.HasTimes() ? *mission.waypoints.back().time_s : 0.0;
    ProgressRecorder recorder(csv, progress, mission_time_s);
    sim::SimulationOptions options;
    options.should_stop = [] { return StopRequested(); };
    if (scenario.start.p_WA) options.uav_start = *scenario.start.p_WA;
    summary = sim::Simulate(model, mission, std::move(options), &recorder);
    recorder.Flush();
  }
  progress.Done();
  const nlohmann::ordered_json summary_json = SummaryJson(summary, scenario.sim.winch_mode);

  WriteFileAtomically(dir / "summary.json", summary_json.dump(2) + "\n");
  progress.Stage(fmt::format("simulated {:.1f} s in {:.1f} s: {}, {} of {} targets",
                             summary.sim_time_s,
                             summary.wall_time_s,
                             sim::SimStatusName(summary.status),
                             summary.targets_reached,
                             summary.targets_total));
  if (summary.status == sim::SimStatus::kInterrupted) {
    Fail(dir, eval::RunStage::kSimulate, "interrupted", scenario);
    return StopRequested() ? StopExitCode() : ExitCode::kInterrupted;
  }

  // Evaluate and report; a simulation that did not complete is still evaluated up to its end.
  progress.Stage("evaluating");
  eval::Evaluation evaluation;
  try {
    evaluation = eval::EvaluateRunFolder(dir, &world);
  } catch (const std::exception& e) {
    return Fail(dir, eval::RunStage::kEvaluate, e.what(), scenario);
  }
  if (summary.status != sim::SimStatus::kCompleted) {
    evaluation.outcome.ok = false;
    evaluation.outcome.failed = true;
    evaluation.outcome.stage = eval::RunStage::kSimulate;
    evaluation.outcome.reason = std::string(sim::SimStatusName(summary.status)) +
                                (summary.message.empty() ? "" : ": " + summary.message);
    WriteFileAtomically(dir / "metrics.json",
                        eval::FormatMetricsJson(evaluation.metrics, evaluation.outcome));
  }
  std::cout << eval::FormatMetricsTable(evaluation.metrics, evaluation.outcome);
  std::cout << "run folder: " << dir.string() << " (report: " << (dir / "report.html").string()
            << ")\n";
  const bool passed = evaluation.outcome.ok && !evaluation.outcome.failed &&
                      evaluation.metrics.validation.validated;
  return passed ? ExitCode::kSuccess : ExitCode::kExpectedFailure;
}

}  // namespace

void AddRunCommand(CLI::App& app, CommandStatus& status) {
  auto flags = std::make_shared<RunFlags>();
  CLI::App* command = app.add_subcommand(
      "run", "Plan a scenario, simulate the plan, evaluate the run and write report.html");
  command->add_option("scenario", flags->scenario, "Scenario file; default: a built-in world");
  command->add_option("--world", flags->world, "Built-in world when no scenario is given")
      ->default_str(kDefaultWorld);
  command->add_option("-o,--output", flags->output, "Run folder")->capture_default_str();
  command->add_option(
      "--tracking", flags->sim.tracking, "auto|waypoints|trajectory (default from the scenario)");
  command->add_option("--winch",
                      flags->sim.winch,
                      "Winch mode with waypoint tracking: rtta|ptr (default: the scenario)");
  command->add_option("--backend", flags->sim.backend, "Tether physics: ode|exact");
  command->callback([flags, &status] { status.code = RunAll(*flags); });
}

}  // namespace marsupial::cli
