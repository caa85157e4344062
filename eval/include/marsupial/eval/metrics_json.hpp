// metrics.json: every figure of a run with its unit, and the failing stage when a run stopped.
#pragma once

#include <string>

#include "marsupial/eval/metrics.hpp"

namespace marsupial::eval {

/// The stages of a run, in order.
enum class RunStage { kPlan, kSimulate, kEvaluate, kReport };

/// "plan", "simulate", "evaluate" or "report".
const char* ToString(RunStage stage);

/// What the run's metrics.json says besides the figures.
struct RunOutcome {
  bool ok = true;       ///< Every stage finished and every target was reached.
  bool failed = false;  ///< A stage failed; `stage` and `reason` say which and why.
  RunStage stage = RunStage::kEvaluate;  ///< The failing stage when `failed`.
  std::string reason;                    ///< Why it failed, or why the run is not ok.
  std::string folder;                    ///< The run folder.
  std::string sim_status;                ///< summary.json's status ("completed", ...), or empty.
  std::string winch_mode;                ///< "rtta" or "ptr", or empty.
  std::string backend;                   ///< "ode" or "exact", or empty.
  double wall_time = 0.0;                ///< Simulation wall time [s]; NaN when unknown.
  double real_time_factor = 0.0;         ///< Simulated over wall time; NaN when unknown.
};

/// metrics.json for a run that was evaluated (schema in docs/formats.md).
std::string FormatMetricsJson(const Metrics& metrics, const RunOutcome& outcome);
/// metrics.json for a run that stopped before it could be evaluated.
std::string FormatFailureJson(const RunOutcome& outcome);

}  // namespace marsupial::eval
