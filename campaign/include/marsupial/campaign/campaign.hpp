// Campaign: the maps, queries, planner configurations and seeds of an evaluation, as plain data.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "marsupial/mission/enum_names.hpp"
#include "marsupial/mission/goal_config.hpp"
#include "marsupial/mission/scenario.hpp"
#include "marsupial/mission/start_config.hpp"

namespace marsupial::campaign {

/// What a task's folder keeps once the task has ended.
enum class Keep {
  kResults,  ///< plan.json, summary.json, metrics.json and the task's result.json.
  kAll,      ///< Every file of the run folder.
};

}  // namespace marsupial::campaign

template <>
struct marsupial::EnumNames<marsupial::campaign::Keep> {
  static constexpr std::array<std::pair<campaign::Keep, std::string_view>, 2> kNames{{
      {campaign::Keep::kResults, "results"},
      {campaign::Keep::kAll, "all"},
  }};
};

namespace marsupial::campaign {

/// One planning query of a map.
struct Query {
  std::string name;  ///< Unique within its map ("test_1.pos_final_2", "builtin").
  StartConfig start;
  GoalConfig goal;
};

/// A map with its queries; `scenario` holds its map files and workspace.
struct CampaignMap {
  std::string name;  ///< Unique within the campaign.
  Scenario scenario;
  std::vector<Query> queries;
  std::optional<bool> fly;  ///< Overrides the campaign's `fly` for this map's tasks.
};

/// A planner configuration: an OMPL planner and overrides of planner.* and optimizer.* keys.
struct PlannerSetup {
  std::string name;  ///< Unique within the campaign.
  PlannerKind planner = PlannerKind::kRrtStar;
  /// The overrides as given: dotted key and YAML value, in file order.
  std::vector<std::pair<std::string, std::string>> overrides;
  PlannerConfig planner_config;      ///< The base's planner block with the overrides applied.
  OptimizerConfig optimizer_config;  ///< The base's optimizer block with the overrides applied.
  std::optional<bool> fly;           ///< Overrides the map's and the campaign's `fly`.
};

/// What the supervisor allows each task.
struct TaskLimits {
  double wall_time_s = 0.0;         ///< Killed after this [s]; 0: chosen from time limit and fly.
  std::uint64_t memory_mib = 4096;  ///< Address-space limit of the task's process [MiB].
};

/// A campaign file, read and checked (docs/campaigns.md).
struct Campaign {
  std::string source;  ///< The campaign file.
  Scenario base;       ///< The blocks applied to every task.
  std::vector<CampaignMap> maps;
  std::vector<PlannerSetup> configurations;
  std::vector<std::uint64_t> seeds{0};
  double time_limit_s = PlannerConfig{}.time_limit_s;  ///< planner.time_limit of every task [s].
  bool fly = false;                                    ///< Fly and validate each solved plan.
  Keep keep = Keep::kResults;
  TaskLimits limits;
};

/// The wall-time limit of one task [s]: limits.wall_time_s, or when 0, 3 x the planning time
/// limit plus 120 s, plus 1800 s for a flown task.
double TaskWallTimeLimit(const Campaign& campaign, bool fly);

}  // namespace marsupial::campaign
