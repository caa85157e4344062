// A plan depends only on its scenario and seed: `marsupial plan` in separate processes and
// planner::Plan called for A, B, A in one process write byte-identical plan.yaml files.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "marsupial/eval/plan_file.hpp"
#include "marsupial/mission/mission_io.hpp"
#include "marsupial/mission/scenario_io.hpp"
#include "marsupial/pipeline/load_world.hpp"
#include "marsupial/planner/plan.hpp"

namespace marsupial {
namespace {

std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

int PlanInto(const std::filesystem::path& binary,
             const std::filesystem::path& scenario,
             const std::filesystem::path& dir) {
  const std::string command = binary.string() + " plan " + scenario.string() + " -o " +
                              dir.string() + " > " + (dir.string() + ".log") + " 2>&1";
  return std::system(command.c_str());
}

// An open_field query under the iteration stop rule, with its own seed.
std::filesystem::path WriteScenario(const std::filesystem::path& dir, int seed) {
  const std::filesystem::path path = dir / ("scenario_" + std::to_string(seed) + ".yaml");
  std::ofstream out(path);
  out << "map:\n  path: builtin:open_field\n"
         "workspace:\n  min: [-9.5, -9.5, 0]\n  max: [9.5, 9.5, 6]\n"
         "start:\n  ugv_position: [-7, -7]\n  ugv_yaw: 0.785\n"
         "goal:\n  uav_position: [6, 6, 3]\n"
         "planner:\n  stop_rule: iterations\n  iterations: 1500\n  time_limit: 60\n"
         "seed: "
      << seed << "\n";
  return path;
}

TEST(PlanDeterminism, PlansInOneProcessEqualPlansInSeparateProcesses) {
  const std::filesystem::path binary =
      std::filesystem::path(MARSUPIAL_BINARY_DIR) / "cli" / "marsupial";
  ASSERT_TRUE(std::filesystem::exists(binary)) << binary;
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "marsupial_plan_determinism";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::filesystem::path a = WriteScenario(dir, 11);
  const std::filesystem::path b = WriteScenario(dir, 12);

  // A, B, A in three processes.
  ASSERT_EQ(PlanInto(binary, a, dir / "a1"), 0) << ReadFile(dir / "a1.log");
  ASSERT_EQ(PlanInto(binary, b, dir / "b"), 0) << ReadFile(dir / "b.log");
  ASSERT_EQ(PlanInto(binary, a, dir / "a2"), 0) << ReadFile(dir / "a2.log");
  const std::string a1 = ReadFile(dir / "a1" / "plan.yaml");
  const std::string b1 = ReadFile(dir / "b" / "plan.yaml");
  ASSERT_FALSE(a1.empty());
  EXPECT_EQ(a1, ReadFile(dir / "a2" / "plan.yaml"));
  EXPECT_NE(a1, b1) << "another seed should give another path";

  // A, B, A in this process.
  const Scenario scenario_a = LoadScenario(a);
  const Scenario scenario_b = LoadScenario(b);
  const maps::World world = pipeline::LoadWorld(scenario_a);
  for (const Scenario* s : {&scenario_a, &scenario_b, &scenario_a}) {
    const planner::PlanResult result = planner::Plan(*s, world);
    ASSERT_EQ(result.status, planner::PlanStatus::kSolved) << result.reason;
    EXPECT_EQ(FormatMission(eval::ToMission(result)), s == &scenario_a ? a1 : b1)
        << "seed " << s->seed;
  }
}

}  // namespace
}  // namespace marsupial
