// `marsupial simulate`: runs a mission in the physics simulator and writes a run folder.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include "marsupial/cli/command.hpp"
#include "marsupial/cli/commands.hpp"
#include "marsupial/eval/csv_recorder.hpp"
#include "marsupial/eval/summary_file.hpp"
#include "marsupial/maps/world.hpp"
#include "marsupial/mission/atomic_file.hpp"
#include "marsupial/mission/input_error.hpp"
#include "marsupial/mission/mission_io.hpp"
#include "marsupial/mission/scenario_io.hpp"
#include "marsupial/pipeline/load_world.hpp"
#include "marsupial/sim/live_command.hpp"
#include "marsupial/sim/model.hpp"
#include "marsupial/sim/simulation.hpp"

#include "sim_flags.hpp"

namespace marsupial::cli {
namespace {

struct SimulateFlags {
  std::string mission;
  std::string map;
  std::string config;
  SimFlags sim;
  std::string output = "simulation";
  std::string commands;
  std::string waypoints = "0";
  bool realtime = false;
};

// The box the world's distance field covers: around every waypoint, 2 m beyond.
Box MissionBox(const Mission& mission) {
  Box box = Box::Empty();
  for (const Waypoint& w : mission.waypoints) {
    box = box.Including(w.p_WG).Including(w.p_WA);
  }
  return box.Inflated(2.0);
}

std::ofstream OpenCsv(const std::filesystem::path& path) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw InputError(path.string(), 0, "file", "", "cannot be written");
  return out;
}

ExitCode RunSimulate(const SimulateFlags& flags) {
  Scenario scenario;
  if (!flags.config.empty()) scenario = LoadScenario(flags.config);
  if (!flags.map.empty()) scenario.map.path = flags.map;
  if (flags.realtime) scenario.sim.realtime = true;
  const int waypoints = ParseCount("--waypoints", flags.waypoints);
  Mission mission = LoadMission(flags.mission);
  ApplySimFlags(flags.sim, mission.HasTimes(), &scenario.sim);
  scenario.Validate();
  const std::filesystem::path dir = flags.output;
  CheckOutputFolder("--output", dir);
  if (waypoints > 0 && waypoints < static_cast<int>(mission.waypoints.size())) {
    mission.waypoints.resize(static_cast<std::size_t>(waypoints));
  }

  // The field covers the scenario's workspace (with every waypoint in it); without a scenario
  // file, the mission's box. config.yaml records it, so `evaluate` builds the same world.
  if (flags.config.empty()) {
    scenario.workspace = MissionBox(mission);
  } else {
    for (const Waypoint& w : mission.waypoints) {
      scenario.workspace = scenario.workspace.Including(w.p_WG).Including(w.p_WA);
    }
  }
  std::optional<maps::World> world;
  if (!scenario.map.path.empty()) world = pipeline::LoadWorld(scenario);
  const sim::Model model =
      sim::MakeModel(scenario.robot, scenario.tether, scenario.sim, world ? &*world : nullptr);

  // Live commands are opened before the run folder is written, so a bad pipe leaves none.
  std::unique_ptr<sim::FdCommandSource> commands;
  int command_fd = -1;
  if (flags.commands == "-") {
    commands = std::make_unique<sim::FdCommandSource>(STDIN_FILENO, "stdin");
  } else if (!flags.commands.empty()) {
    // Read-write, so the pipe never reads as closed: writers may come and go during the run.
    command_fd = open(flags.commands.c_str(), O_RDWR | O_NONBLOCK);
    if (command_fd < 0) throw InputError("--commands", flags.commands, "cannot be opened");
    commands = std::make_unique<sim::FdCommandSource>(command_fd, flags.commands);
  }

  CreateOutputFolder("--output", dir);
  SaveScenario(dir / "config.yaml", scenario);
  SaveMission(dir / "mission.yaml", mission);
  std::ofstream uav = OpenCsv(dir / "uav.csv");
  std::ofstream ugv = OpenCsv(dir / "ugv.csv");
  std::ofstream events = OpenCsv(dir / "events.csv");
  std::ofstream tether = OpenCsv(dir / "tether.csv");
  eval::CsvRecorder recorder(uav, ugv, events, tether);

  sim::SimulationOptions options;
  options.should_stop = [] { return StopRequested(); };
  options.commands = commands.get();
  const sim::SimSummary summary = sim::Simulate(model, mission, std::move(options), &recorder);
  if (command_fd >= 0) close(command_fd);

  recorder.Flush();
  eval::WriteSummaryFile(
      dir / "summary.json",
      {.summary = summary, .winch_mode = scenario.sim.winch_mode, .build = eval::CurrentBuild()});
  std::cout << fmt::format(
      "{}: {} of {} targets reached, {:.1f} s simulated in {:.1f} s (real-time factor {:.2f}), "
      "{} backend{}\n",
      sim::SimStatusName(summary.status),
      summary.targets_reached,
      summary.targets_total,
      summary.sim_time_s,
      summary.wall_time_s,
      summary.real_time_factor,
      EnumName(summary.backend),
      summary.message.empty() ? "" : ": " + summary.message);

  switch (summary.status) {
    case sim::SimStatus::kCompleted:
      return summary.targets_missed == 0 ? ExitCode::kSuccess : ExitCode::kExpectedFailure;
    case sim::SimStatus::kInterrupted:
      return StopRequested() ? StopExitCode() : ExitCode::kInterrupted;
    default:
      return ExitCode::kExpectedFailure;
  }
}

}  // namespace

void AddSimulateCommand(CLI::App& app, CommandStatus& status) {
  auto flags = std::make_shared<SimulateFlags>();
  CLI::App* command =
      app.add_subcommand("simulate", "Run a mission in the physics simulator; write a run folder");
  command->add_option("mission", flags->mission, "Mission file (reference format)")->required();
  command->add_option("--map", flags->map, "Octree map (.bt/.ot) or builtin:<name>; default flat");
  command->add_option("--config", flags->config, "Scenario file (robot, tether and sim blocks)");
  command->add_option(
      "--tracking", flags->sim.tracking, "auto|waypoints|trajectory (default from the config)");
  command->add_option(
      "--winch", flags->sim.winch, "Winch mode with waypoint tracking: rtta|ptr (default: config)");
  command->add_option("--backend", flags->sim.backend, "Tether physics: ode|exact");
  command->add_option("-o,--output", flags->output, "Run folder")->capture_default_str();
  command->add_option(
      "--commands", flags->commands, "Live JSON-lines commands: - for stdin or a named pipe");
  command
      ->add_option(
          "--waypoints", flags->waypoints, "Fly only the mission's first N waypoints (0: all)")
      ->capture_default_str();
  command->add_flag("--realtime", flags->realtime, "Pace the run to the wall clock");
  command->callback([flags, &status] { status.code = RunSimulate(*flags); });
}

}  // namespace marsupial::cli
