// `marsupial run`: plan a scenario, simulate the plan, evaluate the run and write its report.
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <unistd.h>

#include "marsupial/cli/command.hpp"
#include "marsupial/cli/commands.hpp"
#include "marsupial/eval/evaluate.hpp"
#include "marsupial/eval/metrics_json.hpp"
#include "marsupial/maps/world.hpp"
#include "marsupial/mission/input_error.hpp"
#include "marsupial/mission/scenario_io.hpp"
#include "marsupial/pipeline/builtin_scenario.hpp"
#include "marsupial/pipeline/load_world.hpp"
#include "marsupial/pipeline/run.hpp"
#include "marsupial/sim/recorder.hpp"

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

// Shows simulated time against the mission's length while the rows go to the run folder.
class ProgressRecorder final : public sim::Recorder {
 public:
  explicit ProgressRecorder(const Progress& progress) : progress_(progress), start_(Clock::now()) {}
  void SetMissionTime(double mission_time_s) { mission_time_s_ = mission_time_s; }
  void Uav(const sim::UavRow& row) override {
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
  void Ugv(const sim::UgvRow& /*row*/) override {}
  void Event(const sim::EventRow& /*row*/) override {}
  void Tether(double /*t*/, const std::vector<sim::TetherJointRow>& /*joints*/) override {}
  void Flush() override {}
  void Restart() { start_ = Clock::now(); }

 private:
  const Progress& progress_;
  double mission_time_s_ = 0.0;
  Clock::time_point start_;
  Clock::time_point last_{};
};

ExitCode RunAll(const RunFlags& flags) {
  if (!flags.scenario.empty() && !flags.world.empty()) {
    throw InputError("--world", flags.world, "cannot be given with a scenario file");
  }
  Scenario scenario =
      flags.scenario.empty()
          ? pipeline::BuiltinScenario(flags.world.empty() ? kDefaultWorld : flags.world)
          : LoadScenario(flags.scenario);
  // The plan is timed: auto tracking follows its law.
  ApplySimFlags(flags.sim, true, &scenario.sim);
  scenario.Validate();
  CheckOutputFolder("--output", flags.output);

  const Progress progress;
  const auto t_world = Clock::now();
  const maps::World world = [&] {
    const ElapsedTicker ticker(
        progress,
        fmt::format("loading the world ({})",
                    scenario.map.path.empty() ? "flat ground" : scenario.map.path),
        " (map, ground and distance field)");
    return pipeline::LoadWorld(scenario);
  }();
  const double world_build_s = Seconds(t_world);
  progress.Stage(fmt::format("world ready in {:.1f} s", world_build_s));

  ProgressRecorder observer(progress);
  std::optional<ElapsedTicker> ticker;
  pipeline::RunOptions options;
  options.output_dir = flags.output;
  options.should_stop = [] { return StopRequested(); };
  options.world_build_s = world_build_s;
  options.observer = &observer;
  options.on_mission = [&observer](const Mission& mission) {
    observer.SetMissionTime(mission.HasTimes() ? *mission.waypoints.back().time_s : 0.0);
  };
  options.on_stage = [&](eval::RunStage stage, bool began, const std::string& line) {
    if (stage == eval::RunStage::kPlan && began) {
      ticker.emplace(progress, line.substr(0, line.find(" (")), line.substr(line.find(" (")));
      return;
    }
    ticker.reset();
    if (stage == eval::RunStage::kSimulate && began) {
      observer.Restart();
      return;
    }
    if (stage == eval::RunStage::kPlan || stage == eval::RunStage::kSimulate) {
      progress.Done();
      progress.Stage(line);
    } else {
      progress.Stage(line);
    }
  };
  const pipeline::RunResult result = [&] {
    pipeline::RunResult r = pipeline::Run(scenario, world, options);
    ticker.reset();
    return r;
  }();
  progress.Done();
  if (result.interrupted) {
    std::cerr << "marsupial run: interrupted\n";
    return StopRequested() ? StopExitCode() : ExitCode::kInterrupted;
  }
  if (!result.evaluation) {
    std::cerr << "marsupial run: " << eval::ToString(*result.failed_stage)
              << " failed: " << result.reason << "\n";
    return ExitCode::kExpectedFailure;
  }
  const eval::Evaluation& evaluation = *result.evaluation;
  std::cout << eval::FormatMetricsTable(evaluation.metrics, evaluation.outcome);
  std::cout << "run folder: " << options.output_dir.string()
            << " (report: " << (options.output_dir / "report.html").string() << ")\n";
  return result.ok && evaluation.metrics.validation.validated ? ExitCode::kSuccess
                                                              : ExitCode::kExpectedFailure;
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
