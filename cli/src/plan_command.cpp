// `marsupial plan` (one scenario) and `marsupial plan-campaign` (every reference query).
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "marsupial/cli/command.hpp"
#include "marsupial/cli/commands.hpp"
#include "marsupial/eval/build_info.hpp"
#include "marsupial/eval/plan_file.hpp"
#include "marsupial/maps/builtin_worlds.hpp"
#include "marsupial/maps/world.hpp"
#include "marsupial/mission/atomic_file.hpp"
#include "marsupial/mission/input_error.hpp"
#include "marsupial/mission/mission_io.hpp"
#include "marsupial/mission/reference_queries.hpp"
#include "marsupial/mission/scenario_io.hpp"
#include "marsupial/pipeline/builtin_scenario.hpp"
#include "marsupial/pipeline/load_world.hpp"
#include "marsupial/planner/plan.hpp"

namespace marsupial::cli {
namespace {

using Clock = std::chrono::steady_clock;

// Paths turning less than this in all [rad] have no meaningful relative smoothness gain.
constexpr double kMinTurning = 0.2;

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
    const planner::PathFigures& out = result.optimized_kept ? result.after : result.before;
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

// One row of the campaign table.
struct QueryOutcome {
  std::string map;
  std::string query;
  planner::PlanResult result;
};

double Median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

struct CampaignFlags {
  std::string data;
  std::string time_limit = "10";
  std::string only;
  std::string output;
};

// Writes the campaign's rows to `json_path` when given, its folder created when missing; a
// campaign stopped by a signal says so on stderr and exits with the signal's status.
ExitCode FinishCampaign(const std::string& json_path, const nlohmann::json& rows) {
  if (!json_path.empty()) {
    const std::filesystem::path json = json_path;
    if (json.has_parent_path()) CreateOutputFolder("--json", json.parent_path());
    WriteFileAtomically(json, rows.dump(1) + "\n");
  }
  if (!StopRequested()) return ExitCode::kSuccess;
  const auto stopped = std::count_if(rows.begin(), rows.end(), [](const nlohmann::json& row) {
    return row.at("status") == "interrupted";
  });
  std::cerr << fmt::format("marsupial plan-campaign: interrupted after {} whole queries\n",
                           rows.size() - static_cast<std::size_t>(stopped));
  return StopExitCode();
}

ExitCode RunCampaign(const CampaignFlags& flags) {
  const std::filesystem::path data = flags.data;
  const double time_limit = ParseFinite("--time-limit", flags.time_limit);
  if (time_limit <= 0.0) throw InputError("--time-limit", flags.time_limit, "must be > 0");
  const std::vector<std::string> stages = {
      "stage_1", "stage_2", "stage_3", "stage_4", "stage_5", "stage_6", "stage_7", "teatro_wall"};
  if (!flags.only.empty()) {
    std::vector<std::string> names = stages;
    for (const std::string& name : maps::BuiltinWorldNames()) names.push_back(name);
    if (std::find(names.begin(), names.end(), flags.only) == names.end()) {
      std::string list;
      for (const std::string& name : names) list += (list.empty() ? "" : ", ") + name;
      throw InputError("--only", flags.only, "must be one of " + list);
    }
  }
  if (!flags.output.empty()) {
    const std::filesystem::path json = flags.output;
    CheckOutputFolder("--json", json.has_parent_path() ? json.parent_path() : ".");
    if (std::filesystem::is_directory(json))
      throw InputError("--json", flags.output, "is a folder");
  }
  struct MapQueries {
    std::string name;
    Scenario base;
    std::vector<std::pair<std::string, Scenario>> queries;
  };
  std::vector<MapQueries> maps_to_run;
  for (const std::string& stage : stages) {
    if (!flags.only.empty() && flags.only != stage) continue;
    const std::filesystem::path scenarios = data / "scenarios";
    const std::string map_name = stage == "teatro_wall" ? "teatro" : stage;
    MapQueries m;
    m.name = stage;
    m.base.map.path = (data / "maps" / (map_name + ".bt")).string();
    m.base.workspace = LoadReferenceWorkspace(scenarios / (stage + "_workspace.yaml"));
    m.base.planner.time_limit_s = time_limit;
    const auto starts_path = scenarios / (stage + "_starts.yaml");
    const auto goals_path = scenarios / (stage + "_goals.yaml");
    for (const std::string& start_key : ListReferenceKeys(starts_path)) {
      for (const std::string& goal_key : ListReferenceKeys(goals_path)) {
        Scenario s = m.base;
        s.start = LoadReferenceStart(starts_path, start_key);
        s.goal = LoadReferenceGoal(goals_path, goal_key);
        m.queries.emplace_back(fmt::format("{} -> {}", start_key, goal_key), s);
      }
    }
    maps_to_run.push_back(std::move(m));
  }
  for (const std::string& name : maps::BuiltinWorldNames()) {
    if (!flags.only.empty() && flags.only != name) continue;
    MapQueries m;
    m.name = name;
    m.base = pipeline::BuiltinScenario(name);
    m.base.planner.time_limit_s = time_limit;
    m.queries.emplace_back("builtin start -> goal", m.base);
    maps_to_run.push_back(std::move(m));
  }

  nlohmann::json all = nlohmann::json::array();
  std::cout << fmt::format(
      "{:<12} {:>5} {:>8} {:>6} {:>7} {:>9} {:>9} {:>6} {:>8} {:>8} {:>8} {:>8} {:>8} {:>4}\n",
      "map",
      "query",
      "feasible",
      "solved",
      "refused",
      "first_s",
      "total_s",
      "kept%",
      "dur_gain",
      "turn_gain",
      "smo_gain",
      "best_gain",
      "clr_gain",
      "viol");
  for (MapQueries& m : maps_to_run) {
    m.base.Validate();
    const auto t_world = Clock::now();
    const maps::World world = pipeline::LoadWorld(m.base);
    const double world_s = Seconds(t_world);
    std::vector<double> first;
    std::vector<double> total;
    std::vector<double> duration_gain;
    std::vector<double> turning_gain;
    std::vector<double> smoothness_gain;
    std::vector<double> best_gain;  // the larger of the duration and smoothness gains
    std::vector<double> clearance_gain;
    int solved = 0;
    int refused = 0;
    int kept = 0;
    int violations = 0;
    std::vector<std::string> refusals;
    for (auto& [query, scenario] : m.queries) {
      // A signal before a query's search stops it at once: its row says `interrupted`.
      const planner::PlanResult r =
          planner::Plan(scenario, world, {.should_stop = [] { return StopRequested(); }});
      nlohmann::json row =
          nlohmann::json::parse(eval::FormatPlanJson(scenario, r, world_s, eval::CurrentBuild()));
      row["map"] = m.name;
      row["query"] = query;
      all.push_back(row);
      if (r.status == planner::PlanStatus::kInterrupted) break;
      // A path that the planner found but the exact check rejected.
      if (r.status == planner::PlanStatus::kVerificationFailed) ++violations;
      if (r.status == planner::PlanStatus::kSolved) {
        ++solved;
        first.push_back(r.time_to_first_solution_s);
        total.push_back(r.planning_time_s + r.optimization_time_s);
        if (r.optimized_kept) ++kept;
        const planner::PathFigures& out = r.optimized_kept ? r.after : r.before;
        if (r.before.duration_s > 0) {
          duration_gain.push_back(1.0 - out.duration_s / r.before.duration_s);
        }
        // Relative smoothness gains only where the sampled path turns at all.
        if (r.before.turning_angle > kMinTurning) {
          turning_gain.push_back(1.0 - out.turning_angle / r.before.turning_angle);
          smoothness_gain.push_back(1.0 - out.smoothness / r.before.smoothness);
        }
        best_gain.push_back(
            std::max(r.before.duration_s > 0 ? 1.0 - out.duration_s / r.before.duration_s : 0.0,
                     r.before.smoothness > 0 && r.before.turning_angle > kMinTurning
                         ? 1.0 - out.smoothness / r.before.smoothness
                         : 0.0));
        const double c_in =
            std::min({r.before.clearance.uav, r.before.clearance.ugv, r.before.clearance.tether});
        const double c_out = std::min({out.clearance.uav, out.clearance.ugv, out.clearance.tether});
        clearance_gain.push_back(c_out - c_in);
      } else if (r.status != planner::PlanStatus::kNoSolution &&
                 r.status != planner::PlanStatus::kVerificationFailed) {
        ++refused;
        refusals.push_back(query + ": " + planner::ToString(r.status) + ": " + r.reason);
      } else {
        refusals.push_back(query + ": FAILED " + planner::ToString(r.status) + ": " + r.reason);
      }
    }
    std::cout << fmt::format(
        "{:<12} {:>5} {:>8} {:>6} {:>7} {:>9.3f} {:>9.3f} {:>6.0f} {:>8.3f} {:>8.3f} {:>8.3f} "
        "{:>8.3f} {:>8.3f} {:>4}  (world {:.1f} s)\n",
        m.name,
        m.queries.size(),
        m.queries.size() - static_cast<std::size_t>(refused),
        solved,
        refused,
        Median(first),
        Median(total),
        solved > 0 ? 100.0 * kept / solved : 0.0,
        Median(duration_gain),
        Median(turning_gain),
        Median(smoothness_gain),
        Median(best_gain),
        Median(clearance_gain),
        violations,
        world_s);
    for (const std::string& line : refusals) std::cout << "    " << line << "\n";
    std::cout.flush();
    if (StopRequested()) break;
  }
  return FinishCampaign(flags.output, all);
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

void AddPlanCampaignCommand(CLI::App& app, CommandStatus& status) {
  auto flags = std::make_shared<CampaignFlags>();
  CLI::App* cmd = app.add_subcommand(
      "plan-campaign",
      "plan every start x goal pair of the reference scenarios and the built-in worlds; prints a "
      "table per map");
  cmd->add_option("data", flags->data, "shared data folder (maps/, scenarios/)")->required();
  cmd->add_option("--time-limit", flags->time_limit, "time limit per query [s] (default 10)");
  cmd->add_option("--only", flags->only, "run one map (stage_1 ... teatro_wall, or a built-in)");
  cmd->add_option("--json", flags->output, "write every query's plan.json fields to this file");
  cmd->callback([flags, &status] { status.code = RunCampaign(*flags); });
}

}  // namespace marsupial::cli
