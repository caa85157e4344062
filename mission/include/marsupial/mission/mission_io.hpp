// Reading and writing mission files in the reference simulator's format (docs/formats.md).
#pragma once

#include <filesystem>
#include <string>

#include "marsupial/mission/mission.hpp"

namespace marsupial {

/// Reads and validates a mission file. Throws InputError naming the file, line, field (as
/// "tether.length3.length"), value and rule.
Mission LoadMission(const std::filesystem::path& path);

/// As LoadMission, from text; `source` names it in errors.
Mission ParseMission(const std::string& yaml_text, const std::filesystem::path& source);

/// The mission in the reference format: blocks marsupial_ugv, marsupial_uav, tether (and time
/// when every waypoint has one), with header, seq and frame_id as the reference writes them and
/// the UGV's orientation from its yaw.
std::string FormatMission(const Mission& mission);

/// Writes FormatMission(mission) to `path` atomically; throws std::runtime_error on I/O failure.
void SaveMission(const std::filesystem::path& path, const Mission& mission);

}  // namespace marsupial
