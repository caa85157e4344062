// Tests of StopAtCorners through the mission's own time law: held at its corners, a path's law
// keeps every channel on the straight motion between waypoints; without, it leaves it.
#include "corner_stops.hpp"

#include <algorithm>

#include <gtest/gtest.h>

#include "marsupial/mission/time_law.hpp"

namespace marsupial::planner {
namespace {

// Two straight motions of 3 steps each meeting at a corner (index 3): the UAV goes on along x
// at the same pace and starts to move in y and z, the UGV turns, the length pays out faster.
Trajectory Corner() {
  Trajectory t;
  for (int i = 0; i <= 6; ++i) {
    const double after = std::max(i - 3, 0);
    t.points.push_back({.p_WG = Eigen::Vector3d(0.1 * i, 0.1 * after, 0.0),
                        .p_WA = Eigen::Vector3d(0.5 * i, 0.5 * after, 2.0 + 0.25 * after),
                        .tether_length = 2.0 + 0.4 * std::min(i, 3) + 0.3 * after});
  }
  t.dt = {3.0, 3.0, 3.0, 4.0, 4.0, 4.0};
  return t;
}

Mission Timed(const Trajectory& t) {
  Mission m;
  double time = 0.0;
  for (std::size_t i = 0; i < t.points.size(); ++i) {
    if (i > 0) time += t.dt[i - 1];
    m.waypoints.push_back({.p_WG = t.points[i].p_WG,
                           .yaw_WG = 0.0,
                           .p_WA = t.points[i].p_WA,
                           .tether_length = t.points[i].tether_length,
                           .time_s = time});
  }
  return m;
}

// Largest distance over the law, sampled every 10 ms, between its state and the state at the
// same fraction of the straight motion between its segment's ends, the fraction read from the
// UAV's x progress (x moves on every segment).
double LargestDeparture(const Mission& m) {
  const TimeLaw law(m);
  double worst = 0.0;
  for (double t = 0.0; t <= *m.waypoints.back().time_s; t += 0.01) {
    const MissionState s = law.At(t);
    const Waypoint& a = m.waypoints[s.segment];
    const Waypoint& b = m.waypoints[s.segment + 1];
    const Eigen::Vector3d span = b.p_WA - a.p_WA;
    if (std::abs(span.x()) < 1e-12) continue;  // The stop.
    const double f = (s.p_WA.x() - a.p_WA.x()) / span.x();
    worst = std::max(
        {worst,
         (s.p_WA - (a.p_WA + f * span)).norm(),
         (s.p_WG - (a.p_WG + f * (b.p_WG - a.p_WG))).norm(),
         std::abs(s.tether_length - (a.tether_length + f * (b.tether_length - a.tether_length)))});
  }
  return worst;
}

TEST(StopAtCorners, TheLawKeepsToTheStraightMotionsBetweenStops) {
  const Trajectory path = Corner();
  EXPECT_GT(LargestDeparture(Timed(path)), 0.01);
  const Trajectory stopped = StopAtCorners(path, {3}, 0.05);
  ASSERT_EQ(stopped.points.size(), path.points.size() + 1);
  EXPECT_EQ(stopped.points[3].p_WA, stopped.points[4].p_WA);
  EXPECT_DOUBLE_EQ(stopped.dt[3], 0.05);
  EXPECT_LT(LargestDeparture(Timed(stopped)), 1e-9);
}

TEST(StopAtCorners, EndsAreNeverDoubled) {
  const Trajectory path = Corner();
  const Trajectory stopped = StopAtCorners(path, {0, 6}, 0.05);
  EXPECT_EQ(stopped.points.size(), path.points.size());
  EXPECT_EQ(stopped.dt, path.dt);
}

}  // namespace
}  // namespace marsupial::planner
