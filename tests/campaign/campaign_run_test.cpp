// Tests of `marsupial campaign run` on the real binary: a small campaign of the built-in worlds
// interrupted by SIGINT and resumed, a serial run that merges to the same table, the OMPL logs
// loaded by ompl_benchmark_statistics, and the report checked in headless Chromium.
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "../cli/run_marsupial.hpp"

namespace marsupial::campaign {
namespace {

namespace fs = std::filesystem;
using marsupial::testing::RunMarsupial;
using marsupial::testing::RunShell;

// The small campaign (tests/campaign/small_campaign.yaml): corridor and room under RRT* and
// RRT-Connect, corridor x RRT* flown.
constexpr const char* kCampaignFile = MARSUPIAL_SOURCE_DIR "/tests/campaign/small_campaign.yaml";
constexpr int kTasks = 4;
const std::set<std::string> kWallClockColumns = {
    "task_time", "planning_time", "optimization_time", "first_solution_time", "sim_wall_time"};

// A reason with the durations it quotes ("no path found in 0.25 s") masked.
std::string WithoutDurations(const std::string& reason) {
  const auto is_number = [](char c) {
    return std::isdigit(static_cast<unsigned char>(c)) || c == '.';
  };
  std::string out;
  std::size_t i = 0;
  while (i < reason.size()) {
    std::size_t end = i;
    while (end < reason.size() && is_number(reason[end])) ++end;
    const bool seconds =
        end > i && reason.compare(end, 2, " s") == 0 &&
        (end + 2 == reason.size() || !std::isalnum(static_cast<unsigned char>(reason[end + 2])));
    if (seconds) {
      out += "# s";
      i = end + 2;
    } else {
      out += reason.substr(i, std::max<std::size_t>(end - i, 1));
      i = std::max(end, i + 1);
    }
  }
  return out;
}

using Table = std::vector<std::map<std::string, std::string>>;

std::vector<std::string> SplitCsvLine(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      fields.back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      fields.emplace_back();
    } else if (c != '\r') {
      fields.back() += c;
    }
  }
  return fields;
}

Table ParseCsv(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = SplitCsvLine(line);
  Table table;
  while (std::getline(in, line)) {
    const std::vector<std::string> fields = SplitCsvLine(line);
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < header.size() && i < fields.size(); ++i) row[header[i]] = fields[i];
    table.push_back(row);
  }
  return table;
}

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

struct FileIdentity {
  ino_t inode = 0;
  std::int64_t mtime_ns = 0;
  std::string content;
  bool operator==(const FileIdentity&) const = default;
};

FileIdentity IdentityOf(const fs::path& path) {
  struct stat info {};
  stat(path.c_str(), &info);
  return {.inode = info.st_ino,
          .mtime_ns = info.st_mtim.tv_sec * 1000000000LL + info.st_mtim.tv_nsec,
          .content = ReadFile(path)};
}

std::vector<fs::path> ResultFiles(const fs::path& dir) {
  std::vector<fs::path> files;
  if (!fs::exists(dir / "tasks")) return files;
  for (const auto& entry : fs::recursive_directory_iterator(dir / "tasks")) {
    if (entry.path().filename() == "result.json") files.push_back(entry.path());
  }
  return files;
}

// Starts `marsupial campaign run` on `dir` and sends it SIGINT once a first task has finished.
int RunAndInterrupt(const fs::path& campaign, const fs::path& dir) {
  const std::string binary = MARSUPIAL_BINARY_DIR "/cli/marsupial";
  const pid_t pid = fork();
  if (pid == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    dup2(null, STDOUT_FILENO);
    execl(binary.c_str(),
          binary.c_str(),
          "campaign",
          "run",
          campaign.c_str(),
          "-j",
          "2",
          "-o",
          dir.c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto start = std::chrono::steady_clock::now();
  while (ResultFiles(dir).empty() &&
         std::chrono::steady_clock::now() - start < std::chrono::seconds(60)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

class CampaignRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scratch_ = marsupial::testing::ScratchDir("campaign_run_test");
    fs::remove_all(scratch_ / "parallel");
    fs::remove_all(scratch_ / "serial");
    campaign_ = scratch_ / "small.yaml";
    fs::copy_file(kCampaignFile, campaign_, fs::copy_options::overwrite_existing);

    interrupted_status_ = RunAndInterrupt(campaign_, scratch_ / "parallel");
    for (const fs::path& file : ResultFiles(scratch_ / "parallel")) {
      finished_[file] = IdentityOf(file);
    }
    resumed_ = RunMarsupial("campaign run " + campaign_.string() + " -j 2 -o " +
                            (scratch_ / "parallel").string());
    serial_ = RunMarsupial("campaign run " + campaign_.string() + " -j 1 -o " +
                           (scratch_ / "serial").string());
  }

  static inline fs::path scratch_;
  static inline fs::path campaign_;
  static inline int interrupted_status_ = -1;
  static inline std::map<fs::path, FileIdentity> finished_;
  static inline marsupial::testing::ProcessResult resumed_;
  static inline marsupial::testing::ProcessResult serial_;
};

TEST_F(CampaignRun, SigintEndsItWith130AndResumingRedoesNoFinishedTask) {
  EXPECT_EQ(interrupted_status_, 130);
  ASSERT_FALSE(finished_.empty());
  EXPECT_LT(finished_.size(), static_cast<std::size_t>(kTasks)) << "nothing was left to resume";
  ASSERT_EQ(resumed_.status, 0) << resumed_.out;
  EXPECT_EQ(ResultFiles(scratch_ / "parallel").size(), static_cast<std::size_t>(kTasks));
  for (const auto& [file, identity] : finished_) {
    EXPECT_EQ(IdentityOf(file), identity) << file << " was written again";
  }
}

TEST_F(CampaignRun, ParallelAndSerialRunsMergeToTheSameTable) {
  ASSERT_EQ(serial_.status, 0) << serial_.out;
  const Table parallel = ParseCsv(ReadFile(scratch_ / "parallel" / "results.csv"));
  const Table serial = ParseCsv(ReadFile(scratch_ / "serial" / "results.csv"));
  ASSERT_EQ(parallel.size(), static_cast<std::size_t>(kTasks));
  ASSERT_EQ(serial.size(), parallel.size());
  for (std::size_t i = 0; i < parallel.size(); ++i) {
    for (const auto& [column, value] : parallel[i]) {
      if (kWallClockColumns.contains(column)) continue;
      if (column == "reason") {
        EXPECT_EQ(WithoutDurations(value), WithoutDurations(serial[i].at(column))) << "task " << i;
        continue;
      }
      EXPECT_EQ(value, serial[i].at(column)) << "task " << i << ", column " << column;
    }
  }
  // The flown task was validated or not, and flown; the others were not flown.
  EXPECT_EQ(parallel[0].at("flown"), "1");
  EXPECT_NE(parallel[0].at("validated"), "");
  EXPECT_EQ(parallel[0].at("status"),
            parallel[0].at("validated") == "1" ? "validated" : "not_validated");
  EXPECT_EQ(parallel[1].at("status"), "solved");
  EXPECT_EQ(parallel[2].at("status"), "unsolved");
  EXPECT_EQ(parallel[2].at("plan_status"), "no_solution");
}

TEST_F(CampaignRun, OmplLogsLoadWithOneRunRowPerTaskEqualToTheTable) {
  const fs::path db = scratch_ / "parallel" / "benchmark.db";
  fs::remove(db);
  const auto load = RunShell("ompl_benchmark_statistics " + (scratch_ / "parallel").string() +
                             "/ompl/*.log -d " + db.string() + " 2>&1");
  ASSERT_EQ(load.status, 0) << load.out;
  const auto dump =
      RunShell("sqlite3 -header -csv " + db.string() + " 'SELECT * FROM runs ORDER BY task_index'");
  ASSERT_EQ(dump.status, 0) << dump.out;
  const Table runs = ParseCsv(dump.out);
  const Table table = ParseCsv(ReadFile(scratch_ / "parallel" / "results.csv"));
  ASSERT_EQ(runs.size(), table.size());
  for (std::size_t i = 0; i < runs.size(); ++i) {
    EXPECT_EQ(runs[i].at("task_index"), table[i].at("index"));
    for (const auto& [column, value] : table[i]) {
      if (column == "index" || column == "key" || column == "map" || column == "query" ||
          column == "configuration" || column == "planner" || column == "fly") {
        continue;
      }
      ASSERT_TRUE(runs[i].contains(column)) << "no run property " << column;
      const std::string& stored = runs[i].at(column);
      if (value.empty() || stored.empty()) {
        EXPECT_EQ(stored, value) << "task " << i << ", column " << column;
        continue;
      }
      char* end = nullptr;
      const double number = std::strtod(value.c_str(), &end);
      if (*end == '\0') {
        EXPECT_NEAR(std::stod(stored), number, 1e-12 * std::max(1.0, std::abs(number)))
            << "task " << i << ", column " << column;
      } else {
        EXPECT_EQ(stored, value) << "task " << i << ", column " << column;
      }
    }
  }
}

// The merged report in headless Chromium (report/test/check_campaign_report.mjs): its rates,
// boxes and failure rows agree with results.csv, the flown task's validated rate and simulated
// figures included.
TEST_F(CampaignRun, TheReportAgreesWithTheTableInABrowser) {
  ASSERT_EQ(resumed_.status, 0) << resumed_.out;
  const fs::path dir = scratch_ / "parallel";
  const std::string checker = MARSUPIAL_SOURCE_DIR "/report/test/check_campaign_report.mjs";
  const std::string plots =
      "planning_time,uav_length,clearance_tether,sim_clearance_tether,catenary_deviation_max";
  const auto check =
      RunShell(std::string(MARSUPIAL_NODE) + " " + checker + " " + (dir / "report.html").string() +
               " " + (dir / "results.csv").string() + " " + (scratch_ / "report.png").string() +
               " --plots " + plots + " 2>&1");
  ASSERT_EQ(check.status, 0) << check.out;
  // The flown task's figures: a box over all maps and one for corridor, both of rrtstar.
  EXPECT_NE(check.out.find("\"sim_clearance_tether\": 2"), std::string::npos) << check.out;
}

// One corridor task of `limits` under a 60 s search that only the time limit ends.
std::string OneTaskCampaign(const std::string& limits) {
  return "time_limit: 60\nmaps: [corridor]\nlimits: " + limits +
         "\nconfigurations:\n  - {name: a, planner: rrtstar, set: {planner.stop_rule: "
         "time_limit}}\n";
}

TEST(CampaignRunTask, TheWallTimeLimitKillsTheTaskAndIsItsStatus) {
  const fs::path dir = marsupial::testing::ScratchDir("campaign_run_test") / "timeout";
  fs::remove_all(dir);
  const fs::path file = dir.parent_path() / "timeout.yaml";
  std::ofstream(file) << OneTaskCampaign("{task_time: 1}");
  const auto run =
      RunMarsupial("campaign run-task " + file.string() + " --index 0 -o " + dir.string());
  ASSERT_EQ(run.status, 0) << run.out;
  const std::string result = ReadFile(dir / "tasks/corridor/builtin/a/s0/result.json");
  EXPECT_NE(result.find("\"status\": \"timeout\""), std::string::npos) << result;
  EXPECT_NE(result.find("killed after 1 s (limits.task_time)"), std::string::npos) << result;
  // Finished: a second call runs nothing.
  const auto again =
      RunMarsupial("campaign run-task " + file.string() + " --index 0 -o " + dir.string());
  EXPECT_EQ(again.status, 0);
  EXPECT_NE(again.out.find("0 run, 1 already finished"), std::string::npos) << again.out;
}

TEST(CampaignRunTask, TheMemoryLimitIsItsStatus) {
  const fs::path dir = marsupial::testing::ScratchDir("campaign_run_test") / "memory";
  fs::remove_all(dir);
  const fs::path file = dir.parent_path() / "memory.yaml";
  std::ofstream(file) << OneTaskCampaign("{memory: 64}");
  const auto run =
      RunMarsupial("campaign run-task " + file.string() + " --index 0 -o " + dir.string());
  ASSERT_EQ(run.status, 0) << run.out;
  EXPECT_NE(run.out.find("corridor/builtin/a/s0: memory_limit (out of memory (limits.memory = "
                         "64 MiB))"),
            std::string::npos)
      << run.out;
}

TEST(CampaignRunTask, AFolderOfAnotherVersionOfTheCampaignIsRefused) {
  const fs::path dir = marsupial::testing::ScratchDir("campaign_run_test") / "versions";
  fs::remove_all(dir);
  const fs::path first = dir.parent_path() / "version_1.yaml";
  const fs::path second = dir.parent_path() / "version_2.yaml";
  std::ofstream(first) << OneTaskCampaign("{task_time: 1}");
  std::ofstream(second) << OneTaskCampaign("{task_time: 1}") << "seeds: [1]\n";
  ASSERT_EQ(
      RunMarsupial("campaign run-task " + first.string() + " --index 0 -o " + dir.string()).status,
      0);
  const auto refused =
      RunMarsupial("campaign run-task " + second.string() + " --index 0 -o " + dir.string(), true);
  EXPECT_EQ(refused.status, 2);
  EXPECT_EQ(std::count(refused.out.begin(), refused.out.end(), '\n'), 1) << refused.out;
  EXPECT_NE(refused.out.find("campaign.json: hash = "), std::string::npos) << refused.out;
}

}  // namespace
}  // namespace marsupial::campaign
