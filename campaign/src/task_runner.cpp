// RunTaskRange: the world built once per map, each task forked, limited, watched and recorded.
#include "marsupial/campaign/task_runner.hpp"

#include <chrono>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <new>
#include <optional>
#include <thread>

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "marsupial/campaign/campaign_folder.hpp"
#include "marsupial/mission/input_error.hpp"
#include "marsupial/pipeline/load_world.hpp"
#include "marsupial/pipeline/run.hpp"

namespace marsupial::campaign {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// The child's exit status when the stop condition ended its run (no result: redone later).
constexpr int kChildInterrupted = 3;
// How long a stopped task may take to end before it is killed [s].
constexpr double kStopGraceS = 10.0;
constexpr auto kPollPeriod = std::chrono::milliseconds(5);

double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

// Removes every file a `keep: results` task folder does not keep.
void Prune(const fs::path& folder) {
  for (const fs::directory_entry& entry : fs::directory_iterator(folder)) {
    const std::string name = entry.path().filename().string();
    if (name == "plan.json" || name == "summary.json" || name == "metrics.json") continue;
    fs::remove_all(entry.path());
  }
}

TaskResult SupervisorResult(const Task& task,
                            TaskStatus status,
                            std::string reason,
                            double time_s) {
  TaskResult result;
  result.index = task.index;
  result.key = task.key;
  result.status = status;
  result.reason = std::move(reason);
  result.figures["task_time"] = time_s;
  return result;
}

// Runs `task` in this (child) process and ends it: exit 0 with result.json written, or
// kChildInterrupted.
[[noreturn]] void RunChild(const Campaign& campaign,
                           const Task& task,
                           const maps::World& world,
                           double world_build_s,
                           const fs::path& folder,
                           const RunnerOptions& options) {
  const rlim_t bytes = static_cast<rlim_t>(campaign.limits.memory_mib) << 20U;
  const rlimit limit{.rlim_cur = bytes, .rlim_max = bytes};
  setrlimit(RLIMIT_AS, &limit);
  const int log = open((folder / "task.log").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (log >= 0) {
    dup2(log, STDOUT_FILENO);
    dup2(log, STDERR_FILENO);
    close(log);
  }
  const auto start = Clock::now();
  const fs::path result_path = folder / "result.json";
  try {
    pipeline::RunOptions run_options;
    run_options.output_dir = folder;
    run_options.should_stop = options.should_stop;
    run_options.world_build_s = world_build_s;
    run_options.fly = task.fly;
    const pipeline::RunResult run = pipeline::Run(task.scenario, world, run_options);
    if (run.interrupted) std::_Exit(kChildInterrupted);
    const TaskResult result = MakeTaskResult(task.index, task.key, run, task.fly, Seconds(start));
    if (campaign.keep == Keep::kResults) Prune(folder);
    WriteTaskResult(result_path, result);
  } catch (const std::bad_alloc&) {
    WriteTaskResult(result_path,
                    SupervisorResult(task,
                                     TaskStatus::kMemoryLimit,
                                     fmt::format("out of memory (limits.memory = {} MiB)",
                                                 campaign.limits.memory_mib),
                                     Seconds(start)));
  } catch (const std::exception& error) {
    WriteTaskResult(result_path,
                    SupervisorResult(task, TaskStatus::kError, error.what(), Seconds(start)));
  }
  std::fflush(nullptr);
  std::_Exit(0);
}

// Waits for the task's child `pid`: its result, or nothing when the stop condition ended it.
std::optional<TaskResult> Supervise(pid_t pid,
                                    const Campaign& campaign,
                                    const Task& task,
                                    const fs::path& folder,
                                    const RunnerOptions& options) {
  const auto start = Clock::now();
  const double limit_s = TaskWallTimeLimit(campaign, task.fly);
  std::optional<Clock::time_point> stop_sent;
  bool timed_out = false;
  int status = 0;
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (!stop_sent && ShouldStop(options.should_stop)) {
      kill(pid, options.stop_signal ? options.stop_signal() : SIGTERM);
      stop_sent = Clock::now();
    }
    if ((stop_sent && Seconds(*stop_sent) > kStopGraceS) ||
        (!timed_out && Seconds(start) > limit_s)) {
      timed_out = !stop_sent;
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      break;
    }
    std::this_thread::sleep_for(kPollPeriod);
  }
  const double time_s = Seconds(start);
  if (stop_sent) return std::nullopt;
  if (timed_out) {
    return SupervisorResult(task,
                            TaskStatus::kTimeout,
                            fmt::format("killed after {:.0f} s (limits.task_time)", limit_s),
                            time_s);
  }
  if (WIFSIGNALED(status)) {
    const int signal = WTERMSIG(status);
    return SupervisorResult(task,
                            TaskStatus::kCrashed,
                            fmt::format("killed by signal {} ({})", signal, strsignal(signal)),
                            time_s);
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == kChildInterrupted) return std::nullopt;
  std::error_code ec;
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && fs::exists(folder / "result.json", ec)) {
    return ReadTaskResult(folder / "result.json");
  }
  return SupervisorResult(task,
                          TaskStatus::kCrashed,
                          fmt::format("exited with status {} without a result",
                                      WIFEXITED(status) ? WEXITSTATUS(status) : -1),
                          time_s);
}

// The world of the map of `task`, built once for consecutive tasks of one map.
class WorldCache {
 public:
  // The world, or the error that kept it from being built.
  const maps::World* Get(const Task& task, std::string& error) {
    if (map_ != task.map) {
      world_.reset();
      error_.clear();
      map_ = task.map;
      const auto start = Clock::now();
      try {
        world_.emplace(pipeline::LoadWorld(task.scenario));
      } catch (const std::exception& e) {
        error_ = e.what();
      }
      build_s_ = Seconds(start);
    }
    error = error_;
    return world_ ? &*world_ : nullptr;
  }
  double build_s() const { return build_s_; }

 private:
  std::string map_;
  std::optional<maps::World> world_;
  std::string error_;
  double build_s_ = 0.0;
};

}  // namespace

RangeOutcome RunTaskRange(const Campaign& campaign,
                          const std::vector<Task>& tasks,
                          int first,
                          int last,
                          const fs::path& dir,
                          const RunnerOptions& options) {
  PrepareCampaignFolder(dir, MakeFolderRecord(campaign, tasks));
  RangeOutcome outcome;
  WorldCache worlds;
  for (int i = first; i <= last; ++i) {
    if (ShouldStop(options.should_stop)) {
      outcome.interrupted = true;
      break;
    }
    const Task& task = tasks.at(static_cast<std::size_t>(i));
    const fs::path folder = TaskFolder(dir, task.key);
    std::error_code ec;
    if (fs::exists(folder / "result.json", ec)) {
      ++outcome.skipped;
      continue;
    }
    if (!options.claim_token.empty() && !ClaimTask(dir, options.claim_token, i)) continue;
    fs::remove_all(folder);
    fs::create_directories(folder);
    std::string error;
    const maps::World* world = worlds.Get(task, error);
    std::optional<TaskResult> result;
    if (world == nullptr) {
      result = SupervisorResult(task, TaskStatus::kError, error, 0.0);
    } else {
      std::cout.flush();
      std::fflush(nullptr);
      const pid_t pid = fork();
      if (pid < 0) throw std::runtime_error(std::string("cannot fork: ") + std::strerror(errno));
      if (pid == 0) RunChild(campaign, task, *world, worlds.build_s(), folder, options);
      result = Supervise(pid, campaign, task, folder, options);
      if (!result) {
        outcome.interrupted = true;
        break;
      }
    }
    if (!fs::exists(folder / "result.json", ec)) WriteTaskResult(folder / "result.json", *result);
    ++outcome.run;
    if (options.on_result) options.on_result(task, *result);
  }
  return outcome;
}

}  // namespace marsupial::campaign
