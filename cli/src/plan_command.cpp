// `marsupial plan`: one scenario planned into plan.yaml and plan.json.
#include <chrono>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "marsupial/cli/command.hpp"
#include "marsupial/cli/commands.hpp"
#include "marsupial/eval/plan_file.hpp"
#include "marsupial/maps/world.hpp"
#include "marsupial/mission/input_error.hpp"
#include "marsupial/mission/mission_io.hpp"
#include "marsupial/mission/scenario_io.hpp"
#include "marsupial/pipeline/load_world.hpp"
#include "marsupial/planner/plan.hpp"

namespace marsupial::cli {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

struct PlanFlags {
  std::string scenario;
  std::string output = ".";
  std::string planner;
  std::string time_limit;
  std::string seed;
};

ExitCode RunPlan(const PlanFlags& flags) {
  Scenario scenario = LoadScenario(flags.scenario);
  if (!flags.planner.empty()) {
    const std::optional<PlannerKind> kind = EnumFromName<PlannerKind>(flags.planner);
    if (!kind) throw InputError("--planner", flags.planner, EnumRule<PlannerKind>());
    scenario.planner.planner = *kind;
  }
  if (!flags.time_limit.empty()) {
    scenario.planner.time_limit_s = ParseFinite("--time-limit", flags.time_limit);
    if (scenario.planner.time_limit_s <= 0.0) {
      throw InputError("--time-limit", flags.time_limit, "must be > 0");
    }
  }
  if (!flags.seed.empty()) {
    const double seed = ParseFinite("--seed", flags.seed);
    if (seed < 0 || seed != static_cast<double>(static_cast<std::uint64_t>(seed))) {
      throw InputError("--seed", flags.seed, "must be a non-negative integer");
    }
    scenario.seed = static_cast<std::uint64_t>(seed);
  }
  scenario.Validate();
  const std::filesystem::path dir = flags.output;
  CheckOutputFolder("--output", dir);

  const auto t_world = Clock::now();
  const maps::World world = pipeline::LoadWorld(scenario);
  const double world_build_s = Seconds(t_world);
  const planner::PlanResult result =
      planner::Plan(scenario, world, {.should_stop = [] { return StopRequested(); }});

  CreateOutputFolder("--output", dir);
  eval::WritePlanFiles(dir, scenario, result, world_build_s);

  std::cout << planner::ToString(result.status) << ": " << result.reason << "\n";
  if (result.status == planner::PlanStatus::kInterrupted) {
    return StopRequested() ? StopExitCode() : ExitCode::kInterrupted;
  }
  if (result.status == planner::PlanStatus::kSolved) {
    const planner::PathFigures& out = planner::OutputFigures(result);
    std::cout << fmt::format(
        "{} waypoints, UGV {:.2f} m, UAV {:.2f} m, {:.1f} s; first solution {:.3f} s, planning "
        "{:.3f} s, optimisation {:.3f} s, world {:.3f} s\n{}\n",
        result.waypoints.size(),
        out.ugv_length,
        out.uav_length,
        out.duration_s,
        result.time_to_first_solution_s,
        result.planning_time_s,
        result.optimization_time_s,
        world_build_s,
        result.optimization_note);
    return ExitCode::kSuccess;
  }
  return ExitCode::kExpectedFailure;
}

}  // namespace

void AddPlanCommand(CLI::App& app, CommandStatus& status) {
  auto flags = std::make_shared<PlanFlags>();
  CLI::App* cmd = app.add_subcommand(
      "plan", "plan a tethered UGV + UAV path for a scenario; writes plan.yaml and plan.json");
  cmd->add_option("scenario", flags->scenario, "scenario YAML")->required();
  cmd->add_option("-o,--output", flags->output, "output folder (default .)");
  cmd->add_option(
      "--planner", flags->planner, "rrtstar|rrtconnect|prmstar|bitstar|informedrrtstar");
  cmd->add_option("--time-limit", flags->time_limit, "planning time limit [s]");
  cmd->add_option("--seed", flags->seed, "seed of every random choice");
  cmd->callback([flags, &status] { status.code = RunPlan(*flags); });
}

}  // namespace marsupial::cli
