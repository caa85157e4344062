// Campaign files: reading and checking (schema: docs/campaigns.md).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "marsupial/campaign/campaign.hpp"

namespace marsupial::campaign {

/// Reads and checks a campaign file. `data_dir` is the data folder given on the command line
/// (maps/, scenarios/), or empty: its maps are the default map list beside the built-in worlds,
/// and map names that are not built-in worlds are looked up in it. Throws InputError naming the
/// file, line, field, value and rule.
Campaign LoadCampaign(const std::filesystem::path& path, const std::filesystem::path& data_dir);

/// As LoadCampaign, from text; `source` names it in errors.
Campaign ParseCampaign(const std::string& yaml_text,
                       const std::string& source,
                       const std::filesystem::path& data_dir);

/// The maps of a data folder: every scenarios/<name>_starts.yaml with its goals and workspace
/// files and a map maps/<prefix>.bt, <prefix> being <name> or its longest '_'-separated prefix
/// that has one (teatro_wall: teatro.bt), sorted by name. Their queries are every start x goal.
std::vector<CampaignMap> DataFolderMaps(const std::filesystem::path& data_dir);

/// The names of DataFolderMaps(data_dir), without reading their files.
std::vector<std::string> DataFolderMapNames(const std::filesystem::path& data_dir);

/// The map `name` of DataFolderMapNames(data_dir) with its queries.
CampaignMap LoadDataFolderMap(const std::filesystem::path& data_dir, const std::string& name);

}  // namespace marsupial::campaign
