// Shortcuts, the Ceres solve and its re-solves on a small world built in code.
#include "trajectory_optimizer.hpp"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "marsupial/maps/occupancy_map.hpp"

namespace marsupial::planner {
namespace {

// Flat floor at z in [-0.05, 0] over [-4, 4] x [-4, 4] and a pillar x, y in [2, 2.4], z in
// [0, 3] (0.1 m voxels).
maps::World PillarWorld() {
  std::vector<Eigen::Vector3d> occupied;
  std::vector<Eigen::Vector3d> floor;
  std::vector<Eigen::Vector3d> obstacles;
  for (double x = -3.95; x < 4.0; x += 0.1) {
    for (double y = -3.95; y < 4.0; y += 0.1) {
      floor.emplace_back(x, y, -0.05);
      occupied.emplace_back(x, y, -0.05);
      if (x > 2.0 && x < 2.4 && y > 2.0 && y < 2.4) {
        for (double z = 0.05; z < 3.0; z += 0.1) {
          occupied.emplace_back(x, y, z);
          obstacles.emplace_back(x, y, z);
        }
      }
    }
  }
  const Box workspace{Eigen::Vector3d(-4, -4, 0), Eigen::Vector3d(4, 4, 4)};
  return maps::MakeWorld(maps::OccupancyMap::FromVoxels(0.1, occupied),
                         maps::OccupancyMap::FromVoxels(0.1, obstacles),
                         maps::OccupancyMap::FromVoxels(0.1, floor),
                         workspace);
}

FeasibilityOptions Options(const maps::World& world) {
  FeasibilityOptions o;
  o.margin = 0.5 * world.field.resolution();
  return o;
}

// The UGV standing at (-2, -2), the UAV zig-zagging 0.4 m either side of the line from
// (-1.5, -2, 2) to (1.5, -2, 2); every waypoint with its shortest tether.
Trajectory ZigZag(const FeasibilityChecker& checker, const MotionLimits& limits) {
  Trajectory t;
  for (int i = 0; i <= 12; ++i) {
    const double side = i == 0 || i == 12 ? 0.0 : (i % 2 == 0 ? 0.4 : -0.4);
    const StateCheck s =
        checker.CheckState({-2.0, -2.0}, Eigen::Vector3d(-1.5 + 0.25 * i, -2.0 + side, 2.0));
    EXPECT_EQ(s.status, StateStatus::kValid) << i;
    t.points.push_back({.p_WG = s.p_WG, .p_WA = s.p_WA, .tether_length = s.tether_length});
  }
  t.dt = TimeAtLimits(t.points, limits);
  return t;
}

double UavLength(const Trajectory& t) {
  double length = 0.0;
  for (std::size_t i = 1; i < t.points.size(); ++i) {
    length += (t.points[i].p_WA - t.points[i - 1].p_WA).norm();
  }
  return length;
}

double Duration(const Trajectory& t) {
  double total = 0.0;
  for (const double dt : t.dt) total += dt;
  return total;
}

std::vector<Eigen::Vector3d> UavPath(const Trajectory& t) {
  std::vector<Eigen::Vector3d> path;
  for (const TrajectoryPoint& p : t.points) path.push_back(p.p_WA);
  return path;
}

TEST(TurningCost, IsOneMinusCosinePerTurn) {
  EXPECT_NEAR(TurningCost({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}}), 1.0, 1e-12);
  EXPECT_NEAR(TurningCost({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}), 0.0, 1e-12);
  EXPECT_NEAR(TurningAngle({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {2, 1, 0}}), M_PI, 1e-12);
}

TEST(ShortcutTrajectory, StraightensAZigZagInFreeSpaceAndKeepsItsEnds) {
  const maps::World world = PillarWorld();
  const FeasibilityChecker checker(world, Options(world));
  const MotionLimits limits;
  const Trajectory input = ZigZag(checker, limits);
  const Trajectory out = ShortcutTrajectory(input, checker, limits);
  ASSERT_EQ(out.points.size(), input.points.size());
  EXPECT_EQ(out.points.front().p_WA, input.points.front().p_WA);
  EXPECT_EQ(out.points.back().p_WA, input.points.back().p_WA);
  // The straight line is 3 m; the zig-zag about 5.6 m.
  EXPECT_GT(UavLength(input), 5.0);
  EXPECT_LT(UavLength(out), 3.3);
  EXPECT_LT(Duration(out), 0.65 * Duration(input));
  // Every waypoint is a valid state with at least its shortest tether.
  for (const TrajectoryPoint& p : out.points) {
    const StateCheck s = checker.CheckState(p.p_WG.head<2>(), p.p_WA);
    ASSERT_EQ(s.status, StateStatus::kValid);
    EXPECT_GE(p.tether_length, s.tether_length - 1e-9);
  }
}

TEST(ShortcutTrajectory, DoesNotCutThroughThePillar) {
  const maps::World world = PillarWorld();
  const FeasibilityChecker checker(world, Options(world));
  const MotionLimits limits;
  // Below the pillar: from (1, 2.2, 2) by (2.2, 0.9, 2) to (3.4, 2.2, 2), 0.6 m from its
  // corners; the chord runs through it.
  Trajectory input;
  const std::vector<Eigen::Vector3d> corners = {{1.0, 2.2, 2.0}, {2.2, 0.9, 2.0}, {3.4, 2.2, 2.0}};
  for (std::size_t c = 0; c + 1 < corners.size(); ++c) {
    for (int k = c == 0 ? 0 : 1; k <= 4; ++k) {
      const Eigen::Vector3d p_WA = corners[c] + 0.25 * k * (corners[c + 1] - corners[c]);
      const StateCheck s = checker.CheckState({-2.0, -2.0}, p_WA);
      ASSERT_EQ(s.status, StateStatus::kValid);
      input.points.push_back({.p_WG = s.p_WG, .p_WA = s.p_WA, .tether_length = s.tether_length});
    }
  }
  input.dt = TimeAtLimits(input.points, limits);
  const Trajectory out = ShortcutTrajectory(input, checker, limits);
  for (const TrajectoryPoint& p : out.points) {
    EXPECT_GE(checker.UavClearance(p.p_WA), Options(world).uav_clearance) << p.p_WA.transpose();
  }
}

TEST(OptimizeTrajectory, SmoothsAZigZagAndKeepsTheEnds) {
  const maps::World world = PillarWorld();
  const FeasibilityOptions options = Options(world);
  const FeasibilityChecker checker(world, options);
  const DrivableField drivable = DrivableField::Build(world.ground, world.workspace, 0.05);
  const MotionLimits limits;
  const Trajectory input = ZigZag(checker, limits);
  const OptimizerOutcome outcome =
      OptimizeTrajectory(input, world, drivable, options, limits, OptimizerConfig{});
  ASSERT_TRUE(outcome.usable) << outcome.message;
  const Trajectory& out = outcome.trajectory;
  EXPECT_EQ(out.points.front().p_WA, input.points.front().p_WA);
  EXPECT_EQ(out.points.front().p_WG, input.points.front().p_WG);
  EXPECT_EQ(out.points.back().p_WA, input.points.back().p_WA);
  EXPECT_LT(TurningCost(UavPath(out)), 0.5 * TurningCost(UavPath(input)));
  EXPECT_LT(Duration(out), Duration(input));
  // Lengths within their bounds, times at least what the limits need.
  const std::vector<double> needed = TimeAtLimits(out.points, limits);
  for (std::size_t i = 0; i < out.points.size(); ++i) {
    const TrajectoryPoint& p = out.points[i];
    const double d = (p.p_WA - checker.Outlet(p.p_WG)).norm();
    EXPECT_GE(p.tether_length, options.min_slack_ratio * d - 1e-9);
    if (i > 0) {
      EXPECT_GE(out.dt[i - 1], needed[i - 1] - 1e-12);
    }
  }
}

TEST(OptimizeTrajectory, SolvesAgainWhereTheCheckFindsViolationsAtMostTwice) {
  const maps::World world = PillarWorld();
  const FeasibilityOptions options = Options(world);
  const FeasibilityChecker checker(world, options);
  const DrivableField drivable = DrivableField::Build(world.ground, world.workspace, 0.05);
  const MotionLimits limits;
  const Trajectory input = ZigZag(checker, limits);
  int calls = 0;
  const OptimizerOutcome once = OptimizeTrajectory(
      input, world, drivable, options, limits, OptimizerConfig{}, [&](const Trajectory&) {
        return ++calls == 1 ? std::vector<WaypointSpan>{{.first = 4.5, .last = 5.5}}
                            : std::vector<WaypointSpan>{};
      });
  EXPECT_EQ(calls, 2);
  EXPECT_NE(once.message.find("after 1 re-solve"), std::string::npos) << once.message;
  calls = 0;
  const OptimizerOutcome always = OptimizeTrajectory(
      input, world, drivable, options, limits, OptimizerConfig{}, [&](const Trajectory&) {
        ++calls;
        return std::vector<WaypointSpan>{{.first = 4.5, .last = 5.5}};
      });
  EXPECT_EQ(calls, 2);
  EXPECT_NE(always.message.find("after 2 re-solve"), std::string::npos) << always.message;
}

}  // namespace
}  // namespace marsupial::planner
