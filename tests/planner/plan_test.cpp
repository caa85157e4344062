// End-to-end planning on small maps built in code and on a built-in world.
#include "marsupial/planner/plan.hpp"

#include <cmath>
#include <iostream>
#include <vector>

#include <gtest/gtest.h>

#include "marsupial/maps/builtin_worlds.hpp"
#include "marsupial/maps/occupancy_map.hpp"

namespace marsupial::planner {
namespace {

// Flat floor at z in [-0.05, 0] over [-6, 6] x [-4, 4] and a wall x in [0, 0.3], y in [-4, 4],
// z in [0, 1.2] (0.1 m voxels): the UGV cannot cross it, the UAV and tether must go over it.
maps::World WallWorld(double wall_height = 1.2) {
  std::vector<Eigen::Vector3d> occupied;
  std::vector<Eigen::Vector3d> floor;
  for (double x = -5.95; x < 6.0; x += 0.1) {
    for (double y = -3.95; y < 4.0; y += 0.1) {
      floor.emplace_back(x, y, -0.05);
      occupied.emplace_back(x, y, -0.05);
      if (x > 0.0 && x < 0.3) {
        for (double z = 0.05; z < wall_height; z += 0.1) occupied.emplace_back(x, y, z);
      }
    }
  }
  const Box workspace{Eigen::Vector3d(-6, -4, 0), Eigen::Vector3d(6, 4, 5)};
  std::vector<Eigen::Vector3d> obstacles;
  for (const auto& p : occupied) {
    if (p.z() > 0.0) obstacles.push_back(p);
  }
  return maps::MakeWorld(maps::OccupancyMap::FromVoxels(0.1, occupied),
                         maps::OccupancyMap::FromVoxels(0.1, obstacles),
                         maps::OccupancyMap::FromVoxels(0.1, floor),
                         workspace);
}

Scenario WallScenario() {
  Scenario s;
  s.workspace = {Eigen::Vector3d(-6, -4, 0), Eigen::Vector3d(6, 4, 5)};
  s.start.p_WG_xy = {-3.0, 0.0};
  s.goal.p_WA = {2.5, 0.5, 3.0};
  s.planner.time_limit_s = 5.0;
  s.seed = 3;
  return s;
}

TEST(Plan, CrossesAWallWithTheUavAndTheTetherAndPassesTheExactCheck) {
  const maps::World world = WallWorld();
  const Scenario scenario = WallScenario();
  const PlanResult r = Plan(scenario, world);
  ASSERT_EQ(r.status, PlanStatus::kSolved) << r.reason;
  ASSERT_GE(r.waypoints.size(), 2u);
  EXPECT_LE((r.waypoints.back().p_WA - scenario.goal.p_WA).norm(), scenario.goal.tolerance + 1e-9);
  EXPECT_EQ(r.waypoints.front().time_s, 0.0);
  for (std::size_t i = 1; i < r.waypoints.size(); ++i) {
    EXPECT_GT(r.waypoints[i].time_s, r.waypoints[i - 1].time_s);
    EXPECT_LT(r.waypoints[i].p_WG.x(), 0.0);  // the UGV stays on its side of the wall
  }
  // An independent check with the exact voxels finds nothing.
  std::vector<Waypoint> path;
  for (const PlannedWaypoint& w : r.waypoints)
    path.push_back({w.p_WG, w.yaw_WG, w.p_WA, w.tether_length});
  const VerifyReport report =
      VerifyPath(path, world.obstacles, MakeVerifyOptions(scenario), &world.field);
  EXPECT_TRUE(report.ok()) << report.violations.front().reason;
  EXPECT_GE(report.minimum.tether, scenario.tether.clearance);
  EXPECT_GE(r.time_to_first_solution_s, 0.0);
}

TEST(Plan, RefusesAGoalAboveTheWorkspace) {
  const maps::World world = WallWorld();
  Scenario scenario = WallScenario();
  scenario.goal.p_WA = {2.5, 0.5, 6.0};
  const PlanResult r = Plan(scenario, world);
  EXPECT_EQ(r.status, PlanStatus::kGoalOutsideWorkspace);
  EXPECT_NE(r.reason.find("outside the workspace"), std::string::npos) << r.reason;
}

TEST(Plan, RefusesAGoalTooCloseToTheObstacles) {
  const maps::World world = WallWorld();
  Scenario scenario = WallScenario();
  scenario.goal.p_WA = {0.55, 0.0, 1.0};  // 0.25 m from the wall's face
  const PlanResult r = Plan(scenario, world);
  EXPECT_EQ(r.status, PlanStatus::kGoalInCollision);
  EXPECT_NE(r.reason.find("below the UAV clearance"), std::string::npos) << r.reason;
}

TEST(Plan, RefusesAStartOffTheDrivableGround) {
  const maps::World world = WallWorld();
  Scenario scenario = WallScenario();
  scenario.start.p_WG_xy = {-7.5, 0.0};
  EXPECT_EQ(Plan(scenario, world).status, PlanStatus::kStartNotDrivable);
}

TEST(Plan, RefusesAStartInCollision) {
  const maps::World world = WallWorld();
  Scenario scenario = WallScenario();
  scenario.start.p_WG_xy = {-0.3, 0.0};  // the body touches the wall
  EXPECT_EQ(Plan(scenario, world).status, PlanStatus::kStartInCollision);
}

TEST(Plan, ReportsNoSolutionWhenTheWallIsTooHigh) {
  const maps::World world = WallWorld(4.9);
  Scenario scenario = WallScenario();
  scenario.planner.time_limit_s = 1.0;
  const PlanResult r = Plan(scenario, world);
  EXPECT_TRUE(r.status == PlanStatus::kNoSolution || r.status == PlanStatus::kGoalUnreachable)
      << ToString(r.status) << ": " << r.reason;
  EXPECT_TRUE(r.waypoints.empty());
}

// Drivable floor only at x < -3 (the obstacles' floor runs on), a pillar x in [-1, -0.7],
// y in [-1, 1] up to z = 4.5 between the UGV start and the goal: every UGV position within 6 m of
// the goal's (x, y) is off the ground, and from the start the tether to the goal hits the pillar.
maps::World PillarWorld() {
  std::vector<Eigen::Vector3d> occupied;
  std::vector<Eigen::Vector3d> floor;
  std::vector<Eigen::Vector3d> obstacles;
  for (double x = -5.95; x < 6.0; x += 0.1) {
    for (double y = -3.95; y < 4.0; y += 0.1) {
      occupied.emplace_back(x, y, -0.05);
      if (x < -3.0) floor.emplace_back(x, y, -0.05);
      if (x > -1.0 && x < -0.7 && std::abs(y) < 1.0) {
        for (double z = 0.05; z < 4.5; z += 0.1) {
          occupied.emplace_back(x, y, z);
          obstacles.emplace_back(x, y, z);
        }
      }
    }
  }
  const Box workspace{Eigen::Vector3d(-6, -4, 0), Eigen::Vector3d(6, 4, 5)};
  return maps::MakeWorld(maps::OccupancyMap::FromVoxels(0.1, occupied),
                         maps::OccupancyMap::FromVoxels(0.1, obstacles),
                         maps::OccupancyMap::FromVoxels(0.1, floor),
                         workspace);
}

TEST(Plan, FindsGoalConfigurationsWithTheUgvFarFromTheGoal) {
  const maps::World world = PillarWorld();
  Scenario scenario = WallScenario();
  scenario.start.p_WG_xy = {-5.0, 0.0};
  scenario.goal.p_WA = {3.0, 0.0, 2.0};
  const PlanResult r = Plan(scenario, world);
  ASSERT_EQ(r.status, PlanStatus::kSolved) << ToString(r.status) << ": " << r.reason;
  EXPECT_LE((r.waypoints.back().p_WA - scenario.goal.p_WA).norm(), scenario.goal.tolerance + 1e-9);
  EXPECT_GT((r.waypoints.back().p_WG.head<2>() - scenario.goal.p_WA.head<2>()).norm(), 6.0);
}

TEST(Plan, PlansTheCorridorBuiltinWorld) {
  const maps::BuiltinWorld builtin =
      maps::MakeBuiltinWorld("corridor", maps::DefaultBuiltinWorldDir());
  const maps::World world = maps::LoadWorld(builtin.map_path, builtin.workspace);
  Scenario scenario;
  scenario.workspace = {builtin.workspace.min, builtin.workspace.max};
  scenario.start.p_WG_xy = builtin.ugv_start.head<2>();
  scenario.start.yaw_WG = builtin.ugv_start_yaw;
  scenario.goal.p_WA = builtin.uav_goal;
  const PlanResult r = Plan(scenario, world);
  ASSERT_EQ(r.status, PlanStatus::kSolved) << r.reason;
  EXPECT_EQ(r.after.violations, 0u);
}

}  // namespace
}  // namespace marsupial::planner
