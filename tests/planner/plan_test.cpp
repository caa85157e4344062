// End-to-end planning on small maps built in code and on a built-in world.
#include "marsupial/planner/plan.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "marsupial/catenary/curve.hpp"
#include "marsupial/catenary/solver.hpp"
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

// Distance [m] from p to the nearest of the obstacles' occupied leaves (cubes), by brute force.
double NearestCube(const std::vector<std::pair<Eigen::Vector3d, double>>& cubes,
                   const Eigen::Vector3d& p) {
  double nearest = std::numeric_limits<double>::infinity();
  for (const auto& [centre, size] : cubes) {
    const double d = ((p - centre).cwiseAbs().array() - 0.5 * size).cwiseMax(0.0).matrix().norm();
    nearest = std::min(nearest, d);
  }
  return nearest;
}

// An independent check of a plan, through neither VerifyPath nor the maps' exact clearances: at
// every waypoint and at states at most 0.1 m apart between (linearly interpolated), the UAV point
// and the catenary's points (0.05 m apart) against every occupied cube by brute force, and the
// UGV body box against the octree with FCL. The catenary's sampling may hide up to half its
// spacing, so the tether is held to its clearance less 0.025 m.
::testing::AssertionResult ClearOfTheObstacles(const std::vector<PlannedWaypoint>& path,
                                               const Scenario& scenario,
                                               const maps::World& world) {
  std::vector<std::pair<Eigen::Vector3d, double>> cubes;
  world.obstacles.ForEachOccupiedLeaf(
      [&](const Eigen::Vector3d& centre, double size) { cubes.emplace_back(centre, size); });
  const double spacing = 0.05;
  const auto check = [&](const PlannedWaypoint& w, double at) -> std::string {
    const double d_uav = NearestCube(cubes, w.p_WA);
    if (d_uav < scenario.robot.uav.clearance) {
      return "UAV " + std::to_string(d_uav) + " m from an obstacle at waypoint " +
             std::to_string(at);
    }
    const Eigen::Matrix3d R_WG = Eigen::AngleAxisd(w.yaw_WG, Eigen::Vector3d::UnitZ()).matrix();
    const Eigen::Vector3d& size = scenario.robot.ugv.body_size;
    const double gap = 0.1;  // the body starts this far above the pose point
    Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
    X_WB.linear() = R_WG;
    X_WB.translation() = w.p_WG + Eigen::Vector3d(0, 0, gap + 0.5 * (size.z() - gap));
    const maps::ShapeClearance body =
        world.collision.Box(X_WB, Eigen::Vector3d(size.x(), size.y(), size.z() - gap), 2.0);
    if (body.collides || body.distance < scenario.robot.ugv.clearance) {
      return "UGV body " + std::to_string(body.distance) + " m from an obstacle at waypoint " +
             std::to_string(at);
    }
    const Eigen::Vector3d p_WO = w.p_WG + R_WG * scenario.robot.winch.p_GO;
    const catenary::Catenary shape =
        catenary::SolveCatenary({.p_WO = p_WO,
                                 .p_WA = w.p_WA,
                                 .length = w.tether_length,
                                 .weight_per_length = scenario.tether.WeightPerLength(),
                                 .ground_z = w.p_WG.z()});
    const int count = static_cast<int>(std::ceil(shape.length / spacing)) + 1;
    for (const Eigen::Vector3d& q : catenary::SamplePoints(shape, count)) {
      const double d = NearestCube(cubes, q);
      if (d < scenario.tether.clearance - 0.5 * spacing) {
        return "tether " + std::to_string(d) + " m from an obstacle at waypoint " +
               std::to_string(at);
      }
    }
    return "";
  };
  for (std::size_t i = 0; i < path.size(); ++i) {
    const PlannedWaypoint& a = path[i];
    const PlannedWaypoint& b = i + 1 < path.size() ? path[i + 1] : path[i];
    const double move = std::max({(b.p_WA - a.p_WA).norm(),
                                  (b.p_WG - a.p_WG).norm(),
                                  std::abs(b.tether_length - a.tether_length)});
    const int states = std::max(1, static_cast<int>(std::ceil(move / 0.1)));
    for (int k = 0; k < states; ++k) {
      const double t = static_cast<double>(k) / states;
      PlannedWaypoint w = a;
      w.p_WG = a.p_WG + t * (b.p_WG - a.p_WG);
      w.yaw_WG = a.yaw_WG + t * (b.yaw_WG - a.yaw_WG);
      w.p_WA = a.p_WA + t * (b.p_WA - a.p_WA);
      w.tether_length = a.tether_length + t * (b.tether_length - a.tether_length);
      const std::string failure = check(w, static_cast<double>(i) + t);
      if (!failure.empty()) return ::testing::AssertionFailure() << failure;
    }
  }
  return ::testing::AssertionSuccess();
}

Scenario WallScenario() {
  Scenario s;
  s.workspace = {Eigen::Vector3d(-6, -4, 0), Eigen::Vector3d(6, 4, 5)};
  s.start.p_WG_xy = {-3.0, 0.0};
  s.goal.p_WA = {2.5, 0.5, 3.0};
  s.planner.time_limit_s = 5.0;
  s.seed = 3;
  // The wall is as high as the outlet: over the default tracking tolerances (the UAV 0.1 m along
  // the chord and the length 0.05 m change the slack by 0.15 m) no tether length clears it by its
  // clearance plus the sag it may gain, so these tests plan nominal lengths.
  s.planner.robust_lengths = false;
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
  // An independent check by brute force finds nothing, and finds the UAV put on the wall's top.
  EXPECT_TRUE(ClearOfTheObstacles(r.waypoints, scenario, world));
  std::vector<PlannedWaypoint> broken = r.waypoints;
  broken[broken.size() / 2].p_WA = {0.15, 0.0, 1.4};
  EXPECT_FALSE(ClearOfTheObstacles(broken, scenario, world));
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

// The tension at the UAV of any catenary is at least w (z_A - z_lowest), and its lowest point is
// no higher than the outlet (1.25 m): with the UAV goal at z = 3 m every tether pulls it with at
// least 0.654 N/m x 1.75 m = 1.14 N, above a 1 N bound.
TEST(Plan, RefusesAGoalWhoseTethersAllExceedTheMaxTension) {
  const maps::World world = WallWorld();
  Scenario scenario = WallScenario();
  scenario.tether.max_tension = 1.0;
  const PlanResult r = Plan(scenario, world);
  EXPECT_EQ(r.status, PlanStatus::kTetherTooTense) << r.reason;
  EXPECT_NE(r.reason.find("tether.max_tension = 1"), std::string::npos) << r.reason;
  // Without the bound the same query is solved, every predicted tension finite and below 50 N.
  scenario.tether.max_tension = 50.0;
  const PlanResult solved = Plan(scenario, world);
  ASSERT_EQ(solved.status, PlanStatus::kSolved) << solved.reason;
  for (const PlannedWaypoint& w : solved.waypoints) {
    EXPECT_GT(w.predicted_tension_uav_n, 0.0);
    EXPECT_LT(w.predicted_tension_uav_n, 50.0);
    EXPECT_GT(w.predicted_tension_outlet_n, 0.0);
  }
}

TEST(Plan, RefusesAGoalLowerAboveTheGroundThanTheUavRadiusAndItsMargin) {
  const maps::World world = WallWorld();
  Scenario scenario = WallScenario();
  scenario.goal.p_WA = {-2.0, 2.0, 0.35};  // radius 0.3 + 0.1 needs 0.4
  const PlanResult r = Plan(scenario, world);
  EXPECT_EQ(r.status, PlanStatus::kGoalInCollision) << r.reason;
  EXPECT_NE(r.reason.find("above the ground"), std::string::npos) << r.reason;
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
  EXPECT_TRUE(ClearOfTheObstacles(r.waypoints, scenario, world));
}

// The corridor built-in world's query on its world.
struct CorridorQuery {
  maps::BuiltinWorld builtin = maps::MakeBuiltinWorld("corridor", maps::DefaultBuiltinWorldDir());
  maps::World world = maps::LoadWorld(builtin.map_path, builtin.workspace);
  Scenario scenario = [this] {
    Scenario s;
    s.workspace = {builtin.workspace.min, builtin.workspace.max};
    s.start.p_WG_xy = builtin.ugv_start.head<2>();
    s.start.yaw_WG = builtin.ugv_start_yaw;
    s.goal.p_WA = builtin.uav_goal;
    return s;
  }();
};

TEST(Plan, PlansTheCorridorBuiltinWorld) {
  const CorridorQuery q;
  const Scenario& scenario = q.scenario;
  const maps::World& world = q.world;
  const PlanResult r = Plan(scenario, world);
  ASSERT_EQ(r.status, PlanStatus::kSolved) << r.reason;
  EXPECT_TRUE(ClearOfTheObstacles(r.waypoints, scenario, world));
}

// BIT* over several goal states: OMPL 1.5's graph pruning crashed it here when it published a
// solution whose goal it had pruned.
TEST(Plan, PlansTheCorridorWithBitStarOverSeveralGoalStates) {
  CorridorQuery q;
  Scenario& scenario = q.scenario;
  const maps::World& world = q.world;
  scenario.planner.planner = PlannerKind::kBitStar;
  scenario.planner.stop_rule = StopRule::kIterations;
  scenario.planner.iterations = 2000;
  const PlanResult r = Plan(scenario, world);
  ASSERT_EQ(r.status, PlanStatus::kSolved) << r.reason;
  EXPECT_TRUE(ClearOfTheObstacles(r.waypoints, scenario, world));
}

}  // namespace
}  // namespace marsupial::planner
