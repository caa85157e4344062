// SIGINT and SIGTERM sent to the real binary mid-work: simulate, run, plan (during the search) and
// campaign run exit 130 or 143, say `interrupted` in their own files and leave every file of
// their output folder whole.
#include <algorithm>
#include <chrono>
#include <csignal>
#include <fstream>
#include <functional>
#include <iostream>
#include <iterator>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <tuple>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include "marsupial/mission/mission_io.hpp"
#include "marsupial/mission/scenario_io.hpp"

#include "run_marsupial.hpp"

namespace marsupial {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// How long a command may take to show it is mid-work, and to exit once signalled [s]: generous,
// for a loaded machine.
constexpr double kStartBound_s = 90.0;
constexpr double kExitBound_s = 5.0;
// CPU time [s] past which plan and a campaign's task are searching: building open_field or the room
// takes under 0.6 s of it.
constexpr double kSearchCpu_s = 2.0;

const std::string kBinary = MARSUPIAL_BINARY_DIR "/cli/marsupial";

double SecondsSince(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

nlohmann::json ReadJson(const fs::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Starts the executable with `arguments`, stdout and stderr to `dir`/out.log and err.log.
pid_t Start(const fs::path& dir, const std::vector<std::string>& arguments) {
  const std::string out_log = (dir / "out.log").string();
  const std::string err_log = (dir / "err.log").string();
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(kBinary.c_str()));
  for (const std::string& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(open(out_log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644), STDOUT_FILENO);
    dup2(open(err_log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644), STDERR_FILENO);
    execv(kBinary.c_str(), argv.data());
    _exit(127);
  }
  return pid;
}

// CPU time [s] the process has used (user and system), from /proc/<pid>/stat.
double CpuSeconds(pid_t pid) {
  std::istringstream stat(ReadText(fs::path("/proc") / std::to_string(pid) / "stat"));
  std::string field;
  // Fields 14 and 15, counted after the command name's closing parenthesis (field 2).
  std::getline(stat, field, ')');
  for (int i = 3; i <= 13; ++i) stat >> field;
  long long user_ticks = 0;
  long long system_ticks = 0;
  stat >> user_ticks >> system_ticks;
  return static_cast<double>(user_ticks + system_ticks) / static_cast<double>(sysconf(_SC_CLK_TCK));
}

// CPU time [s] of the process and all its descendants, from /proc.
double TreeCpuSeconds(pid_t root) {
  std::vector<std::pair<pid_t, pid_t>> parents;  // (pid, parent pid) of every process
  for (const fs::directory_entry& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.empty() || !std::all_of(name.begin(), name.end(), ::isdigit)) continue;
    std::istringstream stat(ReadText(e.path() / "stat"));
    std::string field;
    std::getline(stat, field, ')');
    char state = 0;
    pid_t parent = 0;
    if (stat >> state >> parent) parents.emplace_back(std::stoi(name), parent);
  }
  std::vector<pid_t> tree = {root};
  for (std::size_t i = 0; i < tree.size(); ++i) {
    for (const auto& [pid, parent] : parents) {
      if (parent == tree[i]) tree.push_back(pid);
    }
  }
  double total = 0.0;
  for (const pid_t pid : tree) total += CpuSeconds(pid);
  return total;
}

// The built-in room, one configuration, a 60 s search.
fs::path WriteRoomCampaign(const fs::path& path) {
  std::ofstream(path) << "time_limit: 60\n"
                         "maps: [room]\n"
                         "configurations:\n  - {name: rrtstar, planner: rrtstar}\n";
  return path;
}

// Lines after the header of a CSV file so far.
int CsvDataRows(const fs::path& path) {
  const std::string text = ReadText(path);
  const auto lines = static_cast<int>(std::count(text.begin(), text.end(), '\n'));
  return lines > 0 ? lines - 1 : 0;
}

// Every row of a CSV file ends in a newline and has the header's cell count.
void ExpectWholeCsv(const fs::path& path) {
  const std::string text = ReadText(path);
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n') << "the last row is cut short";
  std::istringstream lines(text);
  std::string line;
  std::getline(lines, line);
  const auto cells = std::count(line.begin(), line.end(), ',');
  for (int row = 2; std::getline(lines, line); ++row) {
    ASSERT_EQ(std::count(line.begin(), line.end(), ','), cells) << "row " << row << ": " << line;
  }
}

// Every file under `dir` is whole and reads back: no temporary file is left.
void ExpectWholeFiles(const fs::path& dir) {
  for (const fs::directory_entry& entry : fs::recursive_directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    const fs::path& path = entry.path();
    const std::string ext = path.extension().string();
    SCOPED_TRACE(path.string());
    if (ext == ".json") {
      EXPECT_NO_THROW(ReadJson(path));
    } else if (ext == ".csv") {
      ExpectWholeCsv(path);
    } else if (path.filename() == "config.yaml") {
      EXPECT_NO_THROW(LoadScenario(path));
    } else if (ext == ".yaml") {
      EXPECT_NO_THROW(LoadMission(path));
    } else if (ext == ".html") {
      EXPECT_TRUE(ReadText(path).ends_with("</html>\n"));
    } else if (path.filename() == "task.log") {
      // A campaign task's own stderr, line by line: text, any length.
    } else {
      ADD_FAILURE() << "a file that is not whole or not expected";
    }
  }
}

// `marsupial evaluate` on an interrupted run folder evaluates it, validated or not, and its own
// files stay whole.
void ExpectEvaluates(const fs::path& dir) {
  const testing::ProcessResult run = testing::RunMarsupial("evaluate " + dir.string(), true);
  EXPECT_TRUE(run.status == 0 || run.status == 1) << run.out;
  EXPECT_EQ(run.out.find("marsupial: error"), std::string::npos) << run.out;
  ExpectWholeFiles(dir);
}

// Ten waypoints on open_field beside the UGV's start: at wall-clock pace, far longer than a case
// waits.
fs::path WriteOpenFieldMission(const fs::path& path) {
  Mission mission;
  const std::vector<std::pair<Eigen::Vector3d, double>> uav_and_length = {{{-6.7, -7.0, 2.0}, 2.0},
                                                                          {{-6.7, -5.0, 2.0}, 3.0},
                                                                          {{-5.0, -5.0, 2.5}, 3.5},
                                                                          {{-5.0, -7.5, 2.0}, 3.0},
                                                                          {{-6.7, -7.0, 2.0}, 2.0}};
  for (int lap = 0; lap < 2; ++lap) {
    for (const auto& [p_WA, length] : uav_and_length) {
      Waypoint w;
      w.p_WG = {-7.0, -7.0, 0.0};
      w.p_WA = p_WA;
      w.tether_length = length;
      mission.waypoints.push_back(w);
    }
  }
  SaveMission(path, mission);
  return path;
}

// open_field's query as a scenario file, with `rest` (planner and sim blocks) after it.
fs::path WriteOpenFieldScenario(const fs::path& path, const std::string& rest) {
  std::ofstream(path) << "map:\n  path: builtin:open_field\n"
                         "workspace:\n  min: [-9.5, -9.5, 0]\n  max: [9.5, 9.5, 6]\n"
                         "start:\n  ugv_position: [-7, -7]\n"
                         "goal:\n  uav_position: [6, 6, 3]\n"
                      << rest;
  return path;
}

// A plan across open_field (a few seconds until it converges), simulated at wall-clock pace.
fs::path WriteOpenFieldRunScenario(const fs::path& path) {
  return WriteOpenFieldScenario(path,
                                "planner:\n  time_limit: 20\nsim:\n  realtime: true\nseed: 3\n");
}

// open_field's query with a 60 s search that runs to its time limit.
fs::path WriteOpenFieldPlanScenario(const fs::path& path) {
  return WriteOpenFieldScenario(path, "planner:\n  stop_rule: time_limit\n  time_limit: 60\n");
}

// The simulation is under way: the recorder has flushed rows.
bool Simulating(const fs::path& out) { return CsvDataRows(out / "uav.csv") >= 2; }

// One command, how to tell it is mid-work and what its own files say once stopped.
struct Case {
  std::string name;
  std::function<std::vector<std::string>(const fs::path& dir)> arguments;
  std::function<bool(const fs::path& dir, pid_t pid)> mid_work;
  std::function<void(const fs::path& dir)> check_files;
};

void CheckInterruptedSimulation(const fs::path& out) {
  const nlohmann::json summary = ReadJson(out / "summary.json");
  EXPECT_EQ(summary.at("status"), "interrupted");
  EXPECT_GT(summary.at("sim_time").get<double>(), 0.0);
  EXPECT_LT(summary.at("targets_reached").get<int>(), summary.at("targets_total").get<int>())
      << "the mission ended before the signal";
  ExpectEvaluates(out);
}

// plan.json's fields say the search had run for a while when it was stopped.
void ExpectStoppedMidSearch(const nlohmann::json& plan) {
  const std::string reason = plan.at("reason");
  const std::string prefix = "stopped during the search after ";
  ASSERT_EQ(reason.rfind(prefix, 0), 0u) << reason;
  EXPECT_GT(std::stod(reason.substr(prefix.size())), 0.3) << reason;
}

const std::vector<Case>& Cases() {
  static const std::vector<Case> cases = {
      {"simulate",
       [](const fs::path& dir) {
         return std::vector<std::string>{"simulate",
                                         WriteOpenFieldMission(dir / "mission.yaml").string(),
                                         "--map",
                                         "builtin:open_field",
                                         "--realtime",
                                         "-o",
                                         (dir / "out").string()};
       },
       [](const fs::path& dir, pid_t) { return Simulating(dir / "out"); },
       [](const fs::path& dir) { CheckInterruptedSimulation(dir / "out"); }},
      {"run",
       [](const fs::path& dir) {
         return std::vector<std::string>{"run",
                                         WriteOpenFieldRunScenario(dir / "scenario.yaml").string(),
                                         "-o",
                                         (dir / "out").string()};
       },
       [](const fs::path& dir, pid_t) { return Simulating(dir / "out"); },
       [](const fs::path& dir) {
         const nlohmann::json metrics = ReadJson(dir / "out" / "metrics.json");
         EXPECT_EQ(metrics.at("failed_stage"), "simulate");
         EXPECT_EQ(metrics.at("reason"), "interrupted");
         EXPECT_EQ(ReadJson(dir / "out" / "plan.json").at("status"), "solved");
         CheckInterruptedSimulation(dir / "out");
       }},
      {"plan",
       [](const fs::path& dir) {
         return std::vector<std::string>{"plan",
                                         WriteOpenFieldPlanScenario(dir / "scenario.yaml").string(),
                                         "-o",
                                         (dir / "out").string()};
       },
       [](const fs::path&, pid_t pid) { return CpuSeconds(pid) > kSearchCpu_s; },
       [](const fs::path& dir) {
         const nlohmann::json plan = ReadJson(dir / "out" / "plan.json");
         EXPECT_EQ(plan.at("schema"), "marsupial-plan/2");
         EXPECT_EQ(plan.at("status"), "interrupted");
         ExpectStoppedMidSearch(plan);
         // No plan.yaml for an unfinished plan.
         EXPECT_FALSE(fs::exists(dir / "out" / "plan.yaml"));
       }},
      // The room's query finds no path (docs/planner.md): its task searches to the time limit.
      {"campaign",
       [](const fs::path& dir) {
         return std::vector<std::string>{"campaign",
                                         "run",
                                         WriteRoomCampaign(dir / "campaign.yaml").string(),
                                         "-j",
                                         "1",
                                         "-o",
                                         (dir / "out").string()};
       },
       [](const fs::path&, pid_t pid) { return TreeCpuSeconds(pid) > kSearchCpu_s; },
       [](const fs::path& dir) {
         const nlohmann::json campaign = ReadJson(dir / "out" / "campaign.json");
         EXPECT_EQ(campaign.at("tasks").size(), 1u);
         // The stopped task has no result: the next run redoes it.
         for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir / "out")) {
           EXPECT_NE(e.path().filename(), "result.json") << e.path();
         }
         EXPECT_NE(ReadText(dir / "out.log").find("interrupted: 0 of 1 tasks done"),
                   std::string::npos)
             << ReadText(dir / "out.log");
       }},
  };
  return cases;
}

struct Signal {
  int number;
  int exit_status;
  const char* name;
};

constexpr Signal kSignals[] = {{SIGINT, 130, "SIGINT"}, {SIGTERM, 143, "SIGTERM"}};

// Waits until `pid` ends, at most `bound_s`; its raw wait status, or nothing (then killed).
std::optional<int> WaitFor(pid_t pid, double bound_s) {
  const auto since = Clock::now();
  int raw = 0;
  while (SecondsSince(since) < bound_s) {
    if (waitpid(pid, &raw, WNOHANG) == pid) return raw;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill(pid, SIGKILL);
  waitpid(pid, &raw, 0);
  return std::nullopt;
}

class SignalMidWork : public ::testing::TestWithParam<std::tuple<std::size_t, std::size_t>> {};

TEST_P(SignalMidWork, ExitsWithTheSignalsStatusAndWholeInterruptedFiles) {
  const Case& c = Cases()[std::get<0>(GetParam())];
  const Signal& signal = kSignals[std::get<1>(GetParam())];
  const fs::path scratch = testing::ScratchDir("cli_signal");
  setenv("MARSUPIAL_WORLD_DIR", (scratch / "worlds").c_str(), 1);
  const fs::path dir = scratch / (c.name + "_" + signal.name);
  fs::remove_all(dir);
  fs::create_directories(dir);

  const pid_t pid = Start(dir, c.arguments(dir));
  ASSERT_GT(pid, 0);
  const auto started = Clock::now();
  int raw = 0;
  while (!c.mid_work(dir, pid)) {
    if (waitpid(pid, &raw, WNOHANG) == pid) {
      FAIL() << c.name << " ended before it was signalled: " << ReadText(dir / "err.log");
    }
    if (SecondsSince(started) > kStartBound_s) {
      kill(pid, SIGKILL);
      waitpid(pid, &raw, 0);
      FAIL() << c.name << " showed no work in " << kStartBound_s << " s";
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  const auto sent = Clock::now();
  ASSERT_EQ(kill(pid, signal.number), 0);
  const std::optional<int> status = WaitFor(pid, kExitBound_s);
  ASSERT_TRUE(status) << c.name << " did not exit within " << kExitBound_s << " s of "
                      << signal.name;
  const double exit_s = SecondsSince(sent);
  ASSERT_TRUE(WIFEXITED(*status)) << ReadText(dir / "err.log");
  EXPECT_EQ(WEXITSTATUS(*status), signal.exit_status) << ReadText(dir / "err.log");
  EXPECT_EQ(ReadText(dir / "err.log").find("marsupial: error"), std::string::npos)
      << ReadText(dir / "err.log");
  std::cout << c.name << " " << signal.name << ": signalled " << SecondsSince(started) - exit_s
            << " s after the start, exited " << exit_s << " s later\n";

  c.check_files(dir);
  ExpectWholeFiles(dir / "out");
}

INSTANTIATE_TEST_SUITE_P(Commands,
                         SignalMidWork,
                         ::testing::Combine(::testing::Range<std::size_t>(0, Cases().size()),
                                            ::testing::Range<std::size_t>(0, std::size(kSignals))),
                         [](const ::testing::TestParamInfo<SignalMidWork::ParamType>& info) {
                           return Cases()[std::get<0>(info.param)].name + "_" +
                                  kSignals[std::get<1>(info.param)].name;
                         });

}  // namespace
}  // namespace marsupial
