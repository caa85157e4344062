// The JSON files of a run folder that several subcommands write: plan.json and summary.json.
#pragma once

#include <nlohmann/json.hpp>

#include "marsupial/mission/mission.hpp"
#include "marsupial/mission/scenario.hpp"
#include "marsupial/planner/plan.hpp"
#include "marsupial/sim/simulation.hpp"

namespace marsupial::cli {

/// The planned waypoints as a mission, with their times.
Mission ToMission(const planner::PlanResult& result);

/// plan.json: status, reason, timings and figures before and after optimisation (docs/formats.md).
nlohmann::json PlanJson(const Scenario& scenario,
                        const planner::PlanResult& result,
                        double world_build_s);

/// summary.json: status, times, targets, backend and step of a simulation (docs/formats.md).
nlohmann::ordered_json SummaryJson(const sim::SimSummary& summary, WinchMode winch_mode);

}  // namespace marsupial::cli
