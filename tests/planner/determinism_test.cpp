// Same seed and an iteration-count stop: `marsupial plan` writes byte-identical plan.yaml files.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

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

TEST(PlanDeterminism, SameSeedAndIterationStopGiveIdenticalPlanFiles) {
  const std::filesystem::path binary =
      std::filesystem::path(MARSUPIAL_BINARY_DIR) / "cli" / "marsupial";
  if (!std::filesystem::exists(binary))
    GTEST_SKIP() << "marsupial executable not built: " << binary;
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "marsupial_plan_determinism";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::filesystem::path scenario = dir / "scenario.yaml";
  {
    std::ofstream out(scenario);
    out << "map:\n  path: builtin:open_field\n"
           "workspace:\n  min: [-9.5, -9.5, 0]\n  max: [9.5, 9.5, 6]\n"
           "start:\n  ugv_position: [-7, -7]\n  ugv_yaw: 0.785\n"
           "goal:\n  uav_position: [6, 6, 3]\n"
           "planner:\n  stop_rule: iterations\n  iterations: 1500\n  time_limit: 60\n"
           "seed: 11\n";
  }
  ASSERT_EQ(PlanInto(binary, scenario, dir / "a"), 0) << ReadFile(dir / "a.log");
  ASSERT_EQ(PlanInto(binary, scenario, dir / "b"), 0) << ReadFile(dir / "b.log");
  const std::string a = ReadFile(dir / "a" / "plan.yaml");
  const std::string b = ReadFile(dir / "b" / "plan.yaml");
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a, b);
}

}  // namespace
