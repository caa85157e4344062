// RunCampaignTasks: index ranges per map, worker processes started, watched and stopped.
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

struct Range {
  int first = 0;
  int last = 0;
};

bool HasResult(const fs::path& dir, const Task& task) {
  std::error_code ec;
  return fs::exists(TaskResultPath(dir, task.key), ec);
}

// The unfinished tasks as index ranges of one map each, about 2 per worker in all.
std::vector<Range> PendingRanges(const std::vector<Task>& tasks, const fs::path& dir, int jobs) {
  std::vector<std::vector<int>> groups;  // pending indices, one group per run of one map
  std::string map;
  for (const Task& task : tasks) {
    if (HasResult(dir, task)) continue;
    if (groups.empty() || task.map != map) groups.emplace_back();
    map = task.map;
    groups.back().push_back(task.index);
  }
  std::size_t pending = 0;
  for (const std::vector<int>& group : groups) pending += group.size();
  const std::size_t per_range =
      std::max<std::size_t>(1, (pending + 2 * jobs - 1) / (2 * static_cast<std::size_t>(jobs)));
  std::vector<Range> ranges;
  for (const std::vector<int>& group : groups) {
    const std::size_t count = (group.size() + per_range - 1) / per_range;
    for (std::size_t k = 0; k < count; ++k) {
      const std::size_t begin = k * group.size() / count;
      const std::size_t end = (k + 1) * group.size() / count;
      ranges.push_back({group[begin], group[end - 1]});
    }
  }
  return ranges;
}

pid_t StartWorker(const std::vector<std::string>& command, const Range& range) {
  std::vector<std::string> args = command;
  args.emplace_back("--index");
  args.push_back(fmt::format("{}-{}", range.first, range.last));
  std::vector<char*> argv;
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
  const std::vector<Range> ranges = PendingRanges(tasks, dir, std::max(1, options.jobs));
  ResultCounter counter(tasks, dir);
  ScheduleOutcome outcome;
  Progress& progress = outcome.progress;
  counter.Update(progress);
  progress.resumed = progress.done;
  std::map<pid_t, Range> running;
  std::size_t next = 0;
  bool stop_sent = false;
  auto last_report = Clock::now() - std::chrono::seconds(1);
  while (next < ranges.size() || !running.empty()) {
    if (!stop_sent && ShouldStop(options.should_stop)) {
      for (const auto& [pid, range] : running) {
        kill(pid, options.stop_signal ? options.stop_signal() : SIGTERM);
      }
      stop_sent = true;
      outcome.interrupted = true;
    }
    while (!stop_sent && outcome.failure.empty() && next < ranges.size() &&
           static_cast<int>(running.size()) < std::max(1, options.jobs)) {
      running[StartWorker(options.worker_command, ranges[next])] = ranges[next];
      ++next;
    }
    if (stop_sent || !outcome.failure.empty()) next = ranges.size();
    int status = 0;
    for (pid_t pid = waitpid(-1, &status, WNOHANG); pid > 0; pid = waitpid(-1, &status, WNOHANG)) {
      const auto found = running.find(pid);
      if (found == running.end()) continue;
      const Range range = found->second;
      running.erase(found);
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
