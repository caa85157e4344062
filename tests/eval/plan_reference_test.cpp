// Tests of PlanReference: the time law read at a run's times, and where the law starts.
#include "marsupial/eval/plan_reference.hpp"

#include <gtest/gtest.h>

namespace marsupial::eval {
namespace {

using Eigen::Vector3d;

std::vector<Waypoint> TwoWaypoints() {
  return {{.p_WG = Vector3d(0, 0, 0),
           .yaw_WG = 3.0,
           .p_WA = Vector3d(0, 0, 2),
           .tether_length = 1.0,
           .time_s = 0.0},
          {.p_WG = Vector3d(2, 0, 0),
           .yaw_WG = -3.0,
           .p_WA = Vector3d(0, 4, 2),
           .tether_length = 3.0,
           .time_s = 4.0}};
}

TEST(ReadLawClock, StartsAtLawStartElseAirborneElseZero) {
  Recording r;
  EXPECT_EQ(ReadLawClock(r).start_s, 0.0);
  r.events = {{.t = 0.0, .kind = sim::SimEvent::kStart},
              {.t = 3.5, .kind = sim::SimEvent::kAirborne}};
  EXPECT_EQ(ReadLawClock(r).start_s, 3.5);
  r.events.push_back({.t = 4.25, .kind = sim::SimEvent::kLawStart});
  EXPECT_EQ(ReadLawClock(r).start_s, 4.25);
}

TEST(ReadLawClock, StandsStillDuringAPause) {
  Recording r;
  r.events = {{.t = 2.0, .kind = sim::SimEvent::kLawStart},
              {.t = 5.0, .kind = sim::SimEvent::kLawPaused},
              {.t = 8.0, .kind = sim::SimEvent::kLawResumed},
              {.t = 10.0, .kind = sim::SimEvent::kLawPaused}};
  const LawClock clock = ReadLawClock(r);
  EXPECT_EQ(clock.Elapsed(1.0), 0.0);
  EXPECT_EQ(clock.Elapsed(4.0), 2.0);
  EXPECT_EQ(clock.Elapsed(6.0), 3.0);
  EXPECT_EQ(clock.Elapsed(9.0), 4.0);
  EXPECT_EQ(clock.Elapsed(20.0), 5.0);  // the last pause never ended
  EXPECT_FALSE(clock.Running(1.0));
  EXPECT_TRUE(clock.Running(4.0));
  EXPECT_FALSE(clock.Running(6.0));
  EXPECT_TRUE(clock.Running(8.0));
  EXPECT_FALSE(clock.Running(12.0));
}

TEST(PlanReference, ReadsTheLawAtRecordedTimesShiftedByItsStart) {
  const PlanReference law(TwoWaypoints(), LawClock{.start_s = 10.0});
  ASSERT_TRUE(law.timed());
  // A quarter of the way in time: the cubic from rest to rest, 3 s^2 - 2 s^3 at s = 1/4.
  const Waypoint mid = law.At(11.0);
  const double f = 3.0 / 16.0 - 2.0 / 64.0;
  EXPECT_NEAR(*mid.time_s, 1.0, 1e-12);
  EXPECT_NEAR(mid.p_WG.x(), 2.0 * f, 1e-12);
  EXPECT_NEAR(mid.p_WA.y(), 4.0 * f, 1e-12);
  EXPECT_NEAR(mid.tether_length, 1.0 + 2.0 * f, 1e-12);
  // The heading turns the shorter way, through pi.
  EXPECT_NEAR(mid.yaw_WG, 3.0 + f * (2.0 * M_PI - 6.0), 1e-12);
  EXPECT_EQ(law.At(5.0).p_WA, TwoWaypoints().front().p_WA);
  EXPECT_EQ(law.At(20.0).p_WA, TwoWaypoints().back().p_WA);
}

TEST(PlanReference, IsUntimedWhenAWaypointHasNoTime) {
  std::vector<Waypoint> w = TwoWaypoints();
  w[1].time_s.reset();
  EXPECT_FALSE(PlanReference(w, LawClock{}).timed());
}

TEST(PlannedCatenary, RestsOnTheGroundAtTheUgvsHeight) {
  const EvaluationSetup setup;
  const Waypoint w{.p_WG = Vector3d(0, 0, 0.5),
                   .yaw_WG = 0.0,
                   .p_WA = Vector3d(1, 0, 0.6),
                   .tether_length = 4.0};
  const catenary::Catenary c = PlannedCatenary(w, setup);
  EXPECT_EQ(c.status, catenary::CatenaryStatus::kTouchesGround);
  EXPECT_NEAR(c.p_WO.z(), 0.5 + setup.p_GO.z(), 1e-12);
  EXPECT_GT(c.lying_length, 0.0);
}

}  // namespace
}  // namespace marsupial::eval
