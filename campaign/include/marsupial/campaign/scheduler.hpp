// RunCampaignTasks: a campaign's unfinished tasks on N worker processes, grouped by map.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "marsupial/campaign/task.hpp"
#include "marsupial/mission/stop_condition.hpp"

namespace marsupial::campaign {

/// Where a campaign run stands.
struct Progress {
  int total = 0;    ///< Tasks of the campaign.
  int done = 0;     ///< With a result, from this run or an earlier one.
  int failed = 0;   ///< Of those, not solved or validated.
  int running = 0;  ///< Worker processes running.
  int resumed = 0;  ///< Done before this run began.
  double elapsed_s = 0.0;
  double eta_s = -1.0;  ///< Estimated time left [s]; < 0 while unknown.
};

/// How the workers are started and watched.
struct ScheduleOptions {
  int jobs = 1;  ///< Worker processes at a time, >= 1.
  /// The command of one worker (`marsupial campaign run-task C.yaml -o DIR ...`); "--index I-J
  /// --claim TOKEN" is appended.
  std::vector<std::string> worker_command;
  StopCondition should_stop;  ///< When it asks, the workers are sent stop_signal().
  std::function<int()> stop_signal;
  std::function<void(const Progress&)> on_progress;  ///< About twice a second.
};

/// How the run ended.
struct ScheduleOutcome {
  bool interrupted = false;
  std::string failure;  ///< A worker that ended with another status than 0 or a stop's.
  Progress progress;
};

/// Runs the tasks of campaign folder `dir` that have no result.json on at most `jobs` worker
/// processes. A worker takes the consecutive tasks of one map (so it builds the map's world
/// once), the largest such range first; a worker left without a range of its own shares the one
/// with the most open tasks, each task claimed by one worker (ClaimTask). Precondition:
/// PrepareCampaignFolder(dir, ...) passed for `tasks`.
ScheduleOutcome RunCampaignTasks(const std::vector<Task>& tasks,
                                 const std::filesystem::path& dir,
                                 const ScheduleOptions& options);

/// "3m20s", "45s", "1h02m".
std::string FormatDuration(double seconds);

}  // namespace marsupial::campaign
