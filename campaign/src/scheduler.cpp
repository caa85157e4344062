// RunCampaignTasks: a range per map, shared by free workers, worker processes watched and stopped.
#include "marsupial/campaign/scheduler.hpp"

#include <chrono>
#include <csignal>
#include <map>
#include <optional>
#include <thread>

#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include "marsupial/campaign/campaign_folder.hpp"
#include "marsupial/campaign/task_result.hpp"

namespace marsupial::campaign {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr auto kPollPeriod = std::chrono::milliseconds(20);
constexpr double kProgressPeriodS = 0.5;
constexpr auto kLookPeriod = std::chrono::milliseconds(250);  // for a range to share

// A run of consecutive tasks of one map with at least one unfinished task.
struct Range {
  int first = 0;
  int last = 0;
  int workers = 0;  ///< Workers started on it in this run.
};

// A range is shared with one more worker while this many of its tasks are neither finished
// nor claimed: below it, the newcomer's world build costs about what it saves.
constexpr int kTasksToShare = 2;

bool HasResult(const fs::path& dir, const Task& task) {
  std::error_code ec;
  return fs::exists(TaskResultPath(dir, task.key), ec);
}

std::vector<Range> PendingRanges(const std::vector<Task>& tasks, const fs::path& dir) {
  std::vector<Range> ranges;
  bool pending = false;
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    if (i == 0 || tasks[i].map != tasks[i - 1].map) {
      if (!ranges.empty() && !pending) ranges.pop_back();
      ranges.push_back({tasks[i].index, tasks[i].index});
      pending = false;
    }
    ranges.back().last = tasks[i].index;
    pending = pending || !HasResult(dir, tasks[i]);
  }
  if (!ranges.empty() && !pending) ranges.pop_back();
  return ranges;
}

// Tasks of `range` that no worker has taken yet.
int OpenTasks(const std::vector<Task>& tasks,
              const fs::path& dir,
              const std::string& token,
              const Range& range) {
  int open = 0;
  for (int i = range.first; i <= range.last; ++i) {
    if (!HasResult(dir, tasks[static_cast<std::size_t>(i)]) && !IsClaimed(dir, token, i)) ++open;
  }
  return open;
}

// The range a free worker takes: the largest one nobody works on yet, else the one with the
// most open tasks, if it has enough to share; nullptr when none.
Range* NextRange(std::vector<Range>& ranges,
                 const std::vector<Task>& tasks,
                 const fs::path& dir,
                 const std::string& token) {
  Range* best = nullptr;
  int best_open = 0;
  for (const bool fresh : {true, false}) {
    for (Range& range : ranges) {
      if ((range.workers == 0) != fresh) continue;
      const int open = OpenTasks(tasks, dir, token, range);
      if (open > best_open && (fresh || open >= kTasksToShare)) {
        best = &range;
        best_open = open;
      }
    }
    if (best != nullptr) return best;
  }
  return nullptr;
}

pid_t StartWorker(const std::vector<std::string>& command,
                  const Range& range,
                  const std::string& token) {
  std::vector<std::string> args = command;
  args.emplace_back("--index");
  args.push_back(fmt::format("{}-{}", range.first, range.last));
  args.emplace_back("--claim");
  args.push_back(token);
  std::vector<char*> argv;
  argv.reserve(args.size() + 1);
  for (std::string& arg : args) argv.push_back(arg.data());
  argv.push_back(nullptr);
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("cannot fork a campaign worker");
  if (pid == 0) {
    execv(argv[0], argv.data());
    std::_Exit(127);
  }
  return pid;
}

// Counts the results in the folder, reading each new one once.
class ResultCounter {
 public:
  ResultCounter(const std::vector<Task>& tasks, const fs::path& dir)
      : tasks_(tasks), dir_(dir), known_(tasks.size()) {}

  void Update(Progress& progress) {
    progress.total = static_cast<int>(tasks_.size());
    for (std::size_t i = 0; i < tasks_.size(); ++i) {
      if (known_[i] || !HasResult(dir_, tasks_[i])) continue;
      try {
        known_[i] = ReadTaskResult(TaskResultPath(dir_, tasks_[i].key)).status;
      } catch (const std::exception&) {
        continue;
      }
      ++done_;
      if (*known_[i] != TaskStatus::kSolved && *known_[i] != TaskStatus::kValidated) ++failed_;
    }
    progress.done = done_;
    progress.failed = failed_;
  }

 private:
  const std::vector<Task>& tasks_;
  fs::path dir_;
  std::vector<std::optional<TaskStatus>> known_;
  int done_ = 0;
  int failed_ = 0;
};

std::string DescribeExit(int status) {
  if (WIFSIGNALED(status)) return fmt::format("was killed by signal {}", WTERMSIG(status));
  return fmt::format("exited with status {}", WEXITSTATUS(status));
}

bool IsStopExit(int status) {
  if (WIFSIGNALED(status)) return WTERMSIG(status) == SIGINT || WTERMSIG(status) == SIGTERM;
  return WIFEXITED(status) && (WEXITSTATUS(status) == 130 || WEXITSTATUS(status) == 143);
}

}  // namespace

ScheduleOutcome RunCampaignTasks(const std::vector<Task>& tasks,
                                 const fs::path& dir,
                                 const ScheduleOptions& options) {
  const auto start = Clock::now();
  const std::string token = std::to_string(getpid());
  RemoveClaims(dir);
  std::vector<Range> ranges = PendingRanges(tasks, dir);
  ResultCounter counter(tasks, dir);
  ScheduleOutcome outcome;
  Progress& progress = outcome.progress;
  counter.Update(progress);
  progress.resumed = progress.done;
  std::map<pid_t, Range> running;
  bool starting = true;  // whether a free worker may find a range
  auto next_look = Clock::now();
  bool stop_sent = false;
  auto last_report = Clock::now() - std::chrono::seconds(1);
  while (starting || !running.empty()) {
    if (!stop_sent && ShouldStop(options.should_stop)) {
      for (const auto& [pid, range] : running) {
        kill(pid, options.stop_signal ? options.stop_signal() : SIGTERM);
      }
      stop_sent = true;
      outcome.interrupted = true;
    }
    if (stop_sent || !outcome.failure.empty()) starting = false;
    while (starting && static_cast<int>(running.size()) < std::max(1, options.jobs) &&
           Clock::now() >= next_look) {
      Range* range = NextRange(ranges, tasks, dir, token);
      if (range == nullptr) {
        next_look = Clock::now() + kLookPeriod;
        if (running.empty()) starting = false;
        break;
      }
      ++range->workers;
      running[StartWorker(options.worker_command, *range, token)] = *range;
    }
    int status = 0;
    for (pid_t pid = waitpid(-1, &status, WNOHANG); pid > 0; pid = waitpid(-1, &status, WNOHANG)) {
      const auto found = running.find(pid);
      if (found == running.end()) continue;
      const Range range = found->second;
      running.erase(found);
      next_look = Clock::now();
      if (WIFEXITED(status) && WEXITSTATUS(status) == 0) continue;
      if (IsStopExit(status)) {
        outcome.interrupted = true;
      } else if (outcome.failure.empty()) {
        outcome.failure = fmt::format(
            "the worker of tasks {}-{} {}", range.first, range.last, DescribeExit(status));
      }
    }
    const auto now = Clock::now();
    if (std::chrono::duration<double>(now - last_report).count() >= kProgressPeriodS) {
      last_report = now;
      counter.Update(progress);
      progress.running = static_cast<int>(running.size());
      progress.elapsed_s = std::chrono::duration<double>(now - start).count();
      const int done_now = progress.done - progress.resumed;
      progress.eta_s =
          done_now > 0 ? progress.elapsed_s / done_now * (progress.total - progress.done) : -1.0;
      if (options.on_progress) options.on_progress(progress);
    }
    std::this_thread::sleep_for(kPollPeriod);
  }
  RemoveClaims(dir);
  counter.Update(progress);
  progress.running = 0;
  progress.elapsed_s = std::chrono::duration<double>(Clock::now() - start).count();
  progress.eta_s = progress.done == progress.total ? 0.0 : -1.0;
  if (options.on_progress) options.on_progress(progress);
  return outcome;
}

std::string FormatDuration(double seconds) {
  const long total = std::lround(std::max(0.0, seconds));
  if (total >= 3600) return fmt::format("{}h{:02}m", total / 3600, (total % 3600) / 60);
  if (total >= 60) return fmt::format("{}m{:02}s", total / 60, total % 60);
  return fmt::format("{}s", total);
}

}  // namespace marsupial::campaign
