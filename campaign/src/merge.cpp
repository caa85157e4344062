// MergeCampaignFolder: results.csv, the OMPL benchmark logs and the report from the task results.
#include "marsupial/campaign/merge.hpp"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <set>

#include <fmt/format.h>
#include <unistd.h>

#include "marsupial/campaign/campaign_report.hpp"
#include "marsupial/eval/build_info.hpp"
#include "marsupial/mission/atomic_file.hpp"

namespace marsupial::campaign {
namespace {

namespace fs = std::filesystem;

std::string CsvField(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) {
    if (c == '"') quoted += '"';
    quoted += c == '\n' ? ' ' : c;
  }
  return quoted + "\"";
}

// A STRING value of a benchmark log, which separates values by "; " and rows by lines.
std::string LogText(std::string text) {
  for (char& c : text) {
    if (c == ';' || c == '\n') c = ',';
  }
  return text;
}

const char* SqlType(FigureType type) {
  switch (type) {
    case FigureType::kReal:
      return "REAL";
    case FigureType::kInteger:
      return "INTEGER";
    case FigureType::kBoolean:
      return "BOOLEAN";
  }
  return "REAL";
}

// The run properties besides the figures, in the order written.
constexpr std::array<std::string_view, 5> kTextProperties{
    "task_index INTEGER", "seed INTEGER", "status STRING", "reason STRING", "plan_status STRING"};

std::string LocalDate() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  localtime_r(&now, &tm);
  char text[64] = {};
  std::strftime(text, sizeof(text), "%Y-%m-%d %H:%M:%S", &tm);
  return text;
}

std::string HostName() {
  char name[256] = {};
  if (gethostname(name, sizeof(name) - 1) != 0) return "UNKNOWN";
  return name;
}

std::string LogFileName(const std::string& map, const std::string& query) {
  return map + "." + query + ".log";
}

}  // namespace

FolderResults ReadFolderResults(const fs::path& dir) {
  FolderResults folder;
  folder.record = ReadCampaignFolder(dir);
  for (const FolderRecord::TaskEntry& task : folder.record.tasks) {
    const fs::path path = TaskResultPath(dir, task.key);
    std::error_code ec;
    if (fs::exists(path, ec)) {
      folder.results.emplace_back(ReadTaskResult(path));
    } else {
      folder.results.emplace_back();
    }
  }
  return folder;
}

std::string FormatResultsCsv(const FolderResults& folder) {
  std::string csv = "index,key,map,query,configuration,planner,seed,fly,status,reason,plan_status";
  for (const FigureColumn& column : kFigureColumns) csv += fmt::format(",{}", column.name);
  csv += "\n";
  for (std::size_t i = 0; i < folder.record.tasks.size(); ++i) {
    const FolderRecord::TaskEntry& task = folder.record.tasks[i];
    const std::optional<TaskResult>& result = folder.results[i];
    csv += fmt::format("{},{},{},{},{},{},{},{},",
                       task.index,
                       CsvField(task.key),
                       CsvField(task.map),
                       CsvField(task.query),
                       CsvField(task.configuration),
                       task.planner,
                       task.seed,
                       task.fly ? 1 : 0);
    if (!result) {
      csv += "missing,,";
      for (std::size_t c = 0; c < kFigureColumns.size(); ++c) csv += ",";
      csv += "\n";
      continue;
    }
    csv += fmt::format("{},{},{}",
                       EnumName(result->status),
                       CsvField(result->reason),
                       CsvField(result->plan_status));
    for (const FigureColumn& column : kFigureColumns) csv += "," + FormatFigure(*result, column);
    csv += "\n";
  }
  return csv;
}

std::string FormatOmplLog(const FolderResults& folder,
                          const std::string& map,
                          const std::string& query,
                          const std::string& host,
                          const std::string& date) {
  const FolderRecord& record = folder.record;
  std::vector<std::size_t> rows;
  std::set<std::uint64_t> seeds;
  double total_s = 0.0;
  for (std::size_t i = 0; i < record.tasks.size(); ++i) {
    if (record.tasks[i].map != map || record.tasks[i].query != query) continue;
    rows.push_back(i);
    seeds.insert(record.tasks[i].seed);
    if (folder.results[i])
      total_s += folder.results[i]->figures.count("task_time") > 0
                     ? folder.results[i]->figures.at("task_time")
                     : 0.0;
  }
  std::string log = fmt::format("marsupial version {}\n", eval::CurrentBuild().version);
  log += fmt::format("Experiment {}.{}\n", map, query);
  log += "2 experiment properties\n";
  log += fmt::format("map STRING = {}\nquery STRING = {}\n", map, query);
  log += fmt::format("Running on {}\nStarting at {}\n", host, date);
  log += fmt::format("<<<|\nmarsupial campaign {} (hash {})\n|>>>\n", record.source, record.hash);
  log += fmt::format("{} is the random seed\n", seeds.empty() ? 0 : *seeds.begin());
  log += fmt::format("{} seconds per run\n", record.time_limit_s);
  log += fmt::format("{} MB per run\n", record.memory_mib);
  log += fmt::format("{} runs per planner\n", seeds.size());
  log += fmt::format("{} seconds spent to collect the data\n", total_s);
  log += "0 enum types\n";
  log += fmt::format("{} planners\n", record.configurations.size());
  for (const FolderRecord::ConfigurationEntry& configuration : record.configurations) {
    log += configuration.name + "\n";
    log += fmt::format("{} common properties\n", configuration.overrides.size() + 1);
    log += fmt::format("planner = {}\n", configuration.planner);
    for (const auto& [key, value] : configuration.overrides) {
      log += fmt::format("{} = {}\n", key, LogText(value));
    }
    log +=
        fmt::format("{} properties for each run\n", kTextProperties.size() + kFigureColumns.size());
    for (const std::string_view property : kTextProperties) log += fmt::format("{}\n", property);
    for (const FigureColumn& column : kFigureColumns) {
      log += fmt::format("{} {}\n", column.name, SqlType(column.type));
    }
    std::string runs;
    int run_count = 0;
    for (const std::size_t i : rows) {
      const FolderRecord::TaskEntry& task = record.tasks[i];
      const std::optional<TaskResult>& result = folder.results[i];
      if (task.configuration != configuration.name || !result) continue;
      ++run_count;
      runs += fmt::format("{}; {}; {}; {}; {}; ",
                          task.index,
                          task.seed,
                          EnumName(result->status),
                          LogText(result->reason),
                          LogText(result->plan_status));
      for (const FigureColumn& column : kFigureColumns) {
        runs += FormatFigure(*result, column) + "; ";
      }
      runs += "\n";
    }
    log += fmt::format("{} runs\n{}.\n", run_count, runs);
  }
  return log;
}

MergeSummary MergeCampaignFolder(const fs::path& dir) {
  const FolderResults folder = ReadFolderResults(dir);
  MergeSummary summary;
  summary.csv = dir / "results.csv";
  WriteFileAtomically(summary.csv, FormatResultsCsv(folder));
  for (const std::optional<TaskResult>& result : folder.results) {
    ++summary.counts[result ? std::string(EnumName(result->status)) : "missing"];
  }
  std::vector<std::pair<std::string, std::string>> experiments;
  for (const FolderRecord::TaskEntry& task : folder.record.tasks) {
    const std::pair<std::string, std::string> experiment{task.map, task.query};
    if (std::find(experiments.begin(), experiments.end(), experiment) == experiments.end()) {
      experiments.push_back(experiment);
    }
  }
  fs::create_directories(dir / "ompl");
  const std::string host = HostName();
  const std::string date = LocalDate();
  for (const auto& [map, query] : experiments) {
    const fs::path path = dir / "ompl" / LogFileName(map, query);
    WriteFileAtomically(path, FormatOmplLog(folder, map, query, host, date));
    summary.logs.push_back(path);
  }
  summary.report = dir / "report.html";
  WriteFileAtomically(summary.report, RenderCampaignReport(folder));
  return summary;
}

}  // namespace marsupial::campaign
