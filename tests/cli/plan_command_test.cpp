// Tests of `marsupial plan` on the real binary: a solved plan, a
// refusal and no solution (exit 1), the campaign's table, and SIGINT during the search.
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>
#include <unistd.h>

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

namespace marsupial {
namespace {

using Clock = std::chrono::steady_clock;

TEST(PlanCommand, SigintDuringTheSearchExits130WithinASecondWithWholeFiles) {
  const std::filesystem::path dir = testing::ScratchDir("plan_sigint");
  std::filesystem::remove_all(dir / "out");
  const std::filesystem::path scenario = dir / "scenario.yaml";
  {
    std::ofstream out(scenario);
    out << "map:\n  path: builtin:open_field\n"
           "workspace:\n  min: [-9.5, -9.5, 0]\n  max: [9.5, 9.5, 6]\n"
           "start:\n  ugv_position: [-7, -7]\n"
           "goal:\n  uav_position: [6, 6, 3]\n"
           "planner:\n  stop_rule: time_limit\n  time_limit: 60\n";
  }
  const std::string binary = MARSUPIAL_BINARY_DIR "/cli/marsupial";
  const std::string output = (dir / "out").string();
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string log = (dir / "plan.log").string();
    std::freopen(log.c_str(), "w", stdout);
    execl(binary.c_str(), binary.c_str(), "plan", scenario.c_str(), "-o", output.c_str(), nullptr);
    _exit(127);
  }
  // The world takes about a second to build; by then the 60 s search is running.
  std::this_thread::sleep_for(std::chrono::seconds(6));
  const auto sent = Clock::now();
  ASSERT_EQ(kill(pid, SIGINT), 0);
  int raw = 0;
  ASSERT_EQ(waitpid(pid, &raw, 0), pid);
  const double exit_s = std::chrono::duration<double>(Clock::now() - sent).count();
  ASSERT_TRUE(WIFEXITED(raw));
  EXPECT_EQ(WEXITSTATUS(raw), 130);
  EXPECT_LT(exit_s, 1.0);

  // plan.json is whole and says where it stopped; no plan.yaml for an unfinished plan.
  std::ifstream in(dir / "out" / "plan.json");
  const nlohmann::json plan = nlohmann::json::parse(in);
  EXPECT_EQ(plan.at("schema"), "marsupial-plan/2");
  EXPECT_EQ(plan.at("status"), "interrupted");
  const std::string reason = plan.at("reason");
  EXPECT_EQ(reason.rfind("stopped during the search after ", 0), 0u) << reason;
  EXPECT_GT(plan.at("planning_time_s").get<double>(), 1.0) << "the signal came before the search";
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "plan.yaml"));
}

}  // namespace
}  // namespace marsupial
