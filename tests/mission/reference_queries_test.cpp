// Tests of reading the reference planner's start, goal and workspace files.
#include "marsupial/mission/reference_queries.hpp"

#include <filesystem>
#include <fstream>
#include <functional>

#include <gtest/gtest.h>

#include "marsupial/mission/input_error.hpp"

namespace marsupial {
namespace {

namespace fs = std::filesystem;

const fs::path kScenarios = fs::path(MARSUPIAL_SHARED_DATA_DIR) / "scenarios";

fs::path WriteTemp(const std::string& name, const std::string& text) {
  const fs::path dir = fs::path(MARSUPIAL_BINARY_DIR) / "tests_tmp" / "reference_queries";
  fs::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

std::string ErrorOf(const std::function<void()>& call) {
  try {
    call();
  } catch (const InputError& error) {
    return error.what();
  }
  return "(no error)";
}

TEST(ReferenceQueries, EveryStartGoalAndWorkspaceOfTheSharedDataLoads) {
  if (!fs::exists(kScenarios)) GTEST_SKIP() << "shared data absent: " << kScenarios;
  int starts = 0;
  int starts_with_uav = 0;
  int goals = 0;
  int workspaces = 0;
  for (const char* map : {"stage_1",
                          "stage_2",
                          "stage_3",
                          "stage_4",
                          "stage_5",
                          "stage_6",
                          "stage_7",
                          "teatro_wall"}) {
    const fs::path starts_file = kScenarios / (std::string(map) + "_starts.yaml");
    for (const std::string& key : ListReferenceKeys(starts_file)) {
      const StartConfig start = LoadReferenceStart(starts_file, key);
      EXPECT_NO_THROW(start.Validate());
      ++starts;
      if (start.p_WA) ++starts_with_uav;
    }
    const fs::path goals_file = kScenarios / (std::string(map) + "_goals.yaml");
    for (const std::string& key : ListReferenceKeys(goals_file)) {
      EXPECT_NO_THROW(LoadReferenceGoal(goals_file, key).Validate());
      ++goals;
    }
    EXPECT_NO_THROW(
        LoadReferenceWorkspace(kScenarios / (std::string(map) + "_workspace.yaml")).Validate());
    ++workspaces;
  }
  // The data's README: 24 starts, 10 of them give only the UGV.
  EXPECT_EQ(starts, 24);
  EXPECT_EQ(starts - starts_with_uav, 10);
  EXPECT_EQ(goals, 50);
  EXPECT_EQ(workspaces, 8);
}

TEST(ReferenceQueries, StartAndGoalValues) {
  if (!fs::exists(kScenarios)) GTEST_SKIP() << "shared data absent: " << kScenarios;
  const StartConfig start = LoadReferenceStart(kScenarios / "teatro_wall_starts.yaml", "test_1");
  EXPECT_EQ(start.p_WG_xy, Eigen::Vector2d(-2.2, -7.0));
  EXPECT_EQ(start.yaw_WG, 0.8824971);
  EXPECT_EQ(start.p_WA, Eigen::Vector3d(-2.2, -7.0, 2.8));
  const GoalConfig goal =
      LoadReferenceGoal(kScenarios / "teatro_wall_goals.yaml", "teatro_wall_pos_final_1");
  EXPECT_EQ(goal.p_WA, Eigen::Vector3d(-6.5, 5.1, 3.4));
  const Box box = LoadReferenceWorkspace(kScenarios / "stage_4_workspace.yaml");
  EXPECT_EQ(box.max.z(), 10.0);
}

TEST(ReferenceQueries, BadEntriesAreRejectedWithTheirLine) {
  const fs::path starts =
      WriteTemp("starts.yaml",
                "a:\n  initial_pos_ugv_x: 1\n  initial_pos_ugv_y: 2\n  initial_pos_ugv_w: 3\n");
  EXPECT_EQ(ErrorOf([&] { LoadReferenceStart(starts, "a"); }),
            starts.string() +
                ":4: a.initial_pos_ugv_w: unknown key (expected "
                "initial_pos_{ugv,uav}_{x,y,z,yaw,pitch,roll})");
  EXPECT_EQ(ErrorOf([&] { LoadReferenceStart(starts, "b"); }),
            starts.string() + ": b: no such entry (the file has a)");
  const fs::path partial_uav =
      WriteTemp("partial.yaml",
                "a:\n  initial_pos_ugv_x: 1\n  initial_pos_ugv_y: 2\n  initial_pos_uav_x: 1\n");
  EXPECT_NE(ErrorOf([&] { LoadReferenceStart(partial_uav, "a"); }).find("a.initial_pos_uav_y"),
            std::string::npos);
  const fs::path goals = WriteTemp("goals.yaml", "g:\n  pose: {x: 1, y: nope, z: 2}\n");
  EXPECT_EQ(ErrorOf([&] { LoadReferenceGoal(goals, "g"); }),
            goals.string() + ":2: g.pose.y = nope: must be a number");
  const fs::path box = WriteTemp(
      "ws.yaml", "ws_x_max: 1\nws_y_max: 1\nws_z_max: 1\nws_x_min: 2\nws_y_min: 0\nws_z_min: 0\n");
  EXPECT_NE(ErrorOf([&] { LoadReferenceWorkspace(box); }).find("must exceed min"),
            std::string::npos);
  const fs::path short_box = WriteTemp("ws_short.yaml", "ws_x_max: 1\n");
  EXPECT_NE(ErrorOf([&] { LoadReferenceWorkspace(short_box); }).find("ws_x_min: is required"),
            std::string::npos);
}

}  // namespace
}  // namespace marsupial
