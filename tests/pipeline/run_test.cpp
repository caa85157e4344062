// Run: the same scenario and seed, run twice in one process on each backend, write the same run
// folder (every file byte for byte, the wall-clock fields masked).
#include "marsupial/pipeline/run.hpp"

#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "marsupial/mission/enum_names.hpp"
#include "marsupial/pipeline/load_world.hpp"

#include "run_folder_diff.hpp"

namespace marsupial::pipeline {
namespace {

using testing::MaskWallClock;
using testing::RunFolderDifferences;

std::filesystem::path Scratch() {
  const auto dir = std::filesystem::path(MARSUPIAL_BINARY_DIR) / "test_scratch" / "pipeline_run";
  std::filesystem::create_directories(dir);
  return dir;
}

// Flat ground; the UAV flies from the platform to a goal 1.2 m away, planned by iterations.
Scenario ShortFlight(TetherBackend backend) {
  Scenario s;
  s.workspace = {.min = {-1, -2, 0}, .max = {4, 2, 3.5}};
  s.start.p_WG_xy = Eigen::Vector2d(0, 0);
  s.goal.p_WA = Eigen::Vector3d(1.2, 0.3, 1.8);
  s.planner.stop_rule = StopRule::kIterations;
  s.planner.iterations = 300;
  s.sim.backend = backend;
  s.seed = 3;
  return s;
}

// Runs `scenario` into the same folder each time, then moves the folder to `kept`: the folders
// differ only in what the run wrote.
void RunInto(const Scenario& scenario,
             const maps::World& world,
             const std::filesystem::path& kept) {
  const std::filesystem::path dir = Scratch() / "run";
  std::filesystem::remove_all(dir);
  std::filesystem::remove_all(kept);
  RunOptions options;
  options.output_dir = dir;
  const RunResult result = Run(scenario, world, options);
  ASSERT_TRUE(result.ok) << result.reason;
  std::filesystem::rename(dir, kept);
}

class RunTwice : public ::testing::TestWithParam<TetherBackend> {};

TEST_P(RunTwice, SameScenarioAndSeedWriteTheSameRunFolder) {
  const Scenario scenario = ShortFlight(GetParam());
  scenario.Validate();
  const maps::World world = LoadWorld(scenario);
  const std::string name(EnumName(GetParam()));
  const std::filesystem::path a = Scratch() / (name + "_a");
  const std::filesystem::path b = Scratch() / (name + "_b");
  RunInto(scenario, world, a);
  RunInto(scenario, world, b);
  const std::vector<std::string> differences = RunFolderDifferences(a, b);
  EXPECT_TRUE(differences.empty()) << ::testing::PrintToString(differences);
  EXPECT_EQ(testing::FileNames(a).size(), 11u) << ::testing::PrintToString(testing::FileNames(a));
}

INSTANTIATE_TEST_SUITE_P(Backends,
                         RunTwice,
                         ::testing::Values(TetherBackend::kExact, TetherBackend::kOde),
                         [](const auto& info) { return std::string(EnumName(info.param)); });

TEST(MaskWallClock, HidesOnlyTheWallClockValues) {
  const std::string summary =
      "{\n  \"sim_time\": 12.5,\n  \"wall_time\": 0.81,\n  \"real_time_factor\": 15.4,\n"
      "  \"steps\": 12500\n}\n";
  EXPECT_EQ(MaskWallClock(summary),
            "{\n  \"sim_time\": 12.5,\n  \"wall_time\": <wall clock>,\n"
            "  \"real_time_factor\": <wall clock>,\n  \"steps\": 12500\n}\n");
  const std::string metrics = "\"wall_time\": {\n  \"value\": 0.8,\n  \"unit\": \"s\"\n},";
  EXPECT_EQ(MaskWallClock(metrics), "\"wall_time\": <wall clock>,");
  const std::string report =
      "{\"subtitle\":\"run: winch rtta, backend exact, real-time factor "
      "15.4\",\"title\":\"marsupial run\"}";
  EXPECT_EQ(MaskWallClock(report),
            "{\"subtitle\":\"run: winch rtta, backend exact, real-time factor <wall clock>\","
            "\"title\":\"marsupial run\"}");
}

}  // namespace
}  // namespace marsupial::pipeline
