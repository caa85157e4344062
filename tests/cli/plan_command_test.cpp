// Tests of `marsupial plan` on the real binary: a solved plan, a refusal and no solution (exit 1)
// (signals: signal_test.cpp).
#include <filesystem>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "run_marsupial.hpp"
#include "wall_world.hpp"

namespace {

using marsupial::testing::ProcessResult;
using marsupial::testing::RunMarsupial;

std::filesystem::path Scratch() { return marsupial::testing::ScratchDir("cli_plan"); }

// `marsupial plan` over a wall of `wall_height` [m] to `goal`, into Scratch() / name.
ProcessResult PlanOver(double wall_height,
                       const std::string& goal,
                       const std::string& name,
                       double time_limit_s = 20.0) {
  const auto map = marsupial::testing::WriteWallMap(Scratch() / (name + ".bt"), wall_height);
  const auto scenario =
      marsupial::testing::WriteWallScenario(Scratch() / (name + ".yaml"), map, goal, time_limit_s);
  const auto dir = Scratch() / name;
  std::filesystem::remove_all(dir);
  return RunMarsupial("plan " + scenario.string() + " -o " + dir.string());
}

TEST(PlanCommand, SolvesOverAWallAndWritesThePlan) {
  const ProcessResult run = PlanOver(1.2, "[2.0, 0.5, 3.0]", "solved");
  ASSERT_EQ(run.status, 0) << run.out;
  EXPECT_EQ(run.out.rfind("solved: ", 0), 0u) << run.out;
  EXPECT_TRUE(std::filesystem::exists(Scratch() / "solved" / "plan.yaml"));
  EXPECT_TRUE(std::filesystem::exists(Scratch() / "solved" / "plan.json"));
}

TEST(PlanCommand, RefusalIsExitOneWithItsReason) {
  const ProcessResult run = PlanOver(1.2, "[2.0, 0.5, 6.0]", "refused");
  EXPECT_EQ(run.status, 1) << run.out;
  EXPECT_EQ(run.out.rfind("goal_outside_workspace: ", 0), 0u) << run.out;
  EXPECT_NE(run.out.find("outside the workspace"), std::string::npos) << run.out;
  EXPECT_FALSE(std::filesystem::exists(Scratch() / "refused" / "plan.yaml"));
}

TEST(PlanCommand, NoSolutionIsExitOne) {
  // The wall reaches the workspace's top: neither the UAV nor the tether can pass.
  const ProcessResult run = PlanOver(4.95, "[2.0, 0.5, 3.0]", "unsolved", 2.0);
  EXPECT_EQ(run.status, 1) << run.out;
  const bool no_path =
      run.out.rfind("no_solution: ", 0) == 0 || run.out.rfind("goal_unreachable: ", 0) == 0;
  EXPECT_TRUE(no_path) << run.out;
  EXPECT_FALSE(std::filesystem::exists(Scratch() / "unsolved" / "plan.yaml"));
}

}  // namespace
