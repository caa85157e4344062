// Tests of `marsupial evaluate`: a simulated run re-evaluated, beside the paper, and bad input.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_marsupial.hpp"
#include "uav_mission.hpp"

namespace {

using marsupial::testing::ProcessResult;
using marsupial::testing::RunMarsupial;

std::filesystem::path Scratch() { return marsupial::testing::ScratchDir("cli_evaluate"); }

// A short mission on flat ground: take off, climb to 2 m, move 1 m sideways.
std::filesystem::path ShortMission() {
  return marsupial::testing::WriteUavMission(Scratch() / "short.yaml",
                                             {{{0.3, 0.0, 2.0}, 1.0}, {{0.3, 1.0, 2.0}, 1.5}});
}

// One simulated run folder shared by the tests.
const std::filesystem::path& SimulatedRun() {
  static const std::filesystem::path dir = [] {
    const auto d = Scratch() / "run";
    std::filesystem::remove_all(d);
    const ProcessResult run =
        RunMarsupial("simulate " + ShortMission().string() + " -o " + d.string(), true);
    EXPECT_EQ(run.status, 0) << run.out;
    return d;
  }();
  return dir;
}

TEST(EvaluateCommand, RewritesMetricsFromTheRunFolder) {
  const auto& dir = SimulatedRun();
  std::filesystem::remove(dir / "metrics.json");
  std::filesystem::remove(dir / "report.html");
  const ProcessResult run = RunMarsupial("evaluate " + dir.string() + " --format json");
  ASSERT_EQ(run.status, 0) << run.out;
  const nlohmann::json json = nlohmann::json::parse(run.out);
  EXPECT_FALSE(json.contains("paper_reference"));
  EXPECT_TRUE(json.contains("paper"));  // this run's own Table 4 figures
  EXPECT_TRUE(std::filesystem::exists(dir / "metrics.json"));
  EXPECT_TRUE(std::filesystem::exists(dir / "report.html"));
}

TEST(EvaluateCommand, PaperRowSitsBesideTheRunsFigures) {
  const ProcessResult text =
      RunMarsupial("evaluate " + SimulatedRun().string() + " --paper scenario2");
  ASSERT_EQ(text.status, 0) << text.out;
  EXPECT_NE(text.out.find("beside the paper: scenario2"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("765.0"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("49.99"), std::string::npos) << text.out;

  const ProcessResult json =
      RunMarsupial("evaluate " + SimulatedRun().string() + " --paper teatro_ptr --format json");
  ASSERT_EQ(json.status, 0) << json.out;
  const nlohmann::json parsed = nlohmann::json::parse(json.out);
  EXPECT_EQ(parsed.at("paper_reference").at("row"), "teatro_ptr");
  EXPECT_DOUBLE_EQ(parsed.at("paper_reference").at("figures").at("tether_released_m").get<double>(),
                   19.57);
}

TEST(EvaluateCommand, ARunNotValidatedUnderItsConfigExitsOneWithTheReason) {
  // The same run judged against a tension limit written into its config.yaml.
  const auto dir = Scratch() / "tension_limited";
  std::filesystem::remove_all(dir);
  std::filesystem::copy(SimulatedRun(), dir);
  std::string config;
  {
    std::ifstream in(dir / "config.yaml");
    config.assign(std::istreambuf_iterator<char>(in), {});
  }
  const std::string unset = "max_tension: ~";
  const auto at = config.find(unset);
  ASSERT_NE(at, std::string::npos) << config;
  config.replace(at, unset.size(), "max_tension: 0.01");
  std::ofstream(dir / "config.yaml") << config;
  const ProcessResult run = RunMarsupial("evaluate " + dir.string(), true);
  EXPECT_EQ(run.status, 1) << run.out;
  EXPECT_NE(run.out.find("not validated (1 reason(s)):\n  tension at the UAV "), std::string::npos)
      << run.out;
  EXPECT_NE(run.out.find("above tether.max_tension = 0.01 N"), std::string::npos) << run.out;
}

TEST(EvaluateCommand, UnknownPaperRowIsOneLineAndStatusTwo) {
  const ProcessResult run =
      RunMarsupial("evaluate " + SimulatedRun().string() + " --paper scenario9", true);
  EXPECT_EQ(run.status, 2);
  EXPECT_EQ(std::count(run.out.begin(), run.out.end(), '\n'), 1) << run.out;
  EXPECT_NE(run.out.find("--paper = scenario9: must be one of scenario1|"), std::string::npos)
      << run.out;
}

TEST(EvaluateCommand, MissingFolderIsStatusTwo) {
  const ProcessResult run = RunMarsupial("evaluate " + (Scratch() / "absent").string(), true);
  EXPECT_EQ(run.status, 2) << run.out;
  EXPECT_EQ(std::count(run.out.begin(), run.out.end(), '\n'), 1) << run.out;
}

}  // namespace
