// Tests of RepairLengths against a stand-in exact check: the rule length >= 1.1 x the UAV's
// distance from the origin, checked at the waypoints and at the midpoints between them.
#include "length_repair.hpp"

#include <gtest/gtest.h>

namespace marsupial::planner {
namespace {

constexpr double kRatio = 1.1;

Violation Of(ViolationKind kind, double position = 0.0, double worst_value = 0.0) {
  Violation v;
  v.kind = kind;
  v.first_waypoint = position;
  v.last_waypoint = position;
  v.worst_value = worst_value;
  return v;
}

// Violations of the stand-in rule, one per offending waypoint or midpoint, as VerifyPath
// reports runs: positions in waypoint indices, worst_value the length less the rule [m].
VerifyReport RatioCheck(const Trajectory& t) {
  VerifyReport report;
  const auto add = [&](double position, const Eigen::Vector3d& p_WA, double length) {
    const double excess = length - kRatio * p_WA.norm();
    if (excess >= 0.0) return;
    report.violations.push_back(Of(ViolationKind::kTetherTooShort, position, excess));
  };
  for (std::size_t i = 0; i < t.points.size(); ++i) {
    add(static_cast<double>(i), t.points[i].p_WA, t.points[i].tether_length);
    if (i + 1 == t.points.size()) break;
    // The midpoint of a turn is farther out than the straight line between the ends.
    const Eigen::Vector3d mid = 0.5 * (t.points[i].p_WA + t.points[i + 1].p_WA) * 1.05;
    add(i + 0.5, mid, 0.5 * (t.points[i].tether_length + t.points[i + 1].tether_length));
  }
  return report;
}

Trajectory AtTheRule() {
  Trajectory t;
  for (int i = 0; i < 5; ++i) {
    const Eigen::Vector3d p_WA(2.0 + i, 0.0, 1.0);
    t.points.push_back({.p_WA = p_WA, .tether_length = kRatio * p_WA.norm()});
  }
  t.dt.assign(4, 1.0);
  return t;
}

TEST(RepairLengths, RaisesEveryTouchedWaypointUntilTheCheckPasses) {
  const Trajectory t = AtTheRule();
  const VerifyReport before = RatioCheck(t);
  ASSERT_EQ(before.violations.size(), 4u);  // The four midpoints.
  const auto repaired = RepairLengths(t, before, RatioCheck, {.max_length = 20.0});
  ASSERT_TRUE(repaired.has_value());
  EXPECT_TRUE(repaired->report.ok());
  EXPECT_TRUE(RatioCheck(repaired->trajectory).ok());
  for (std::size_t i = 0; i < t.points.size(); ++i) {
    const double grown = repaired->trajectory.points[i].tether_length - t.points[i].tether_length;
    EXPECT_GT(grown, 0.0) << i;
    // The shortfalls of the two runs beside it (at most 0.35 m each) and their 1 cm margins.
    EXPECT_LT(grown, 0.72) << i;
    EXPECT_EQ(repaired->trajectory.points[i].p_WA, t.points[i].p_WA);
  }
}

TEST(RepairLengths, LeavesAPathThatPassesAlone) {
  Trajectory t = AtTheRule();
  for (TrajectoryPoint& p : t.points) p.tether_length *= 1.2;
  const VerifyReport report = RatioCheck(t);
  ASSERT_TRUE(report.ok());
  const auto repaired = RepairLengths(t, report, RatioCheck, {.max_length = 20.0});
  ASSERT_TRUE(repaired.has_value());
  for (std::size_t i = 0; i < t.points.size(); ++i) {
    EXPECT_EQ(repaired->trajectory.points[i].tether_length, t.points[i].tether_length);
  }
}

TEST(RepairLengths, GivesUpOnOtherViolationsAndBeyondTheLongestTether) {
  const Trajectory t = AtTheRule();
  VerifyReport clearance = RatioCheck(t);
  clearance.violations.push_back(Of(ViolationKind::kTetherClearance));
  EXPECT_FALSE(RepairLengths(t, clearance, RatioCheck, {.max_length = 20.0}).has_value());
  EXPECT_FALSE(RepairLengths(t, RatioCheck(t), RatioCheck, {.max_length = 6.6}).has_value());
}

TEST(RepairLengths, GivesUpWhenTheRoundsDoNotSuffice) {
  const Trajectory t = AtTheRule();
  const auto never = [](const Trajectory& any) {
    VerifyReport r = RatioCheck(any);
    r.violations.push_back(Of(ViolationKind::kTetherLoad, 0.0, -1.0));
    return r;
  };
  EXPECT_FALSE(RepairLengths(t, never(t), never, {.max_length = 20.0}).has_value());
}

}  // namespace
}  // namespace marsupial::planner
