// `marsupial verify`: an independent exact check of a mission's clearances and tether lengths.
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "marsupial/cli/command.hpp"
#include "marsupial/cli/commands.hpp"
#include "marsupial/maps/world.hpp"
#include "marsupial/mission/input_error.hpp"
#include "marsupial/mission/mission_io.hpp"
#include "marsupial/mission/scenario_io.hpp"
#include "marsupial/pipeline/load_world.hpp"
#include "marsupial/planner/plan.hpp"
#include "marsupial/planner/verify.hpp"

namespace marsupial::cli {
namespace {

struct VerifyFlags {
  std::string mission;
  std::string scenario;
  std::string map;
  std::string outlet;
  std::string uav_clearance;
  std::string ugv_clearance;
  std::string tether_clearance;
  bool no_ugv = false;
  bool nominal = false;
};

double ParseClearance(const std::string& flag, const std::string& text) {
  const double value = ParseFinite(flag, text);
  if (value < 0.0) throw InputError(flag, text, "must be >= 0");
  return value;
}

ExitCode RunVerify(const VerifyFlags& flags) {
  if (flags.scenario.empty() == flags.map.empty()) {
    throw InputError("--scenario/--map", "", "give exactly one of --scenario and --map");
  }
  const Mission mission = LoadMission(flags.mission);
  planner::VerifyOptions options;
  Scenario scenario;
  if (!flags.scenario.empty()) {
    scenario = LoadScenario(flags.scenario);
    options = planner::MakeVerifyOptions(scenario);
    if (scenario.map.path.empty()) {
      throw InputError(flags.scenario, 0, "map.path", "", "verify needs a map");
    }
  } else {
    scenario.map.path = flags.map;
    scenario.workspace = Box::Empty();
  }
  // The world of the scenario, its field grown to hold every waypoint (the field only bounds
  // which states need the exact search).
  for (const Waypoint& w : mission.waypoints) {
    scenario.workspace = scenario.workspace.Including(w.p_WG).Including(w.p_WA);
  }
  if (flags.scenario.empty()) scenario.workspace = scenario.workspace.Inflated(1.0);
  if (!flags.outlet.empty()) options.p_GO = ParseVector3("--outlet", flags.outlet);
  if (!flags.uav_clearance.empty()) {
    options.uav_clearance = ParseClearance("--uav-clearance", flags.uav_clearance);
  }
  if (!flags.ugv_clearance.empty()) {
    options.ugv_clearance = ParseClearance("--ugv-clearance", flags.ugv_clearance);
  }
  if (!flags.tether_clearance.empty()) {
    options.tether_clearance = ParseClearance("--tether-clearance", flags.tether_clearance);
  }
  if (flags.no_ugv) options.check_ugv = false;
  if (flags.nominal) options.robust.reset();

  const maps::World world = pipeline::LoadWorld(scenario);
  const planner::VerifyReport report =
      planner::VerifyPath(mission.waypoints, world.obstacles, options, &world.field);

  const auto shown = [](double value) {
    return value == std::numeric_limits<double>::infinity() ? std::string("-")
                                                            : fmt::format("{:.3f}", value);
  };
  std::cout << fmt::format(
      "{} waypoints, {} states checked; minimum clearance UAV {} m (required {:.2f}), UGV {} m "
      "(required {:.2f}), tether {} m (required {:.2f}){}; smallest length minus straight distance "
      "{:.3f} m{}\n",
      mission.waypoints.size(),
      report.states_checked,
      shown(report.minimum.uav),
      options.uav_clearance,
      shown(report.minimum.ugv),
      options.ugv_clearance,
      shown(report.minimum.tether),
      options.tether_clearance,
      options.robust ? fmt::format(" over the tracking tolerances (UAV {:.3f} m, length {:.3f} m)",
                                   options.robust->uav,
                                   options.robust->length)
                     : "",
      report.min_length_excess,
      options.robust ? " (length less its tolerance, distance plus the UAV's)" : "");
  for (const planner::Violation& v : report.violations) {
    std::cout << "violation " << planner::ToString(v.kind) << ": " << v.reason << "\n";
  }
  std::cout << (report.ok() ? "ok: no violation\n"
                            : fmt::format("{} violation(s)\n", report.violations.size()));
  return report.ok() ? ExitCode::kSuccess : ExitCode::kExpectedFailure;
}

}  // namespace

void AddVerifyCommand(CLI::App& app, CommandStatus& status) {
  auto flags = std::make_shared<VerifyFlags>();
  CLI::App* cmd = app.add_subcommand(
      "verify",
      "check a mission against the exact occupied voxels: clearances of UAV, UGV body and tether "
      "at every waypoint and every 0.05 m between, and lengths against the straight distance");
  cmd->add_option("mission", flags->mission, "mission or plan YAML")->required();
  cmd->add_option("--scenario", flags->scenario, "scenario YAML (map, clearances, robot)");
  cmd->add_option("--map", flags->map, "octree map (.bt); its _obstacles.bt companion is used");
  cmd->add_option("--outlet", flags->outlet, "winch outlet in the UGV frame X,Y,Z [m]");
  cmd->add_option("--uav-clearance", flags->uav_clearance, "required UAV clearance [m]");
  cmd->add_option("--ugv-clearance", flags->ugv_clearance, "required UGV body clearance [m]");
  cmd->add_option("--tether-clearance", flags->tether_clearance, "required tether clearance [m]");
  cmd->add_flag("--nominal",
                flags->nominal,
                "check the planned states only, not over the scenario's tracking tolerances");
  cmd->add_flag("--no-ugv", flags->no_ugv, "do not check the UGV body");
  cmd->callback([flags, &status] { status.code = RunVerify(*flags); });
}

}  // namespace marsupial::cli
