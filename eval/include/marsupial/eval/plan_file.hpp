// plan.json and plan.yaml: what a planning query produced (docs/formats.md), written here only.
#pragma once

#include <filesystem>

#include "marsupial/eval/build_info.hpp"
#include "marsupial/mission/mission.hpp"
#include "marsupial/mission/scenario.hpp"
#include "marsupial/planner/plan.hpp"

namespace marsupial::eval {

/// schema key of the plan.json this build writes.
inline constexpr const char* kPlanSchema = "marsupial-plan/2";

/// The planned waypoints as a mission, with their times.
Mission ToMission(const planner::PlanResult& result);

/// plan.json: status, reason, timings and the figures before and after optimisation.
std::string FormatPlanJson(const Scenario& scenario,
                           const planner::PlanResult& result,
                           double world_build_s,
                           const BuildInfo& build);

/// Writes plan.json into `dir` and, when solved, plan.yaml (the mission format); each whole or
/// not at all. Returns the paths written.
std::vector<std::filesystem::path> WritePlanFiles(const std::filesystem::path& dir,
                                                  const Scenario& scenario,
                                                  const planner::PlanResult& result,
                                                  double world_build_s);

}  // namespace marsupial::eval
