// The start, goal and workspace files of the reference planner's queries (shared data scenarios/).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "marsupial/mission/box.hpp"
#include "marsupial/mission/goal_config.hpp"
#include "marsupial/mission/start_config.hpp"

namespace marsupial {

/// The top-level keys of a starts or goals file, in file order ("test_1", "stage_1_pos_final_1").
std::vector<std::string> ListReferenceKeys(const std::filesystem::path& path);

/// Start `key` of a starts file: `initial_pos_ugv_{x,y,yaw}` and, when given,
/// `initial_pos_uav_{x,y,z}` (the heights, roll and pitch are read and not used).
StartConfig LoadReferenceStart(const std::filesystem::path& path, const std::string& key);

/// Goal `key` of a goals file: `pose: {x, y, z}` (orientation ignored), default tolerance.
GoalConfig LoadReferenceGoal(const std::filesystem::path& path, const std::string& key);

/// A workspace file: `ws_{x,y,z}_{min,max}`.
Box LoadReferenceWorkspace(const std::filesystem::path& path);

}  // namespace marsupial
