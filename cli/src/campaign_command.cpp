// `marsupial campaign`: list, run-task, merge and run a campaign (docs/campaigns.md).
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <unistd.h>

#include "marsupial/campaign/campaign_file.hpp"
#include "marsupial/campaign/campaign_folder.hpp"
#include "marsupial/campaign/merge.hpp"
#include "marsupial/campaign/scheduler.hpp"
#include "marsupial/campaign/task.hpp"
#include "marsupial/campaign/task_runner.hpp"
#include "marsupial/cli/command.hpp"
#include "marsupial/cli/commands.hpp"
#include "marsupial/mission/input_error.hpp"

namespace marsupial::cli {
namespace {

namespace fs = std::filesystem;

struct CampaignFlags {
  std::string file;
  std::string data;
  std::string output;
  std::string index;
  std::string claim;
  std::string jobs = "1";
  bool quiet = false;
};

struct LoadedCampaign {
  campaign::Campaign campaign;
  std::vector<campaign::Task> tasks;
};

LoadedCampaign Load(const CampaignFlags& flags) {
  if (!flags.data.empty() && !fs::is_directory(flags.data)) {
    throw InputError("--data", flags.data, "is not a folder");
  }
  LoadedCampaign loaded;
  loaded.campaign = campaign::LoadCampaign(flags.file, flags.data);
  try {
    loaded.tasks = campaign::ListTasks(loaded.campaign);
  } catch (const InputError& error) {
    throw error.WithSource(flags.file);
  }
  return loaded;
}

std::string Summary(const campaign::MergeSummary& merged) {
  int total = 0;
  std::string counts;
  for (const auto& [status, count] : merged.counts) {
    total += count;
    counts += fmt::format("{}{} {}", counts.empty() ? "" : ", ", count, status);
  }
  return fmt::format("{} tasks: {}; {}, {} and {} OMPL logs in {}\n",
                     total,
                     counts,
                     merged.csv.string(),
                     merged.report.string(),
                     merged.logs.size(),
                     merged.csv.parent_path().append("ompl").string());
}

ExitCode RunList(const CampaignFlags& flags) {
  const LoadedCampaign loaded = Load(flags);
  std::cout << fmt::format("{} tasks, campaign hash {}\n",
                           loaded.tasks.size(),
                           campaign::CampaignHash(loaded.campaign, loaded.tasks));
  for (const campaign::Task& task : loaded.tasks) {
    std::cout << fmt::format(
        "{}\t{}\t{}{}\n", task.index, task.key, EnumName(task.planner), task.fly ? "\tfly" : "");
  }
  return ExitCode::kSuccess;
}

campaign::RunnerOptions StopOptions() {
  campaign::RunnerOptions options;
  options.should_stop = [] { return StopRequested(); };
  options.stop_signal = [] { return StopSignal(); };
  return options;
}

ExitCode RunTask(const CampaignFlags& flags) {
  const LoadedCampaign loaded = Load(flags);
  const auto [first, last] =
      campaign::ParseIndexRange("--index", flags.index, static_cast<int>(loaded.tasks.size()));
  CheckOutputFolder("--output", flags.output);
  campaign::RunnerOptions options = StopOptions();
  options.claim_token = flags.claim;
  if (!flags.quiet) {
    options.on_result = [](const campaign::Task& task, const campaign::TaskResult& result) {
      std::cout << fmt::format("{} {}: {}{}\n",
                               task.index,
                               task.key,
                               EnumName(result.status),
                               result.reason.empty() ? "" : " (" + result.reason + ")");
      std::cout.flush();
    };
  }
  const campaign::RangeOutcome outcome =
      campaign::RunTaskRange(loaded.campaign, loaded.tasks, first, last, flags.output, options);
  if (!flags.quiet) {
    std::cout << fmt::format("{} run, {} already finished{}\n",
                             outcome.run,
                             outcome.skipped,
                             outcome.interrupted ? ", interrupted" : "");
  }
  if (outcome.interrupted) return StopRequested() ? StopExitCode() : ExitCode::kInterrupted;
  return ExitCode::kSuccess;
}

ExitCode RunMerge(const CampaignFlags& flags) {
  std::cout << Summary(campaign::MergeCampaignFolder(flags.output));
  return ExitCode::kSuccess;
}

void PrintProgress(const campaign::Progress& progress) {
  std::cerr << fmt::format("\r{}/{} done, {} failed, {} running, elapsed {}, ETA {}   ",
                           progress.done,
                           progress.total,
                           progress.failed,
                           progress.running,
                           campaign::FormatDuration(progress.elapsed_s),
                           progress.eta_s < 0 ? "-" : campaign::FormatDuration(progress.eta_s));
  std::cerr.flush();
}

ExitCode RunAll(const CampaignFlags& flags) {
  const LoadedCampaign loaded = Load(flags);
  const int jobs = ParseCount("-j", flags.jobs);
  if (jobs < 1) throw InputError("-j", flags.jobs, "must be >= 1");
  CheckOutputFolder("--output", flags.output);
  campaign::PrepareCampaignFolder(flags.output,
                                  campaign::MakeFolderRecord(loaded.campaign, loaded.tasks));
  campaign::ScheduleOptions options;
  options.jobs = jobs;
  options.worker_command = {fs::read_symlink("/proc/self/exe").string(),
                            "campaign",
                            "run-task",
                            fs::absolute(flags.file).string(),
                            "-o",
                            fs::absolute(flags.output).string(),
                            "--quiet"};
  if (!flags.data.empty()) {
    options.worker_command.push_back("--data");
    options.worker_command.push_back(fs::absolute(flags.data).string());
  }
  options.should_stop = [] { return StopRequested(); };
  options.stop_signal = [] { return StopSignal(); };
  const bool terminal = isatty(STDERR_FILENO) != 0;
  if (terminal) options.on_progress = PrintProgress;
  const campaign::ScheduleOutcome outcome =
      campaign::RunCampaignTasks(loaded.tasks, flags.output, options);
  if (terminal) std::cerr << "\n";
  if (!outcome.failure.empty()) {
    std::cerr << "marsupial: campaign: " << outcome.failure << "\n";
    return ExitCode::kExpectedFailure;
  }
  if (outcome.interrupted) {
    std::cout << fmt::format("interrupted: {} of {} tasks done; run again to resume\n",
                             outcome.progress.done,
                             outcome.progress.total);
    return StopRequested() ? StopExitCode() : ExitCode::kInterrupted;
  }
  std::cout << fmt::format("{} tasks run ({} already done) in {}\n",
                           outcome.progress.done - outcome.progress.resumed,
                           outcome.progress.resumed,
                           campaign::FormatDuration(outcome.progress.elapsed_s));
  std::cout << Summary(campaign::MergeCampaignFolder(flags.output));
  return ExitCode::kSuccess;
}

}  // namespace

void AddCampaignCommand(CLI::App& app, CommandStatus& status) {
  CLI::App* cmd = app.add_subcommand(
      "campaign", "plan (and fly) every map x query x configuration x seed of a campaign file");
  cmd->require_subcommand(1);
  const auto add_file = [](CLI::App* sub, CampaignFlags& flags) {
    sub->add_option("campaign", flags.file, "campaign YAML (docs/campaigns.md)")->required();
    sub->add_option("--data", flags.data, "data folder (maps/, scenarios/) whose maps it may use");
  };

  auto list = std::make_shared<CampaignFlags>();
  CLI::App* list_cmd = cmd->add_subcommand("list", "print the tasks with their index and key");
  add_file(list_cmd, *list);
  list_cmd->callback([list, &status] { status.code = RunList(*list); });

  auto task = std::make_shared<CampaignFlags>();
  CLI::App* task_cmd = cmd->add_subcommand(
      "run-task", "run task I, or tasks I-J, into DIR (finished tasks are skipped)");
  add_file(task_cmd, *task);
  task_cmd->add_option("--index", task->index, "I or I-J (from 0, inclusive)")->required();
  task_cmd->add_option("-o,--output", task->output, "campaign folder")->required();
  task_cmd->add_flag("--quiet", task->quiet, "print nothing per task");
  task_cmd->add_option(
      "--claim", task->claim, "run only tasks claimed under TOKEN in DIR/claims (campaign run)");
  task_cmd->callback([task, &status] { status.code = RunTask(*task); });

  auto merge = std::make_shared<CampaignFlags>();
  CLI::App* merge_cmd = cmd->add_subcommand(
      "merge", "write DIR/results.csv, DIR/report.html and DIR/ompl/*.log from the task results");
  merge_cmd->add_option("dir", merge->output, "campaign folder")->required();
  merge_cmd->callback([merge, &status] { status.code = RunMerge(*merge); });

  auto run = std::make_shared<CampaignFlags>();
  CLI::App* run_cmd =
      cmd->add_subcommand("run", "run every unfinished task on N worker processes, then merge");
  add_file(run_cmd, *run);
  run_cmd->add_option("-j,--jobs", run->jobs, "worker processes (default 1)");
  run_cmd->add_option("-o,--output", run->output, "campaign folder")->required();
  run_cmd->callback([run, &status] { status.code = RunAll(*run); });
}

}  // namespace marsupial::cli
