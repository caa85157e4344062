// Task: one (map, query, configuration, seed) of a campaign, with a stable key.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "marsupial/campaign/campaign.hpp"
#include "marsupial/mission/scenario.hpp"

namespace marsupial::campaign {

/// One planning query under one configuration and seed.
struct Task {
  int index = 0;    ///< Position in the campaign's task list, from 0.
  std::string key;  ///< "<map>/<query>/<configuration>/s<seed>"; its folder under tasks/.
  std::string map;
  std::string query;
  std::string configuration;
  PlannerKind planner = PlannerKind::kRrtStar;
  std::uint64_t seed = 0;
  bool fly = false;   ///< Flown and validated once planned.
  Scenario scenario;  ///< Fully resolved and validated.
};

/// Every task of `campaign`, map by map, then query, configuration and seed: the tasks of one
/// map have consecutive indices.
std::vector<Task> ListTasks(const Campaign& campaign);

/// A hash (16 hex digits) of everything that decides the tasks' results: each task's key,
/// resolved scenario and fly switch, and the campaign's keep setting.
std::string CampaignHash(const Campaign& campaign, const std::vector<Task>& tasks);

/// Parses "I" or "I-J" (inclusive, 0 <= I <= J < task_count) given to `flag`; throws InputError.
std::pair<int, int> ParseIndexRange(const std::string& flag,
                                    const std::string& text,
                                    int task_count);

}  // namespace marsupial::campaign
