// The campaign folder: campaign.json (the campaign's hash and task list) and the task folders.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "marsupial/campaign/campaign.hpp"
#include "marsupial/campaign/task.hpp"

namespace marsupial::campaign {

/// What a campaign folder records of its campaign: enough to merge it without the file.
struct FolderRecord {
  /// One task, without its scenario.
  struct TaskEntry {
    int index = 0;
    std::string key, map, query, configuration, planner;
    std::uint64_t seed = 0;
    bool fly = false;
    bool operator==(const TaskEntry&) const = default;
  };
  /// One configuration: its OMPL planner and overrides.
  struct ConfigurationEntry {
    std::string name, planner;
    std::vector<std::pair<std::string, std::string>> overrides;
    bool operator==(const ConfigurationEntry&) const = default;
  };
  std::string hash;  ///< CampaignHash.
  std::string source;
  double time_limit_s = 0.0;
  std::uint64_t memory_mib = 0;
  std::vector<ConfigurationEntry> configurations;
  std::vector<TaskEntry> tasks;
  bool operator==(const FolderRecord&) const = default;
};

/// The record of `campaign` and its `tasks`.
FolderRecord MakeFolderRecord(const Campaign& campaign, const std::vector<Task>& tasks);

/// Creates `dir` and its campaign.json, or checks that the campaign.json there records the same
/// hash. Throws InputError ("<dir>/campaign.json: hash = ...: ...") for a folder of another
/// campaign or another version of this one, std::runtime_error when it cannot be written.
void PrepareCampaignFolder(const std::filesystem::path& dir, const FolderRecord& record);

/// Reads `dir`/campaign.json; throws InputError when it is missing or malformed.
FolderRecord ReadCampaignFolder(const std::filesystem::path& dir);

/// The folder of task `key` and its result file.
std::filesystem::path TaskFolder(const std::filesystem::path& dir, const std::string& key);
std::filesystem::path TaskResultPath(const std::filesystem::path& dir, const std::string& key);

/// The claims folder of one `campaign run`, named by its token: workers that share a range
/// take its tasks one at a time there, so each task is run once.
std::filesystem::path ClaimFolder(const std::filesystem::path& dir, const std::string& token);

/// Claims task `index` under `token`; false when another worker of that run holds it.
bool ClaimTask(const std::filesystem::path& dir, const std::string& token, int index);

/// Whether task `index` is claimed under `token`.
bool IsClaimed(const std::filesystem::path& dir, const std::string& token, int index);

/// Removes the claims of every run of the folder.
void RemoveClaims(const std::filesystem::path& dir);

}  // namespace marsupial::campaign
