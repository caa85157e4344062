// Tests of `marsupial run`: a whole run on flat ground, the same run folder from two processes,
// progress on a terminal only, a refused plan, and bad input.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_folder_diff.hpp"
#include "run_marsupial.hpp"

namespace {

using marsupial::testing::ProcessResult;
using marsupial::testing::RunMarsupial;

std::filesystem::path Scratch() { return marsupial::testing::ScratchDir("cli_run"); }

// Flat ground in a small box; the UAV flies from the platform to `goal`; `eval` is the scenario's
// verdict block.
std::filesystem::path FlatScenario(const std::string& name,
                                   const std::string& goal,
                                   const std::string& eval = "{}") {
  const auto path = Scratch() / (name + ".yaml");
  std::ofstream out(path);
  out << "workspace: {min: [-1, -2, 0], max: [4, 2, 3.5]}\n"
      << "start: {ugv_position: [0, 0], ugv_yaw: 0}\n"
      << "goal: {uav_position: " << goal << ", tolerance: 0.15}\n"
      << "planner: {stop_rule: iterations, iterations: 300}\n"
      << "eval: " << eval << "\n"
      << "seed: 3\n";
  return path;
}

nlohmann::json ReadJson(const std::filesystem::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

int LineCount(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

TEST(RunCommand, PlansSimulatesAndReportsOnFlatGround) {
  const auto dir = Scratch() / "flat";
  std::filesystem::remove_all(dir);
  // Tracking limits wide enough for the waypoint-by-waypoint flight: this test is not the
  // verdict's.
  const ProcessResult run = RunMarsupial(
      "run " +
          FlatScenario("flat",
                       "[2.5, 0.5, 2.0]",
                       "{uav_tracking_limit: 5, ugv_tracking_limit: 5, length_tracking_limit: 5}")
              .string() +
          " -o " + dir.string(),
      true);
  ASSERT_EQ(run.status, 0) << run.out;
  for (const char* file : {"config.yaml",
                           "plan.yaml",
                           "plan.json",
                           "mission.yaml",
                           "summary.json",
                           "uav.csv",
                           "ugv.csv",
                           "tether.csv",
                           "events.csv",
                           "metrics.json",
                           "report.html"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / file)) << file;
  }
  const nlohmann::json metrics = ReadJson(dir / "metrics.json");
  EXPECT_TRUE(metrics.at("ok").get<bool>());
  EXPECT_TRUE(metrics.at("failed_stage").is_null());
  const nlohmann::json& targets = metrics.at("paper").at("targets");
  EXPECT_GE(targets.at("total").get<int>(), 2);
  EXPECT_EQ(targets.at("reached"), targets.at("total"));
  EXPECT_EQ(ReadJson(dir / "plan.json").at("status"), "solved");
  EXPECT_NE(run.out.find("run folder: "), std::string::npos) << run.out;
  EXPECT_TRUE(metrics.at("validation").at("validated").get<bool>());
  EXPECT_NE(run.out.find("validated: the run kept to what its plan was checked for"),
            std::string::npos)
      << run.out;
}

TEST(RunCommand, ARunThatIsNotValidatedPrintsItsReasonsAndExitsOne) {
  const auto dir = Scratch() / "not_validated";
  std::filesystem::remove_all(dir);
  const ProcessResult run = RunMarsupial(
      "run " +
          FlatScenario("not_validated", "[2.5, 0.5, 2.0]", "{uav_tracking_limit: 0.001}").string() +
          " -o " + dir.string(),
      true);
  EXPECT_EQ(run.status, 1) << run.out;
  const nlohmann::json metrics = ReadJson(dir / "metrics.json");
  EXPECT_TRUE(metrics.at("ok").get<bool>());  // every stage finished, every target reached
  const nlohmann::json& validation = metrics.at("validation");
  EXPECT_FALSE(validation.at("validated").get<bool>());
  ASSERT_FALSE(validation.at("reasons").empty());
  const std::string reason = validation.at("reasons")[0].get<std::string>();
  EXPECT_EQ(reason.rfind("UAV tracking error up to ", 0), 0u) << reason;
  EXPECT_NE(run.out.find("not validated ("), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("  " + reason), std::string::npos) << run.out;
}

// Runs `marsupial run` into the same folder each time, then moves the folder to `kept`: the
// folders differ only in what the runs wrote.
void RunInto(const std::string& arguments, const std::filesystem::path& kept) {
  const auto dir = Scratch() / "same_folder";
  std::filesystem::remove_all(dir);
  std::filesystem::remove_all(kept);
  const ProcessResult run = RunMarsupial("run " + arguments + " -o " + dir.string(), true);
  ASSERT_EQ(run.status, 0) << run.out;
  std::filesystem::rename(dir, kept);
}

TEST(RunCommand, SameScenarioAndSeedWriteTheSameRunFolderInTwoProcesses) {
  const std::string scenario =
      FlatScenario("twice",
                   "[1.2, 0.3, 1.8]",
                   "{uav_tracking_limit: 5, ugv_tracking_limit: 5, length_tracking_limit: 5}")
          .string();
  for (const std::string backend : {"exact", "ode"}) {
    const auto a = Scratch() / ("twice_" + backend + "_a");
    const auto b = Scratch() / ("twice_" + backend + "_b");
    RunInto(scenario + " --backend " + backend, a);
    RunInto(scenario + " --backend " + backend, b);
    const std::vector<std::string> differences = marsupial::testing::RunFolderDifferences(a, b);
    EXPECT_TRUE(differences.empty()) << backend << ": " << ::testing::PrintToString(differences);
    EXPECT_EQ(ReadJson(a / "summary.json").at("backend"), backend);
  }
}

// Runs the built executable with stdout and stderr on a pseudo-terminal (util-linux `script`).
ProcessResult RunOnATerminal(const std::string& arguments) {
  return marsupial::testing::RunShell("script -qec '" MARSUPIAL_BINARY_DIR "/cli/marsupial " +
                                      arguments + "' /dev/null < /dev/null");
}

TEST(RunCommand, ShowsProgressOnATerminalAndNotInAPipe) {
  const std::string scenario = FlatScenario("progress", "[2.5, 0.5, 2.0]").string();
  const ProcessResult terminal =
      RunOnATerminal("run " + scenario + " -o " + (Scratch() / "progress_tty").string());
  ASSERT_EQ(terminal.status, 0) << terminal.out;
  for (const char* stage : {"world ready in ", "planned ", "simulated ", "evaluating"}) {
    EXPECT_NE(terminal.out.find(stage), std::string::npos) << stage << " in\n" << terminal.out;
  }
  EXPECT_NE(terminal.out.find("\r\033[K"), std::string::npos) << terminal.out;
  const ProcessResult piped =
      RunMarsupial("run " + scenario + " -o " + (Scratch() / "progress_pipe").string(), true);
  ASSERT_EQ(piped.status, 0) << piped.out;
  EXPECT_EQ(piped.out.find("world ready in "), std::string::npos) << piped.out;
  EXPECT_EQ(piped.out.find("\033[K"), std::string::npos) << piped.out;
}

TEST(RunCommand, RefusedPlanLeavesThePlanStageAndItsReason) {
  const auto dir = Scratch() / "refused";
  std::filesystem::remove_all(dir);
  const ProcessResult run = RunMarsupial(
      "run " + FlatScenario("refused", "[9, 0, 2]").string() + " -o " + dir.string(), true);
  EXPECT_EQ(run.status, 1) << run.out;
  EXPECT_TRUE(std::filesystem::exists(dir / "config.yaml"));
  EXPECT_TRUE(std::filesystem::exists(dir / "plan.json"));
  EXPECT_TRUE(std::filesystem::exists(dir / "report.html"));
  EXPECT_FALSE(std::filesystem::exists(dir / "uav.csv"));
  const nlohmann::json metrics = ReadJson(dir / "metrics.json");
  EXPECT_FALSE(metrics.at("ok").get<bool>());
  EXPECT_EQ(metrics.at("failed_stage"), "plan");
  EXPECT_NE(metrics.at("reason").get<std::string>().find("workspace"), std::string::npos)
      << metrics.dump();
}

TEST(RunCommand, UnknownWorldIsOneLineAndStatusTwo) {
  const ProcessResult run =
      RunMarsupial("run --world nowhere -o " + (Scratch() / "none").string(), true);
  EXPECT_EQ(run.status, 2);
  EXPECT_EQ(LineCount(run.out), 1) << run.out;
  EXPECT_NE(run.out.find("--world = nowhere: must be one of"), std::string::npos) << run.out;
  EXPECT_FALSE(std::filesystem::exists(Scratch() / "none"));
}

TEST(RunCommand, ScenarioAndWorldTogetherAreRefused) {
  const ProcessResult run = RunMarsupial(
      "run " + FlatScenario("both", "[2, 0, 2]").string() + " --world open_field", true);
  EXPECT_EQ(run.status, 2);
  EXPECT_EQ(LineCount(run.out), 1) << run.out;
}

TEST(RunCommand, BadScenarioFieldNamesFileFieldAndRule) {
  const auto path = Scratch() / "bad.yaml";
  std::ofstream(path) << "goal: {uav_position: [2, 0, 2], tolerance: -1}\n";
  const ProcessResult run =
      RunMarsupial("run " + path.string() + " -o " + (Scratch() / "bad_run").string(), true);
  EXPECT_EQ(run.status, 2);
  EXPECT_EQ(LineCount(run.out), 1) << run.out;
  EXPECT_NE(run.out.find("bad.yaml"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("tolerance"), std::string::npos) << run.out;
  EXPECT_FALSE(std::filesystem::exists(Scratch() / "bad_run"));
}

}  // namespace
