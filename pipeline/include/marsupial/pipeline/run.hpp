// Run: plan a scenario, simulate the plan and evaluate the run into a run folder.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "marsupial/eval/evaluate.hpp"
#include "marsupial/eval/metrics_json.hpp"
#include "marsupial/maps/world.hpp"
#include "marsupial/mission/scenario.hpp"
#include "marsupial/mission/stop_condition.hpp"
#include "marsupial/planner/plan.hpp"
#include "marsupial/sim/recorder.hpp"
#include "marsupial/sim/simulation.hpp"

namespace marsupial::pipeline {

/// How a run is carried out, beside its scenario and world.
struct RunOptions {
  std::filesystem::path output_dir = "run";  ///< The run folder, created when missing.
  /// Polled during planning and simulation; a run it stops ends `interrupted`, with the files
  /// written so far whole.
  StopCondition should_stop;
  double world_build_s = 0.0;  ///< How long the world took to build [s], for plan.json.
  /// Simulate and evaluate a solved plan; false ends the run after the plan files and
  /// mission.yaml (ok when solved, no metrics.json).
  bool fly = true;
  /// Told when a stage begins (`began`) and ends, with a one-line description.
  std::function<void(eval::RunStage stage, bool began, const std::string& line)> on_stage;
  /// Told the planned mission before it is flown.
  std::function<void(const Mission& mission)> on_mission;
  /// Sees every recorded row before the run folder's CSV files do (a progress display).
  sim::Recorder* observer = nullptr;
};

/// What a run did and where it left it.
struct RunResult {
  /// Every stage finished and every target was reached.
  bool ok = false;
  /// A stage stopped the run (no path, interrupted, failed evaluation); see `reason`.
  std::optional<eval::RunStage> failed_stage;
  bool interrupted = false;  ///< The stop condition ended it.
  std::string reason;        ///< Why it is not ok, one line; empty when ok.
  planner::PlanResult plan;
  std::optional<Mission> mission;              ///< The planned mission, when solved.
  std::optional<sim::SimSummary> summary;      ///< When the simulation ran.
  std::optional<eval::Evaluation> evaluation;  ///< When the run was evaluated.
  std::vector<std::filesystem::path> files;    ///< Every file written, in order.
};

/// Plans `scenario` on `world` (pipeline::LoadWorld(scenario)), simulates the plan, evaluates the
/// run and writes the run folder: config.yaml, plan.json, plan.yaml, mission.yaml, the CSV files,
/// summary.json, metrics.json and report.html (docs/formats.md). Expected failures are statuses
/// in the result, with metrics.json and report.html naming the failed stage. Throws InputError for
/// bad input and std::runtime_error when the folder cannot be written.
/// Precondition: scenario.Validate() passed.
RunResult Run(const Scenario& scenario, const maps::World& world, const RunOptions& options);

}  // namespace marsupial::pipeline
