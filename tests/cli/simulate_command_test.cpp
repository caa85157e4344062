// Tests of `marsupial simulate` with live commands: JSON lines piped into the process on stdin
// and written into a named pipe while the run goes on; the same run folder from two processes.
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <Eigen/Core>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/stat.h>
#include <unistd.h>

#include "run_folder_diff.hpp"
#include "run_marsupial.hpp"
#include "uav_mission.hpp"

namespace {

using marsupial::testing::ProcessResult;
using marsupial::testing::RunMarsupial;

std::filesystem::path Scratch(const std::string& name) {
  const auto dir = std::filesystem::path(MARSUPIAL_BINARY_DIR) / "test_scratch" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// One waypoint on flat ground: the UGV stays at the origin, the UAV hovers beside the platform.
std::filesystem::path HoverMission(const std::filesystem::path& dir) {
  const auto path = dir / "hover.yaml";
  std::ofstream out(path);
  out << R"(marsupial_ugv:
  poses0: {pose: {position: {x: 0, y: 0, z: 0}, orientation: {x: 0, y: 0, z: 0, w: 1}}}
  size: 1
marsupial_uav:
  poses0: {pose: {position: {x: 0.3, y: 0, z: 1.9}}}
  size: 1
tether:
  length0: {length: 1.0}
  size: 1
)";
  return path;
}

// The rows of a CSV file as maps from column name to text.
std::vector<std::vector<std::string>> ReadCsv(const std::filesystem::path& path,
                                              std::vector<std::string>* header) {
  std::ifstream in(path);
  std::string line;
  std::vector<std::vector<std::string>> rows;
  auto split = [](const std::string& text) {
    std::vector<std::string> cells;
    std::istringstream fields(text);
    std::string cell;
    while (std::getline(fields, cell, ',')) cells.push_back(cell);
    return cells;
  };
  std::getline(in, line);
  *header = split(line);
  while (std::getline(in, line)) rows.push_back(split(line));
  return rows;
}

int Column(const std::vector<std::string>& header, const std::string& name) {
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return static_cast<int>(i);
  }
  ADD_FAILURE() << "no column " << name;
  return 0;
}

// What a run folder says about the live target: the closest approach of each robot to it and
// the tether length then.
struct LiveOutcome {
  bool received = false;
  bool reached = false;
  bool uav_targeted = false;  // some row has the commanded point as the UAV's target
  double uav_error = 1e9;     // closest UAV distance to the commanded point
  double ugv_error = 1e9;     // closest UGV distance to the commanded point
  double length_error = 1e9;  // closest tether length to the commanded one
};

LiveOutcome Outcome(const std::filesystem::path& dir,
                    const Eigen::Vector3d& p_WA,
                    const Eigen::Vector2d& p_WG,
                    double length) {
  LiveOutcome outcome;
  std::vector<std::string> header;
  for (const auto& row : ReadCsv(dir / "events.csv", &header)) {
    if (row[1] == "command_received") outcome.received = true;
    if (row[1] == "live_target_reached") outcome.reached = true;
  }
  const auto uav = ReadCsv(dir / "uav.csv", &header);
  const int tx = Column(header, "target_x");
  for (const auto& row : uav) {
    const Eigen::Vector3d target(
        std::stod(row[tx]), std::stod(row[tx + 1]), std::stod(row[tx + 2]));
    if ((target - p_WA).norm() < 1e-9) outcome.uav_targeted = true;
    const Eigen::Vector3d p(std::stod(row[1]), std::stod(row[2]), std::stod(row[3]));
    outcome.uav_error = std::min(outcome.uav_error, (p - p_WA).norm());
  }
  const auto ugv = ReadCsv(dir / "ugv.csv", &header);
  const int length_column = Column(header, "tether_length");
  for (const auto& row : ugv) {
    const Eigen::Vector2d p(std::stod(row[1]), std::stod(row[2]));
    outcome.ugv_error = std::min(outcome.ugv_error, (p - p_WG).norm());
    outcome.length_error =
        std::min(outcome.length_error, std::abs(std::stod(row[length_column]) - length));
  }
  return outcome;
}

const Eigen::Vector3d kUavTarget(0.8, 0.4, 2.2);
const Eigen::Vector2d kUgvTarget(0.3, 0.2);
constexpr double kLengthTarget = 2.5;
constexpr const char* kCommands = R"({"uav": [0.8, 0.4, 2.2], "ugv": [0.3, 0.2], "tether": 2.5})"
                                  "\n";

void ExpectLiveTargetReached(const std::filesystem::path& dir, const ProcessResult& run) {
  ASSERT_EQ(run.status, 0) << run.out;
  const LiveOutcome outcome = Outcome(dir, kUavTarget, kUgvTarget, kLengthTarget);
  EXPECT_TRUE(outcome.received);
  EXPECT_TRUE(outcome.reached);
  EXPECT_TRUE(outcome.uav_targeted);
  // Within the tolerances, plus what a robot travels between two rows (0.05 s).
  EXPECT_LT(outcome.uav_error, 0.16);
  EXPECT_LT(outcome.ugv_error, 0.16);
  EXPECT_LT(outcome.length_error, 0.5);
  // The mission resumed and ended at its own waypoint.
  const auto summary = nlohmann::json::parse(std::ifstream(dir / "summary.json"));
  EXPECT_EQ(summary["status"], "completed");
  EXPECT_EQ(summary["targets_reached"], 1);
}

TEST(SimulateCommand, FollowsCommandsPipedOnStdin) {
  const auto dir = Scratch("cli_simulate_stdin");
  std::ofstream(dir / "commands.jsonl") << kCommands;
  const ProcessResult run =
      RunMarsupial("simulate " + HoverMission(dir).string() + " --commands - -o " +
                       (dir / "run").string() + " < " + (dir / "commands.jsonl").string(),
                   true);
  ExpectLiveTargetReached(dir / "run", run);
}

TEST(SimulateCommand, FollowsCommandsWrittenIntoANamedPipeDuringTheRun) {
  const auto dir = Scratch("cli_simulate_fifo");
  const auto fifo = dir / "commands";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  // The writer waits (up to 60 s) until the run has opened the pipe, writes one command and
  // leaves.
  std::thread writer([&] {
    int fd = -1;
    for (int i = 0; i < 600 && fd < 0; ++i) {
      fd = open(fifo.c_str(), O_WRONLY | O_NONBLOCK);
      if (fd < 0) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    ASSERT_GE(fd, 0) << "the run never opened " << fifo;
    const std::string text = kCommands;
    EXPECT_EQ(write(fd, text.data(), text.size()), static_cast<ssize_t>(text.size()));
    close(fd);
  });
  // Paced to the wall clock, so the run is still going when the writer comes.
  const ProcessResult run =
      RunMarsupial("simulate " + HoverMission(dir).string() + " --realtime --commands " +
                       fifo.string() + " -o " + (dir / "run").string(),
                   true);
  writer.join();
  ExpectLiveTargetReached(dir / "run", run);
}

TEST(SimulateCommand, ReportsABadCommandLineAsAnEventAndGoesOn) {
  const auto dir = Scratch("cli_simulate_bad");
  std::ofstream(dir / "commands.jsonl") << "{\"uav\": [1, 2]}\n";
  const ProcessResult run =
      RunMarsupial("simulate " + HoverMission(dir).string() + " --commands - -o " +
                       (dir / "run").string() + " < " + (dir / "commands.jsonl").string(),
                   true);
  ASSERT_EQ(run.status, 0) << run.out;
  std::ifstream events(dir / "run" / "events.csv");
  const std::string text((std::istreambuf_iterator<char>(events)),
                         std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("command_rejected"), std::string::npos) << text;
  EXPECT_NE(text.find("stdin:1: uav"), std::string::npos) << text;
}

TEST(SimulateCommand, FliesOnlyTheFirstWaypointsWhenAsked) {
  const auto dir = Scratch("cli_simulate_waypoints");
  const auto mission = marsupial::testing::WriteUavMission(
      dir / "two.yaml", {{{0.3, 0.0, 1.9}, 1.0}, {{0.3, 3.0, 1.9}, 3.5}});
  const ProcessResult run = RunMarsupial(
      "simulate " + mission.string() + " --waypoints 1 -o " + (dir / "run").string(), true);
  ASSERT_EQ(run.status, 0) << run.out;
  EXPECT_NE(run.out.find("1 of 1 targets"), std::string::npos) << run.out;
  std::ifstream flown(dir / "run" / "mission.yaml");
  const std::string text((std::istreambuf_iterator<char>(flown)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text.find("poses1"), std::string::npos) << text;

  const ProcessResult bad = RunMarsupial(
      "simulate " + mission.string() + " --waypoints -2 -o " + (dir / "bad").string(), true);
  EXPECT_EQ(bad.status, 2) << bad.out;
  EXPECT_NE(bad.out.find("--waypoints = -2: must be a whole number >= 0"), std::string::npos)
      << bad.out;
  EXPECT_FALSE(std::filesystem::exists(dir / "bad"));
}

TEST(SimulateCommand, SameMissionWritesTheSameRunFolderInTwoProcesses) {
  const auto dir = Scratch("cli_simulate_twice");
  const auto mission =
      marsupial::testing::WriteUavMission(dir / "one.yaml", {{{0.3, 0.0, 1.9}, 1.0}});
  for (const std::string backend : {"exact", "ode"}) {
    // Into the same folder each time, then moved aside: only what the runs wrote can differ.
    for (const char* copy : {"_a", "_b"}) {
      const ProcessResult run = RunMarsupial("simulate " + mission.string() + " --backend " +
                                                 backend + " -o " + (dir / "run").string(),
                                             true);
      ASSERT_EQ(run.status, 0) << run.out;
      std::filesystem::rename(dir / "run", dir / (backend + copy));
    }
    const std::vector<std::string> differences =
        marsupial::testing::RunFolderDifferences(dir / (backend + "_a"), dir / (backend + "_b"));
    EXPECT_TRUE(differences.empty()) << backend << ": " << ::testing::PrintToString(differences);
  }
}

}  // namespace

TEST(SimulateCommand, WinchModeWithTrajectoryTrackingIsAnInputError) {
  const auto dir = Scratch("winch_with_trajectory");
  const ProcessResult run =
      RunMarsupial("simulate " + HoverMission(dir).string() +
                       " --tracking trajectory --winch rtta -o " + (dir / "run").string(),
                   true);
  EXPECT_EQ(run.status, 2);
  EXPECT_EQ(run.out,
            "marsupial: error: --winch = rtta: applies to waypoint tracking only (the "
            "trajectory's winch follows its time law); add --tracking waypoints\n");
  // An unknown tracking is refused the same way.
  const ProcessResult bad = RunMarsupial(
      "simulate " + HoverMission(dir).string() + " --tracking fast -o " + (dir / "run").string(),
      true);
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.out.find("--tracking = fast: must be one of auto, waypoints, trajectory"),
            std::string::npos)
      << bad.out;
}
