// Task: the campaign's task list, its hash and index ranges.
#include "marsupial/campaign/task.hpp"

#include <charconv>

#include <fmt/format.h>

#include "marsupial/mission/input_error.hpp"
#include "marsupial/mission/scenario_io.hpp"

namespace marsupial::campaign {
namespace {

// FNV-1a, 64 bits.
std::uint64_t Hash(std::uint64_t hash, const std::string& text) {
  constexpr std::uint64_t kPrime = 0x100000001b3ULL;
  for (const char c : text) {
    hash ^= static_cast<unsigned char>(c);
    hash *= kPrime;
  }
  return hash;
}

Scenario TaskScenario(const Campaign& campaign,
                      const CampaignMap& map,
                      const Query& query,
                      const PlannerSetup& setup,
                      std::uint64_t seed) {
  Scenario scenario = campaign.base;
  scenario.map = map.scenario.map;
  scenario.map.unknown_space = campaign.base.map.unknown_space;
  scenario.workspace = map.scenario.workspace;
  scenario.start = query.start;
  scenario.goal = query.goal;
  scenario.planner = setup.planner_config;
  scenario.planner.time_limit_s = campaign.time_limit_s;
  scenario.optimizer = setup.optimizer_config;
  scenario.seed = seed;
  return scenario;
}

}  // namespace

std::vector<Task> ListTasks(const Campaign& campaign) {
  std::vector<Task> tasks;
  for (const CampaignMap& map : campaign.maps) {
    for (const Query& query : map.queries) {
      for (const PlannerSetup& setup : campaign.configurations) {
        for (const std::uint64_t seed : campaign.seeds) {
          Task task;
          task.index = static_cast<int>(tasks.size());
          task.key = fmt::format("{}/{}/{}/s{}", map.name, query.name, setup.name, seed);
          task.map = map.name;
          task.query = query.name;
          task.configuration = setup.name;
          task.planner = setup.planner;
          task.seed = seed;
          task.fly = setup.fly.value_or(map.fly.value_or(campaign.fly));
          task.scenario = TaskScenario(campaign, map, query, setup, seed);
          task.scenario.Validate();
          tasks.push_back(std::move(task));
        }
      }
    }
  }
  return tasks;
}

std::string CampaignHash(const Campaign& campaign, const std::vector<Task>& tasks) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  hash = Hash(hash, std::string(EnumName(campaign.keep)));
  for (const Task& task : tasks) {
    hash = Hash(hash, task.key);
    hash = Hash(hash, task.fly ? "fly" : "plan");
    hash = Hash(hash, FormatScenario(task.scenario));
  }
  return fmt::format("{:016x}", hash);
}

std::pair<int, int> ParseIndexRange(const std::string& flag,
                                    const std::string& text,
                                    int task_count) {
  const std::string rule = fmt::format(
      "must be I or I-J with 0 <= I <= J <= {} (the campaign's last task)", task_count - 1);
  const auto parse = [&](std::string_view part) {
    int value = -1;
    const auto result = std::from_chars(part.data(), part.data() + part.size(), value);
    if (part.empty() || result.ec != std::errc() || result.ptr != part.data() + part.size()) {
      throw InputError(flag, text, rule);
    }
    return value;
  };
  const std::string_view view(text);
  const auto dash = view.find('-');
  const int first = parse(view.substr(0, dash));
  const int last = dash == std::string_view::npos ? first : parse(view.substr(dash + 1));
  if (first < 0 || first > last || last >= task_count) throw InputError(flag, text, rule);
  return {first, last};
}

}  // namespace marsupial::campaign
