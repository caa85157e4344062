// VerifyPath: violations found and placed, and the field-assisted search giving the same report.
#include "marsupial/planner/verify.hpp"

#include <vector>

#include <gtest/gtest.h>

#include "marsupial/maps/distance_field.hpp"
#include "marsupial/maps/occupancy_map.hpp"
#include "marsupial/mission/input_error.hpp"

namespace marsupial::planner {
namespace {

// A wall x in [1, 1.2], z in [0, 2] and a beam at z = 2.5 over x in [-2, 0].
maps::OccupancyMap WallAndBeam() {
  std::vector<Eigen::Vector3d> voxels;
  for (double y = -1.975; y < 2.0; y += 0.05) {
    for (double x = 1.025; x < 1.2; x += 0.05)
      for (double z = 0.025; z < 2.0; z += 0.05) voxels.emplace_back(x, y, z);
    for (double x = -1.975; x < 0.0; x += 0.05) voxels.emplace_back(x, y, 2.525);
  }
  return maps::OccupancyMap::FromVoxels(0.05, voxels);
}

std::vector<Waypoint> Path() {
  return {{Eigen::Vector3d(-1.5, 0, 0), 0.0, Eigen::Vector3d(-1.5, 0, 1.6), 0.5},
          {Eigen::Vector3d(-0.5, 0, 0), 0.0, Eigen::Vector3d(-0.2, 0.5, 1.8), 0.9},
          {Eigen::Vector3d(0.2, 0, 0), 0.0, Eigen::Vector3d(0.45, 0.0, 1.5), 0.6}};
}

TEST(VerifyPath, FindsTheUgvAndUavTooCloseToTheWall) {
  const maps::OccupancyMap map = WallAndBeam();
  const VerifyReport report = VerifyPath(Path(), map, VerifyOptions{});
  // At the end the UGV's front is at x = 0.6, 0.4 m from the wall's face, and the UAV 0.55 m
  // from it; the beam stays farther from both.
  EXPECT_NEAR(report.minimum.ugv, 0.4, 1e-9);
  EXPECT_NEAR(report.minimum.uav, 0.55, 1e-9);
  EXPECT_TRUE(report.ok()) << report.violations.front().reason;

  std::vector<Waypoint> closer = Path();
  closer.back().p_WG.x() = 0.4;  // front at 0.8: 0.2 m from the wall
  const VerifyReport bad = VerifyPath(closer, map, VerifyOptions{});
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.violations.back().kind, ViolationKind::kUgvClearance);
  EXPECT_NEAR(bad.violations.back().worst_value, 0.2, 1e-9);
  EXPECT_NEAR(bad.violations.back().last_waypoint, 2.0, 1e-9);
}

TEST(VerifyPath, APayOutOnlySegmentIsCheckedBetweenItsEnds) {
  // A bar across the vertical plane of a 4 m span, 0.7 m under the outlet's height: the tether
  // hangs above it at 4.1 m and below it at 4.8 m, so it sweeps through it in between.
  std::vector<Eigen::Vector3d> bar;
  for (double x = 1.925; x < 2.1; x += 0.05)
    for (double y = -0.975; y < 1.0; y += 0.05) bar.emplace_back(x, y, 0.525);
  const maps::OccupancyMap map = maps::OccupancyMap::FromVoxels(0.05, bar);
  const Waypoint short_end{Eigen::Vector3d::Zero(), 0.0, Eigen::Vector3d(4, 0, 1.25), 4.1};
  Waypoint long_end = short_end;
  long_end.tether_length = 4.8;
  const VerifyReport ends = VerifyPath({short_end, short_end, long_end, long_end}, map, {});
  ASSERT_TRUE(VerifyPath({short_end}, map, {}).ok());
  ASSERT_TRUE(VerifyPath({long_end}, map, {}).ok());
  ASSERT_FALSE(ends.ok());
  EXPECT_EQ(ends.violations.front().kind, ViolationKind::kTetherClearance);
  EXPECT_GT(ends.violations.front().first_waypoint, 1.0);
  EXPECT_LT(ends.violations.front().last_waypoint, 2.0);
  // At most 0.05 m of length between states: 14 steps over the 0.7 m.
  EXPECT_GE(ends.states_checked, 1 + 1 + 14 + 1);
}

TEST(VerifyPath, TimedWaypointsAreCheckedAlongTheirTimeLaw) {
  const maps::OccupancyMap map = WallAndBeam();
  std::vector<Waypoint> timed = Path();
  for (std::size_t i = 0; i < timed.size(); ++i) timed[i].time_s = 4.0 * static_cast<double>(i);
  const VerifyReport plain = VerifyPath(Path(), map, VerifyOptions{});
  const VerifyReport law = VerifyPath(timed, map, VerifyOptions{});
  // The law keeps each coordinate between its segment's ends, so here it stays within a
  // centimetre of the straight segments' clearances; it is sampled more densely.
  EXPECT_NEAR(law.minimum.uav, plain.minimum.uav, 0.01);
  EXPECT_NEAR(law.minimum.ugv, plain.minimum.ugv, 0.01);
  EXPECT_NEAR(law.minimum.tether, plain.minimum.tether, 0.01);
  EXPECT_GT(law.states_checked, plain.states_checked);
  // Times that do not make a law are refused.
  timed[1].time_s = 0.0;
  EXPECT_THROW(VerifyPath(timed, map, VerifyOptions{}), InputError);
}

TEST(VerifyPath, TheDistanceFieldOnlySavesTime) {
  const maps::OccupancyMap map = WallAndBeam();
  const maps::DistanceField field =
      maps::DistanceField::Build(map, {Eigen::Vector3d(-3, -3, -0.5), Eigen::Vector3d(3, 3, 3.5)});
  for (const double end_x : {0.2, 0.4, 0.55}) {
    std::vector<Waypoint> path = Path();
    path.back().p_WG.x() = end_x;
    path.back().p_WA.x() = end_x + 0.3;
    const VerifyReport plain = VerifyPath(path, map, VerifyOptions{});
    const VerifyReport fast = VerifyPath(path, map, VerifyOptions{}, &field);
    EXPECT_DOUBLE_EQ(fast.minimum.uav, plain.minimum.uav);
    EXPECT_DOUBLE_EQ(fast.minimum.ugv, plain.minimum.ugv);
    EXPECT_DOUBLE_EQ(fast.minimum.tether, plain.minimum.tether);
    ASSERT_EQ(fast.violations.size(), plain.violations.size());
    for (std::size_t i = 0; i < plain.violations.size(); ++i) {
      EXPECT_EQ(fast.violations[i].reason, plain.violations[i].reason);
    }
  }
}

}  // namespace
}  // namespace marsupial::planner
