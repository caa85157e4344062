// `marsupial plan` on the real binary: SIGINT during the search stops it within a second.
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include "run_marsupial.hpp"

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
  EXPECT_EQ(plan.at("schema"), "marsupial-plan/1");
  EXPECT_EQ(plan.at("status"), "interrupted");
  const std::string reason = plan.at("reason");
  EXPECT_EQ(reason.rfind("stopped during the search after ", 0), 0u) << reason;
  EXPECT_GT(plan.at("planning_time_s").get<double>(), 1.0) << "the signal came before the search";
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "plan.yaml"));
}

}  // namespace
}  // namespace marsupial
