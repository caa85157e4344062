// RunTaskRange: tasks run one by one, each in a supervised child process with its limits.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "marsupial/campaign/campaign.hpp"
#include "marsupial/campaign/task.hpp"
#include "marsupial/campaign/task_result.hpp"
#include "marsupial/mission/stop_condition.hpp"

namespace marsupial::campaign {

/// How a range of tasks is run.
struct RunnerOptions {
  /// Polled between tasks and while a task runs; when it asks, the running task is sent
  /// `stop_signal()` and left unfinished (redone by the next run).
  StopCondition should_stop;
  std::function<int()> stop_signal;
  /// Told each task that ends in this call.
  std::function<void(const Task& task, const TaskResult& result)> on_result;
  /// When set, a task is run only after ClaimTask(dir, claim_token, index) succeeds, so several
  /// workers of one `campaign run` can share a range.
  std::string claim_token;
};

/// What a call did.
struct RangeOutcome {
  int run = 0;      ///< Tasks that ended with a result in this call.
  int skipped = 0;  ///< Tasks already finished.
  bool interrupted = false;
};

/// Runs tasks `first`..`last` (inclusive) of `tasks` (ListTasks(campaign)) into the campaign
/// folder `dir`, after PrepareCampaignFolder. A task with a result.json is skipped, and so is one
/// another worker claimed under options.claim_token; a task folder without a result.json is
/// removed and the task redone. The world of a map is built once for the
/// consecutive tasks of that map. Each task runs pipeline::Run in a forked child process whose
/// address space is limited to limits.memory, killed after TaskWallTimeLimit; a crash or a limit
/// becomes the task's status with its reason. Throws InputError for a folder of another campaign.
RangeOutcome RunTaskRange(const Campaign& campaign,
                          const std::vector<Task>& tasks,
                          int first,
                          int last,
                          const std::filesystem::path& dir,
                          const RunnerOptions& options);

}  // namespace marsupial::campaign
