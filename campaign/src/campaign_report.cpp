// The campaign report's data blob (rates, box-plot samples, failures) and its report.html.
#include "marsupial/campaign/campaign_report.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <utility>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "marsupial/eval/report.hpp"

namespace marsupial::campaign {
namespace {

using Json = nlohmann::ordered_json;

constexpr std::string_view kSchema = "marsupial-campaign-report/1";

// Names in order of first appearance among the tasks.
template <typename Field>
std::vector<std::string> InTaskOrder(const FolderRecord& record, Field field) {
  std::vector<std::string> names;
  for (const FolderRecord::TaskEntry& task : record.tasks) {
    const std::string& name = field(task);
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  }
  return names;
}

std::vector<std::string> MapsOf(const FolderRecord& record) {
  return InTaskOrder(record,
                     [](const FolderRecord::TaskEntry& t) -> const std::string& { return t.map; });
}

std::vector<std::string> ConfigurationsOf(const FolderRecord& record) {
  return InTaskOrder(record, [](const FolderRecord::TaskEntry& t) -> const std::string& {
    return t.configuration;
  });
}

bool HasFigure(const std::optional<TaskResult>& result, std::string_view name, double value) {
  if (!result) return false;
  const auto found = result->figures.find(std::string(name));
  return found != result->figures.end() && found->second == value;
}

std::string Percent(int part, int whole) {
  return whole > 0 ? fmt::format("{:.1f}", 100.0 * part / whole) : "-";
}

Json RatesTable(const FolderResults& results) {
  Json rows = Json::array();
  for (const GroupRates& rates : RatesByMapAndConfiguration(results)) {
    rows.push_back({rates.map.empty() ? "all maps" : rates.map,
                    rates.configuration,
                    std::to_string(rates.tasks),
                    std::to_string(rates.solved),
                    Percent(rates.solved, rates.tasks),
                    std::to_string(rates.flown),
                    std::to_string(rates.validated),
                    Percent(rates.validated, rates.flown),
                    std::to_string(rates.failures)});
  }
  return {{"columns",
           {"map",
            "configuration",
            "tasks",
            "solved",
            "solved %",
            "flown",
            "validated",
            "validated % (of flown)",
            "failures"}},
          {"rows", rows}};
}

// The values of figure `name` of the tasks of `configuration` (and of `map`, unless empty).
Json Samples(const FolderResults& results,
             std::string_view name,
             const std::string& map,
             const std::string& configuration) {
  const std::string figure(name);
  Json values = Json::array();
  for (std::size_t i = 0; i < results.record.tasks.size(); ++i) {
    const FolderRecord::TaskEntry& task = results.record.tasks[i];
    const std::optional<TaskResult>& result = results.results[i];
    if (task.configuration != configuration || (!map.empty() && task.map != map) || !result) {
      continue;
    }
    const auto found = result->figures.find(figure);
    if (found != result->figures.end() && std::isfinite(found->second)) {
      values.push_back(found->second);
    }
  }
  return values;
}

// One plot per figure that some task has: per configuration over all maps (when there are several
// maps), then per map and configuration.
Json Plots(const FolderResults& results) {
  const std::vector<std::string> maps = MapsOf(results.record);
  const std::vector<std::string> configurations = ConfigurationsOf(results.record);
  std::vector<std::pair<std::string, bool>> groups;  // map, pooled
  if (maps.size() > 1) groups.emplace_back("", true);
  for (const std::string& map : maps) groups.emplace_back(map, false);
  Json plots = Json::array();
  for (const ReportFigure& figure : kReportFigures) {
    Json plot_groups = Json::array();
    bool any = false;
    for (const auto& [map, pooled] : groups) {
      for (const std::string& configuration : configurations) {
        Json values = Samples(results, figure.name, map, configuration);
        any = any || !values.empty();
        Json group = {{"configuration", configuration}, {"pooled", pooled}};
        if (!pooled) group["map"] = map;
        group["values"] = std::move(values);
        plot_groups.push_back(std::move(group));
      }
    }
    if (!any) continue;
    plots.push_back({{"id", figure.name},
                     {"title", figure.title},
                     {"unit", figure.unit},
                     {"groups", std::move(plot_groups)}});
  }
  return plots;
}

Json FailureTable(const FolderResults& results) {
  Json rows = Json::array();
  for (std::size_t i = 0; i < results.record.tasks.size(); ++i) {
    const FolderRecord::TaskEntry& task = results.record.tasks[i];
    const std::optional<TaskResult>& result = results.results[i];
    if (!IsFailure(result)) continue;
    std::string status = result ? std::string(EnumName(result->status)) : "missing";
    std::string reason = "no result.json: the task has not run, or was interrupted";
    if (result) reason = result->reason.empty() ? result->plan_status : result->reason;
    rows.push_back({std::to_string(task.index),
                    task.key,
                    task.map,
                    task.query,
                    task.configuration,
                    std::to_string(task.seed),
                    std::move(status),
                    std::move(reason)});
  }
  return {
      {"columns", {"index", "key", "map", "query", "configuration", "seed", "status", "reason"}},
      {"rows", rows}};
}

Json StatusCounts(const FolderResults& results) {
  std::vector<std::pair<std::string, int>> counts;
  for (const std::optional<TaskResult>& result : results.results) {
    const std::string status = result ? std::string(EnumName(result->status)) : "missing";
    const auto found = std::find_if(
        counts.begin(), counts.end(), [&](const auto& count) { return count.first == status; });
    if (found == counts.end()) {
      counts.emplace_back(status, 1);
    } else {
      ++found->second;
    }
  }
  Json out = Json::array();
  for (const auto& [status, count] : counts) out.push_back({{"status", status}, {"count", count}});
  return out;
}

std::string Title(const FolderRecord& record) {
  return "marsupial campaign: " + std::filesystem::path(record.source).filename().string();
}

}  // namespace

bool IsFailure(const std::optional<TaskResult>& result) {
  return !result ||
         (result->status != TaskStatus::kSolved && result->status != TaskStatus::kValidated);
}

std::vector<GroupRates> RatesByMapAndConfiguration(const FolderResults& results) {
  const FolderRecord& record = results.record;
  const std::vector<std::string> maps = MapsOf(record);
  const std::vector<std::string> configurations = ConfigurationsOf(record);
  std::vector<std::string> group_maps = maps;
  if (maps.size() > 1) group_maps.emplace_back();
  std::vector<GroupRates> out;
  for (const std::string& map : group_maps) {
    for (const std::string& configuration : configurations) {
      GroupRates rates{.map = map, .configuration = configuration};
      for (std::size_t i = 0; i < record.tasks.size(); ++i) {
        const FolderRecord::TaskEntry& task = record.tasks[i];
        if (task.configuration != configuration || (!map.empty() && task.map != map)) continue;
        const std::optional<TaskResult>& result = results.results[i];
        ++rates.tasks;
        if (HasFigure(result, "solved", 1.0)) ++rates.solved;
        if (task.fly) ++rates.flown;
        if (result && result->status == TaskStatus::kValidated) ++rates.validated;
        if (IsFailure(result)) ++rates.failures;
      }
      if (rates.tasks > 0) out.push_back(std::move(rates));
    }
  }
  return out;
}

std::string FormatCampaignReportData(const FolderResults& results) {
  const FolderRecord& record = results.record;
  Json data;
  data["schema"] = kSchema;
  data["title"] = Title(record);
  data["subtitle"] = fmt::format("{}: {} tasks, {} configurations, time limit {} s, hash {}",
                                 record.source,
                                 record.tasks.size(),
                                 record.configurations.size(),
                                 record.time_limit_s,
                                 record.hash);
  data["configurations"] = ConfigurationsOf(record);
  data["counts"] = StatusCounts(results);
  data["rates"] = RatesTable(results);
  data["plots"] = Plots(results);
  data["failures"] = FailureTable(results);
  return data.dump();
}

std::string RenderCampaignReport(const FolderResults& results) {
  return eval::RenderReportHtml(
      Title(results.record), FormatCampaignReportData(results), eval::ReportPage::kCampaign);
}

}  // namespace marsupial::campaign
