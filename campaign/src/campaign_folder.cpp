// The campaign folder: campaign.json written, read back and checked against a campaign.
#include "marsupial/campaign/campaign_folder.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include <fcntl.h>
#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "marsupial/mission/atomic_file.hpp"
#include "marsupial/mission/input_error.hpp"

namespace marsupial::campaign {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view kSchema = "marsupial.campaign/1";
constexpr const char* kClaims = "claims";

std::string FormatRecord(const FolderRecord& record) {
  nlohmann::ordered_json json;
  json["schema"] = kSchema;
  json["hash"] = record.hash;
  json["source"] = record.source;
  json["time_limit"] = record.time_limit_s;
  json["memory_limit_mib"] = record.memory_mib;
  json["configurations"] = nlohmann::ordered_json::array();
  for (const FolderRecord::ConfigurationEntry& c : record.configurations) {
    nlohmann::ordered_json overrides = nlohmann::ordered_json::array();
    for (const auto& [key, value] : c.overrides) overrides.push_back({key, value});
    json["configurations"].push_back(
        {{"name", c.name}, {"planner", c.planner}, {"overrides", overrides}});
  }
  json["tasks"] = nlohmann::ordered_json::array();
  for (const FolderRecord::TaskEntry& t : record.tasks) {
    json["tasks"].push_back({{"index", t.index},
                             {"key", t.key},
                             {"map", t.map},
                             {"query", t.query},
                             {"configuration", t.configuration},
                             {"planner", t.planner},
                             {"seed", t.seed},
                             {"fly", t.fly}});
  }
  return json.dump(1) + "\n";
}

FolderRecord ParseRecord(const nlohmann::json& json) {
  FolderRecord record;
  record.hash = json.at("hash").get<std::string>();
  record.source = json.at("source").get<std::string>();
  record.time_limit_s = json.at("time_limit").get<double>();
  record.memory_mib = json.at("memory_limit_mib").get<std::uint64_t>();
  for (const nlohmann::json& c : json.at("configurations")) {
    FolderRecord::ConfigurationEntry entry;
    entry.name = c.at("name").get<std::string>();
    entry.planner = c.at("planner").get<std::string>();
    for (const nlohmann::json& pair : c.at("overrides")) {
      entry.overrides.emplace_back(pair.at(0).get<std::string>(), pair.at(1).get<std::string>());
    }
    record.configurations.push_back(std::move(entry));
  }
  for (const nlohmann::json& t : json.at("tasks")) {
    record.tasks.push_back({.index = t.at("index").get<int>(),
                            .key = t.at("key").get<std::string>(),
                            .map = t.at("map").get<std::string>(),
                            .query = t.at("query").get<std::string>(),
                            .configuration = t.at("configuration").get<std::string>(),
                            .planner = t.at("planner").get<std::string>(),
                            .seed = t.at("seed").get<std::uint64_t>(),
                            .fly = t.at("fly").get<bool>()});
  }
  return record;
}

}  // namespace

FolderRecord MakeFolderRecord(const Campaign& campaign, const std::vector<Task>& tasks) {
  FolderRecord record;
  record.hash = CampaignHash(campaign, tasks);
  record.source = campaign.source;
  record.time_limit_s = campaign.time_limit_s;
  record.memory_mib = campaign.limits.memory_mib;
  for (const PlannerSetup& setup : campaign.configurations) {
    record.configurations.push_back({.name = setup.name,
                                     .planner = std::string(EnumName(setup.planner)),
                                     .overrides = setup.overrides});
  }
  for (const Task& task : tasks) {
    record.tasks.push_back({.index = task.index,
                            .key = task.key,
                            .map = task.map,
                            .query = task.query,
                            .configuration = task.configuration,
                            .planner = std::string(EnumName(task.planner)),
                            .seed = task.seed,
                            .fly = task.fly});
  }
  return record;
}

FolderRecord ReadCampaignFolder(const fs::path& dir) {
  const fs::path path = dir / "campaign.json";
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(path.string(), 0, "", "", "cannot open the file (not a campaign folder)");
  std::ostringstream text;
  text << in.rdbuf();
  const nlohmann::json json = nlohmann::json::parse(text.str(), nullptr, false);
  if (json.is_discarded() || !json.is_object() || json.value("schema", "") != kSchema) {
    throw InputError(path.string(), 0, "", "", "is not a " + std::string(kSchema) + " file");
  }
  try {
    return ParseRecord(json);
  } catch (const nlohmann::json::exception& error) {
    throw InputError(path.string(), 0, "", "", error.what());
  }
}

void PrepareCampaignFolder(const fs::path& dir, const FolderRecord& record) {
  const fs::path path = dir / "campaign.json";
  std::error_code ec;
  if (fs::exists(path, ec)) {
    const FolderRecord found = ReadCampaignFolder(dir);
    if (found.hash != record.hash) {
      throw InputError(path.string(),
                       0,
                       "hash",
                       found.hash,
                       "the folder was made from another campaign or another version of it "
                       "(this one's hash is " +
                           record.hash + ")");
    }
    return;
  }
  fs::create_directories(dir / "tasks");
  WriteFileAtomically(path, FormatRecord(record));
}

fs::path TaskFolder(const fs::path& dir, const std::string& key) { return dir / "tasks" / key; }

fs::path TaskResultPath(const fs::path& dir, const std::string& key) {
  return TaskFolder(dir, key) / "result.json";
}

fs::path ClaimFolder(const fs::path& dir, const std::string& token) {
  return dir / kClaims / token;
}

bool ClaimTask(const fs::path& dir, const std::string& token, int index) {
  const fs::path folder = ClaimFolder(dir, token);
  fs::create_directories(folder);
  const fs::path path = folder / std::to_string(index);
  const int fd = open(path.c_str(), O_CREAT | O_EXCL | O_WRONLY, 0644);
  if (fd >= 0) {
    close(fd);
    return true;
  }
  if (errno == EEXIST) return false;
  throw std::runtime_error(
      fmt::format("{}: cannot create the claim: {}", path.string(), std::strerror(errno)));
}

bool IsClaimed(const fs::path& dir, const std::string& token, int index) {
  std::error_code ec;
  return fs::exists(ClaimFolder(dir, token) / std::to_string(index), ec);
}

void RemoveClaims(const fs::path& dir) {
  std::error_code ec;
  fs::remove_all(dir / kClaims, ec);
}

}  // namespace marsupial::campaign
