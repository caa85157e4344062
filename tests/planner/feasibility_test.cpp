// FeasibilityChecker: the UGV body box against obstacles beside and above it, at its heading.
#include "marsupial/planner/feasibility.hpp"

#include <vector>

#include <gtest/gtest.h>

#include "marsupial/maps/occupancy_map.hpp"
#include "marsupial/maps/world.hpp"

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
  const maps::Box workspace{Eigen::Vector3d(-3, -3, 0), Eigen::Vector3d(3, 3, 3)};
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

}  // namespace
}  // namespace marsupial::planner
