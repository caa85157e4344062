// Evaluating a run folder: metrics.json, the metrics table and report.html.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "marsupial/eval/metrics.hpp"
#include "marsupial/eval/metrics_json.hpp"
#include "marsupial/eval/run_folder.hpp"

namespace marsupial::eval {

/// The evaluation inputs a scenario and its mission imply (outlet, body, tether weight,
/// clearances, flat ground when there is no map).
EvaluationSetup MakeEvaluationSetup(const Scenario& scenario, const Mission& mission);

/// The outcome of a read run: ok when the simulation completed with every target reached.
RunOutcome MakeRunOutcome(const RunFolder& run, const Metrics& metrics);

/// The verdict for a terminal: "validated: ..." or "not validated" and one reason per line.
std::string FormatVerdict(const Validation& validation);

/// The metrics as a text table for a terminal (figures with units), the verdict last.
std::string FormatMetricsTable(const Metrics& metrics, const RunOutcome& outcome);

/// The report's data blob (schema in docs/report.md): 3D scene, graphs and tables. `world` may
/// be null (no map: no voxels, no clearance graph). `plan` is the planned mission when one exists.
std::string BuildReportData(const RunFolder& run,
                            const Metrics& metrics,
                            const RunOutcome& outcome,
                            const maps::World* world);

/// A finished evaluation.
struct Evaluation {
  Metrics metrics;
  RunOutcome outcome;
  std::vector<std::string> notes;  ///< The run folder's notes (RunFolder::notes).
};

/// Computes every metric of a read run folder on `world` (the world its config.yaml names, as
/// pipeline::LoadWorld builds it; null for a run without a map) and writes metrics.json and
/// report.html into the folder.
Evaluation EvaluateRun(const RunFolder& run, const maps::World* world);

/// The same after reading the run folder `dir`. Throws InputError for a missing or malformed file.
Evaluation EvaluateRunFolder(const std::filesystem::path& dir, const maps::World* world);

/// Writes report.html for a run that failed before its simulation could be evaluated.
void WriteFailureReport(const std::filesystem::path& dir, const RunOutcome& outcome);

}  // namespace marsupial::eval
