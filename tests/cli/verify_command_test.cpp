// Tests of `marsupial verify` on the real binary: a clear mission (exit 0) and one through a wall
// (exit 1, a violation line).
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "marsupial/mission/mission_io.hpp"

#include "run_marsupial.hpp"
#include "wall_world.hpp"

namespace {

using marsupial::testing::ProcessResult;
using marsupial::testing::RunMarsupial;

std::filesystem::path Scratch() { return marsupial::testing::ScratchDir("cli_verify"); }

// Two waypoints: the UGV still at (-2.5, 0), the UAV from above the UGV to `p_WA`.
std::filesystem::path UavMission(const std::string& name, const Eigen::Vector3d& p_WA) {
  marsupial::Mission mission;
  for (const Eigen::Vector3d& uav : {Eigen::Vector3d(-2.5, 0.0, 2.0), p_WA}) {
    marsupial::Waypoint w;
    w.p_WG = Eigen::Vector3d(-2.5, 0.0, 0.0);
    w.p_WA = uav;
    w.tether_length = (uav - Eigen::Vector3d(-2.5, 0.0, 1.25)).norm() + 0.2;
    mission.waypoints.push_back(w);
  }
  const auto path = Scratch() / (name + ".yaml");
  marsupial::SaveMission(path, mission);
  return path;
}

std::filesystem::path Map() {
  static const std::filesystem::path map =
      marsupial::testing::WriteWallMap(Scratch() / "wall.bt", 1.2);
  return map;
}

TEST(VerifyCommand, ClearMissionIsExitZero) {
  const ProcessResult run = RunMarsupial(
      "verify " + UavMission("clear", {-1.0, 0.0, 2.0}).string() + " --map " + Map().string());
  EXPECT_EQ(run.status, 0) << run.out;
  EXPECT_NE(run.out.find("ok: no violation\n"), std::string::npos) << run.out;
  EXPECT_EQ(run.out.find("violation uav_clearance"), std::string::npos) << run.out;
}

TEST(VerifyCommand, MissionIntoTheWallIsExitOneWithAViolationLine) {
  // The UAV ends 0.1 m in front of the wall's face at x = 0, below its top.
  const ProcessResult run = RunMarsupial(
      "verify " + UavMission("into_wall", {-0.1, 0.0, 0.8}).string() + " --map " + Map().string());
  EXPECT_EQ(run.status, 1) << run.out;
  EXPECT_NE(run.out.find("\nviolation uav_clearance: "), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("violation(s)\n"), std::string::npos) << run.out;
}

}  // namespace
