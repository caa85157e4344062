// RunCampaignTasks with a shell worker that claims and finishes tasks as `campaign run-task` does.
#include "marsupial/campaign/scheduler.hpp"

#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "marsupial/campaign/campaign_folder.hpp"
#include "marsupial/campaign/task_result.hpp"

namespace marsupial::campaign {
namespace {

namespace fs = std::filesystem;

// Arguments: keys file, result template, log, folder, then "--index I-J --claim TOKEN". Each task
// takes 0.2 s; the log gets "start PID I-J" per worker and "task I PID" per task it ran.
constexpr const char* kWorker = R"(#!/bin/sh
keys=$1; template=$2; log=$3; dir=$4; first=${6%-*}; last=${6#*-}; token=$8
echo "start $$ $6" >> "$log"
i=$first
while [ "$i" -le "$last" ]; do
  key=$(sed -n "$((i + 1))p" "$keys")
  if [ ! -e "$dir/tasks/$key/result.json" ] && mkdir -p "$dir/claims/$token" &&
     (set -C; : > "$dir/claims/$token/$i") 2>/dev/null; then
    sleep 0.2
    mkdir -p "$dir/tasks/$key"
    cp "$template" "$dir/tasks/$key/result.json"
    echo "task $i $$" >> "$log"
  fi
  i=$((i + 1))
done
)";

struct WorkerLog {
  int workers = 0;
  std::map<int, std::vector<std::string>> runs;  // task index -> worker pids that ran it
};

class Scheduler : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::path(::testing::TempDir()) /
            ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(root_);
    fs::create_directories(root_ / "dir" / "tasks");
    std::ofstream(root_ / "worker.sh") << kWorker;
    TaskResult result;
    result.status = TaskStatus::kSolved;
    WriteTaskResult(root_ / "template.json", result);
  }

  // `counts[m]` tasks on map m, in map order.
  std::vector<Task> MakeTasks(const std::vector<int>& counts) const {
    std::vector<Task> tasks;
    std::ofstream keys(root_ / "keys");
    for (std::size_t m = 0; m < counts.size(); ++m) {
      for (int q = 0; q < counts[m]; ++q) {
        Task task;
        task.index = static_cast<int>(tasks.size());
        task.map = "map" + std::to_string(m);
        task.key = task.map + "/q" + std::to_string(q) + "/c/s0";
        keys << task.key << "\n";
        tasks.push_back(task);
      }
    }
    return tasks;
  }

  ScheduleOutcome Run(const std::vector<Task>& tasks, int jobs) const {
    ScheduleOptions options;
    options.jobs = jobs;
    options.worker_command = {"/bin/sh",
                              (root_ / "worker.sh").string(),
                              (root_ / "keys").string(),
                              (root_ / "template.json").string(),
                              (root_ / "log").string(),
                              (root_ / "dir").string()};
    return RunCampaignTasks(tasks, root_ / "dir", options);
  }

  WorkerLog ReadLog() const {
    WorkerLog log;
    std::ifstream in(root_ / "log");
    std::string kind;
    while (in >> kind) {
      std::string a, b;
      in >> a >> b;
      if (kind == "start") ++log.workers;
      if (kind == "task") log.runs[std::stoi(a)].push_back(b);
    }
    return log;
  }

  fs::path root_;
};

TEST_F(Scheduler, AWorkerLeftWithoutAMapSharesTheLargestOneAndNoTaskRunsTwice) {
  const std::vector<Task> tasks = MakeTasks({6, 2});
  const ScheduleOutcome outcome = Run(tasks, 2);
  EXPECT_TRUE(outcome.failure.empty()) << outcome.failure;
  EXPECT_EQ(outcome.progress.done, 8);
  const WorkerLog log = ReadLog();
  // One worker per map, and the one that finished map1 joins map0: three world builds.
  EXPECT_EQ(log.workers, 3);
  ASSERT_EQ(log.runs.size(), 8U);
  std::set<std::string> map0_workers;
  for (const auto& [index, pids] : log.runs) {
    EXPECT_EQ(pids.size(), 1U) << "task " << index;
    if (index < 6) map0_workers.insert(pids.front());
  }
  EXPECT_EQ(map0_workers.size(), 2U);
  EXPECT_FALSE(fs::exists(root_ / "dir" / "claims"));
}

TEST_F(Scheduler, FinishedTasksAreNotRunAgainAndOneOpenTaskGetsOneWorker) {
  const std::vector<Task> tasks = MakeTasks({2, 3});
  for (const Task& task : {tasks[0], tasks[1], tasks[2], tasks[3]}) {
    fs::create_directories(TaskFolder(root_ / "dir", task.key));
    fs::copy_file(root_ / "template.json", TaskResultPath(root_ / "dir", task.key));
  }
  const ScheduleOutcome outcome = Run(tasks, 2);
  EXPECT_EQ(outcome.progress.resumed, 4);
  EXPECT_EQ(outcome.progress.done, 5);
  const WorkerLog log = ReadLog();
  EXPECT_EQ(log.workers, 1);  // a single open task is not shared
  EXPECT_EQ((std::set<int>{4}), [&] {
    std::set<int> run;
    for (const auto& [index, pids] : log.runs) run.insert(index);
    return run;
  }());
}

TEST(ClaimTask, OnlyTheFirstClaimOfATaskUnderOneTokenSucceeds) {
  const fs::path dir = fs::path(::testing::TempDir()) / "claim_task";
  fs::remove_all(dir);
  EXPECT_FALSE(IsClaimed(dir, "7", 3));
  EXPECT_TRUE(ClaimTask(dir, "7", 3));
  EXPECT_TRUE(IsClaimed(dir, "7", 3));
  EXPECT_FALSE(ClaimTask(dir, "7", 3));
  EXPECT_TRUE(ClaimTask(dir, "8", 3));
  EXPECT_TRUE(fs::exists(ClaimFolder(dir, "7") / "3"));
}

}  // namespace
}  // namespace marsupial::campaign
