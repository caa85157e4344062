// FeasibilityChecker: the UGV body box against obstacles beside and above it (not under its
// floor), at its heading.
#include "marsupial/planner/feasibility.hpp"

#include <cmath>
#include <optional>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "marsupial/maps/occupancy_map.hpp"
#include "marsupial/maps/world.hpp"
#include "marsupial/planner/verify.hpp"

namespace marsupial::planner {
namespace {

// Flat floor at z in [-0.05, 0] (0.05 m voxels), a wall y in [0.9, 1.0] up to z = 1.5, and a
// ceiling slab z in [1.9, 1.95] over x < -1.
maps::World RoomCorner() {
  std::vector<Eigen::Vector3d> occupied;
  std::vector<Eigen::Vector3d> floor;
  std::vector<Eigen::Vector3d> obstacles;
  for (double x = -2.975; x < 3.0; x += 0.05) {
    for (double y = -2.975; y < 3.0; y += 0.05) {
      floor.emplace_back(x, y, -0.025);
      occupied.emplace_back(x, y, -0.025);
      if (y > 0.9 && y < 1.0) {
        for (double z = 0.025; z < 1.5; z += 0.05) obstacles.emplace_back(x, y, z);
      }
      if (x < -1.0) obstacles.emplace_back(x, y, 1.925);
    }
  }
  occupied.insert(occupied.end(), obstacles.begin(), obstacles.end());
  const Box workspace{Eigen::Vector3d(-3, -3, 0), Eigen::Vector3d(3, 3, 3)};
  return maps::MakeWorld(maps::OccupancyMap::FromVoxels(0.05, occupied),
                         maps::OccupancyMap::FromVoxels(0.05, obstacles),
                         maps::OccupancyMap::FromVoxels(0.05, floor),
                         workspace);
}

FeasibilityOptions Options(double yaw) {
  FeasibilityOptions o;
  o.margin = 0.0;
  o.ugv_yaw = yaw;
  return o;  // body 0.8 x 0.6 x (0.1 .. 1.1) m, clearance 0.3 m
}

TEST(FeasibilityChecker, UgvBodyKeepsItsClearanceUnderACeilingHighAboveIt) {
  const maps::World world = RoomCorner();
  const FeasibilityChecker checker(world, Options(0.0));
  // The ceiling's underside is 0.8 m above the body's top: not an obstacle to a 0.3 m clearance.
  const double clearance = checker.UgvClearance({-2.0, -1.5, 0.0});
  EXPECT_GE(clearance, 0.3);
  EXPECT_LE(clearance, 0.85);
}

TEST(FeasibilityChecker, UgvBodyBoxDependsOnTheHeading) {
  const maps::World world = RoomCorner();
  // The wall's face is 0.7 m from the pose point: 0.4 m from the long side (yaw 0), 0.3 m from
  // the short one (yaw pi/2).
  const Eigen::Vector3d p_WG(1.5, 0.2, 0.0);
  const FeasibilityChecker along(world, Options(0.0));
  EXPECT_GE(along.UgvClearance(p_WG, 0.35), 0.35);
  EXPECT_LE(along.UgvClearance(p_WG, 0.35), 0.45);
  const FeasibilityChecker across(world, Options(M_PI / 2));
  EXPECT_LT(across.UgvClearance(p_WG, 0.35), 0.35);
  // Closer, the long side breaks the clearance too and the state is refused.
  EXPECT_EQ(along.CheckState({1.5, 0.4}, {1.5, 0.0, 2.0}).status, StateStatus::kUgvTooClose);
}

// A floor z in [-0.05, 0] over a lower layer of its own slab z in [-0.15, -0.1] (0.1 m below
// the ground, left in the obstacles as the provided maps leave theirs), and, when `raised`, one
// block z in [0.15, 0.2] (0.2 m above the ground) whose face is 0.2 m from the front of a
// body at the origin.
maps::World FloorOverLowerLayer(bool raised) {
  std::vector<Eigen::Vector3d> floor;
  std::vector<Eigen::Vector3d> obstacles;
  for (double x = -1.975; x < 2.0; x += 0.05) {
    for (double y = -1.975; y < 2.0; y += 0.05) {
      floor.emplace_back(x, y, -0.025);
      obstacles.emplace_back(x, y, -0.125);
    }
  }
  if (raised) {
    for (double y = -0.075; y < 0.1; y += 0.05) obstacles.emplace_back(0.625, y, 0.175);
  }
  std::vector<Eigen::Vector3d> occupied = floor;
  occupied.insert(occupied.end(), obstacles.begin(), obstacles.end());
  const Box workspace{Eigen::Vector3d(-2, -2, 0), Eigen::Vector3d(2, 2, 3)};
  return maps::MakeWorld(maps::OccupancyMap::FromVoxels(0.05, occupied),
                         maps::OccupancyMap::FromVoxels(0.05, obstacles),
                         maps::OccupancyMap::FromVoxels(0.05, floor),
                         workspace);
}

// The planner's state check and the exact verification apply one rule: the body's clearance
// counts the voxels whose top is above the ground it stands on.
TEST(FeasibilityChecker, UgvBodyIgnoresTheLayersUnderItsFloorButNotWhatRisesAboveIt) {
  const Eigen::Vector3d p_WG(0.0, 0.0, 0.0);
  const Eigen::Vector3d p_WA(0.0, 0.0, 2.0);
  const std::vector<Waypoint> waypoint = {{p_WG, 0.0, p_WA, 1.0}};
  VerifyOptions verify;
  verify.uav_clearance = 0.0;
  verify.tether_clearance = 0.0;

  const maps::World below = FloorOverLowerLayer(false);
  ASSERT_EQ(below.ground.HeightAt(0.0, 0.0), std::optional<double>(0.0));
  const FeasibilityChecker on_floor(below, Options(0.0));
  // The lower layer is 0.2 m under the body's bottom: no obstacle to the UGV above it.
  EXPECT_GE(on_floor.UgvClearance(p_WG), 0.3);
  EXPECT_EQ(on_floor.CheckState(p_WG.head<2>(), p_WA).status, StateStatus::kValid);
  const VerifyReport clear = VerifyPath(waypoint, below.obstacles, verify, &below.field);
  EXPECT_TRUE(clear.ok());
  EXPECT_GE(clear.minimum.ugv, 0.3);

  const maps::World raised = FloorOverLowerLayer(true);
  const FeasibilityChecker beside(raised, Options(0.0));
  EXPECT_NEAR(beside.UgvClearance(p_WG, 0.3), 0.2, 1e-6);
  EXPECT_EQ(beside.CheckState(p_WG.head<2>(), p_WA).status, StateStatus::kUgvTooClose);
  const VerifyReport close = VerifyPath(waypoint, raised.obstacles, verify, &raised.field);
  ASSERT_EQ(close.violations.size(), 1u);
  EXPECT_EQ(close.violations[0].kind, ViolationKind::kUgvClearance);
  EXPECT_NEAR(close.minimum.ugv, 0.2, 1e-6);
}

// The length search steps along each catenary by its clearance excess; against points 1 cm apart
// it must never pass a tether that comes closer than half the sample spacing beyond the
// requirement, and never lengthen one that keeps the requirement with room to spare.
TEST(FeasibilityChecker, ShortestTetherAgreesWithADenseCheckOfItsCatenary) {
  const maps::World world = RoomCorner();
  const FeasibilityOptions options = Options(0.0);
  const FeasibilityChecker checker(world, options);
  const Eigen::Vector3d p_WO(0.0, -1.0, 1.25);
  const double required = options.tether_clearance;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> x(-2.8, 2.8);
  std::uniform_real_distribution<double> y(-2.8, 2.8);
  std::uniform_real_distribution<double> z(0.3, 2.9);
  int found = 0;
  int shortest = 0;
  for (int i = 0; i < 300; ++i) {
    const Eigen::Vector3d p_WA(x(rng), y(rng), z(rng));
    const auto dense = [&](double length) {
      const int count = static_cast<int>(std::ceil(length / 0.01)) + 1;
      return checker.TetherClearance(checker.TetherPoints(p_WO, p_WA, length, 0.0, count));
    };
    const double min_length =
        std::max(options.min_slack_ratio * (p_WA - p_WO).norm(), options.min_tether_length);
    const std::optional<double> length = checker.ShortestTether(p_WO, p_WA, 0.0);
    if (length) {
      ++found;
      EXPECT_GE(dense(*length), required - 0.5 * options.tether_sample_spacing) << p_WA.transpose();
    }
    if (dense(min_length) >= required + options.tether_sample_spacing) {
      ++shortest;
      ASSERT_TRUE(length.has_value()) << p_WA.transpose();
      EXPECT_EQ(*length, min_length);
    }
  }
  EXPECT_GT(found, 100);
  EXPECT_GT(shortest, 50);
  EXPECT_LT(shortest, found);  // some tethers had to be lengthened to clear the wall
}

}  // namespace
}  // namespace marsupial::planner
