// `marsupial evaluate`: recomputes a run folder's metrics.json and report.html from its files.
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "marsupial/cli/command.hpp"
#include "marsupial/cli/commands.hpp"
#include "marsupial/eval/evaluate.hpp"
#include "marsupial/eval/metrics_json.hpp"
#include "marsupial/eval/paper_tables.hpp"
#include "marsupial/mission/input_error.hpp"
#include "marsupial/pipeline/evaluate_run.hpp"

namespace marsupial::cli {
namespace {

struct EvaluateFlags {
  std::string folder;
  std::string format = "text";
  std::string paper;
};

nlohmann::json PaperJson(const eval::PaperMetrics& m) {
  return {{"sim_time_s", m.sim_time},
          {"targets_reached", m.targets_reached},
          {"dist_uav_m", m.dist_uav},
          {"dist_ugv_m", m.dist_ugv},
          {"tether_released_m", m.tether_released},
          {"tether_collected_m", m.tether_collected}};
}

ExitCode RunEvaluate(const EvaluateFlags& flags) {
  const OutputFormat format =
      ParseFormat("--format", flags.format, {OutputFormat::kText, OutputFormat::kJson});
  std::optional<eval::PaperRow> paper;
  if (!flags.paper.empty()) {
    paper = eval::FindPaperRow(flags.paper);
    if (!paper) throw InputError("--paper", flags.paper, "must be one of " + eval::PaperRowNames());
  }
  const eval::Evaluation e = pipeline::EvaluateRunFolder(flags.folder);
  for (const std::string& note : e.notes) std::cerr << "marsupial: note: " << note << "\n";
  if (format == OutputFormat::kJson) {
    nlohmann::json out = nlohmann::json::parse(eval::FormatMetricsJson(e.metrics, e.outcome));
    if (paper) {
      out["paper_reference"] = {{"row", paper->name},
                                {"description", paper->description},
                                {"figures", PaperJson(paper->figures)}};
    }
    std::cout << out.dump(2) << "\n";
  } else {
    std::cout << eval::FormatMetricsTable(e.metrics, e.outcome);
    if (paper) std::cout << "\n" << eval::FormatPaperComparison(e.metrics.paper, *paper);
  }
  return e.outcome.ok && e.metrics.validation.validated ? ExitCode::kSuccess
                                                        : ExitCode::kExpectedFailure;
}

}  // namespace

void AddEvaluateCommand(CLI::App& app, CommandStatus& status) {
  auto flags = std::make_shared<EvaluateFlags>();
  CLI::App* command = app.add_subcommand(
      "evaluate", "Recompute metrics.json and report.html of a run or simulate folder");
  command->add_option("folder", flags->folder, "Run folder")->required();
  command->add_option("--format", flags->format, "Output: text|json")->capture_default_str();
  command->add_option(
      "--paper",
      flags->paper,
      "Print the run beside a row of the paper's Tables 4 and 5: " + eval::PaperRowNames());
  command->callback([flags, &status] { status.code = RunEvaluate(*flags); });
}

}  // namespace marsupial::cli
