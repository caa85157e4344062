// `marsupial evaluate`: recomputes a run folder's metrics.json and report.html from its files.
#include <iostream>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "marsupial/cli/command.hpp"
#include "marsupial/cli/commands.hpp"
#include "marsupial/eval/evaluate.hpp"
#include "marsupial/eval/metrics_json.hpp"

namespace marsupial::cli {
namespace {

struct EvaluateFlags {
  std::string folder;
  std::string format = "text";
};

ExitCode RunEvaluate(const EvaluateFlags& flags) {
  const OutputFormat format =
      ParseFormat("--format", flags.format, {OutputFormat::kText, OutputFormat::kJson});
  const eval::Evaluation e = eval::EvaluateRunFolder(flags.folder);
  if (format == OutputFormat::kJson) {
    std::cout << eval::FormatMetricsJson(e.metrics, e.outcome);
  } else {
    std::cout << eval::FormatMetricsTable(e.metrics, e.outcome);
  }
  return e.outcome.ok ? ExitCode::kSuccess : ExitCode::kExpectedFailure;
}

}  // namespace

void AddEvaluateCommand(CLI::App& app, CommandStatus& status) {
  auto flags = std::make_shared<EvaluateFlags>();
  CLI::App* command = app.add_subcommand(
      "evaluate", "Recompute metrics.json and report.html of a run or simulate folder");
  command->add_option("folder", flags->folder, "Run folder")->required();
  command->add_option("--format", flags->format, "Output: text|json")->capture_default_str();
  command->callback([flags, &status] { status.code = RunEvaluate(*flags); });
}

}  // namespace marsupial::cli
