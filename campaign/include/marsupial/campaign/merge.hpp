// MergeCampaignFolder: every task's result gathered into results.csv, OMPL logs and a report.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "marsupial/campaign/campaign_folder.hpp"
#include "marsupial/campaign/task_result.hpp"

namespace marsupial::campaign {

/// The results of a campaign folder, one per task of its record (nothing where none was written).
struct FolderResults {
  FolderRecord record;
  std::vector<std::optional<TaskResult>> results;
};

/// Reads campaign.json and every task's result.json under `dir`.
FolderResults ReadFolderResults(const std::filesystem::path& dir);

/// results.csv: a header, then one row per task in index order: index, key, map, query,
/// configuration, planner, seed, fly, status (`missing` without a result), reason,
/// plan_status and the kFigureColumns.
std::string FormatResultsCsv(const FolderResults& results);

/// The OMPL benchmark log (ompl::tools::Benchmark's format) of map `map` and query `query`: one
/// planner per configuration, one run per task with a result, its figures as run properties.
/// `host` and `date` fill "Running on" and "Starting at".
std::string FormatOmplLog(const FolderResults& results,
                          const std::string& map,
                          const std::string& query,
                          const std::string& host,
                          const std::string& date);

/// What MergeCampaignFolder wrote and counted.
struct MergeSummary {
  std::filesystem::path csv;
  std::vector<std::filesystem::path> logs;
  std::filesystem::path report;       ///< report.html (campaign_report.hpp).
  std::map<std::string, int> counts;  ///< Tasks by status name, `missing` included.
};

/// Writes `dir`/results.csv, `dir`/ompl/<map>.<query>.log (one per map and query) and
/// `dir`/report.html (RenderCampaignReport).
MergeSummary MergeCampaignFolder(const std::filesystem::path& dir);

}  // namespace marsupial::campaign
