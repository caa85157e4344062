// Tests of TimeLaw against closed forms, finite differences and seeded monotone sweeps.
#include "marsupial/mission/time_law.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "marsupial/mission/input_error.hpp"

namespace marsupial {
namespace {

Waypoint At(
    double t, const Eigen::Vector3d& p_WG, double yaw, const Eigen::Vector3d& p_WA, double length) {
  return {.p_WG = p_WG, .yaw_WG = yaw, .p_WA = p_WA, .tether_length = length, .time_s = t};
}

// Every coordinate linear in time: p(t) = p0 + v t, at uneven times.
Mission LinearMission(const std::vector<double>& times) {
  Mission mission;
  for (const double t : times) {
    mission.waypoints.push_back(At(t,
                                   Eigen::Vector3d(1, 2, 0) + t * Eigen::Vector3d(0.3, -0.2, 0),
                                   0.5 + 0.1 * t,
                                   Eigen::Vector3d(0, 1, 3) + t * Eigen::Vector3d(-0.5, 0.4, 0.1),
                                   4.0 + 0.05 * t));
  }
  return mission;
}

std::string ErrorOf(const Mission& mission) {
  try {
    TimeLaw law(mission);
  } catch (const InputError& error) {
    return error.what();
  }
  return "(no error)";
}

// All eight interpolated coordinates and their first and second derivatives.
Eigen::Matrix<double, 8, 3> Coordinates(const MissionState& s) {
  Eigen::Matrix<double, 8, 3> out;
  out.col(0) << s.p_WG, s.yaw_WG, s.p_WA, s.tether_length;
  out.col(1) << s.v_WG, s.yaw_rate_WG, s.v_WA, s.tether_rate;
  out.col(2) << s.a_WG, s.yaw_accel_WG, s.a_WA, s.tether_accel;
  return out;
}

TEST(TimeLaw, ShapePreservingEndsReproduceLinearDataExactly) {
  const Mission mission = LinearMission({0.0, 0.7, 2.0, 2.5, 6.0});
  const TimeLaw law(mission, TimeLawEnds::kShapePreserving);
  for (double t = 0.0; t <= 6.0; t += 0.05) {
    const MissionState s = law.At(t);
    EXPECT_NEAR(s.p_WG.x(), 1 + 0.3 * t, 1e-12);
    EXPECT_NEAR(s.p_WA.y(), 1 + 0.4 * t, 1e-12);
    EXPECT_NEAR(s.p_WA.z(), 3 + 0.1 * t, 1e-12);
    EXPECT_NEAR(s.yaw_WG, 0.5 + 0.1 * t, 1e-12);
    EXPECT_NEAR(s.tether_length, 4 + 0.05 * t, 1e-12);
    EXPECT_NEAR(s.v_WA.x(), -0.5, 1e-12);
    EXPECT_NEAR(s.v_WG.y(), -0.2, 1e-12);
    EXPECT_NEAR(s.tether_rate, 0.05, 1e-12);
    EXPECT_NEAR(s.a_WA.norm(), 0.0, 1e-10);
  }
}

TEST(TimeLaw, RestEndsKeepLinearDataLinearAwayFromTheEnds) {
  const Mission mission = LinearMission({0.0, 1.0, 2.5, 3.0, 4.2, 5.0});
  const TimeLaw law(mission);
  EXPECT_EQ(law.At(0.0).v_WA, Eigen::Vector3d::Zero());
  EXPECT_EQ(law.At(5.0).v_WA, Eigen::Vector3d::Zero());
  EXPECT_EQ(law.At(5.0).tether_rate, 0.0);
  for (double t = 1.0; t <= 4.2; t += 0.05) {
    EXPECT_NEAR(law.At(t).p_WA.x(), -0.5 * t, 1e-12);
    EXPECT_NEAR(law.At(t).v_WA.x(), -0.5, 1e-12);
  }
}

TEST(TimeLaw, TwoRestingWaypointsFollowTheSmoothstep) {
  Mission mission;
  mission.waypoints.push_back(At(1.0, {0, 0, 0}, 0.0, {0, 0, 2}, 3.0));
  mission.waypoints.push_back(At(3.0, {2, 0, 0}, 1.0, {0, 4, 2}, 5.0));
  const TimeLaw law(mission);
  for (double t = 1.0; t <= 3.0; t += 0.1) {
    const double s = (t - 1.0) / 2.0;
    const MissionState state = law.At(t);
    EXPECT_NEAR(state.p_WA.y(), 4.0 * (3 * s * s - 2 * s * s * s), 1e-12);
    EXPECT_NEAR(state.v_WA.y(), 4.0 * (6 * s - 6 * s * s) / 2.0, 1e-12);
    EXPECT_NEAR(state.a_WA.y(), 4.0 * (6 - 12 * s) / 4.0, 1e-12);
    EXPECT_NEAR(state.tether_length, 3.0 + 2.0 * (3 * s * s - 2 * s * s * s), 1e-12);
    EXPECT_EQ(state.segment, 0u);
  }
}

TEST(SegmentPeaks, SmoothstepPeaksAreOneAndAHalfMeanSpeedAndSixDOverTSquared) {
  // 3-4-5 displacement of the UAV over 2 s: speed peaks at 1.5 x 5 / 2 m/s mid-way and the
  // acceleration at 6 x 5 / 2^2 m/s^2 at the ends.
  Mission mission;
  mission.waypoints.push_back(At(0.0, {0, 0, 0}, 0.0, {0, 0, 2}, 3.0));
  mission.waypoints.push_back(At(2.0, {1, 0, 0}, 0.4, {3, 4, 2}, 4.0));
  const TimeLawPeaks peaks = SegmentPeaks(TimeLaw(mission), 0);
  EXPECT_NEAR(peaks.uav_speed, 3.75, 1e-12);
  EXPECT_NEAR(peaks.uav_accel, 7.5, 1e-12);
  EXPECT_NEAR(peaks.ugv_speed, 0.75, 1e-12);
  EXPECT_NEAR(peaks.yaw_rate, 0.3, 1e-12);
  EXPECT_NEAR(peaks.yaw_accel, 0.6, 1e-12);
  EXPECT_NEAR(peaks.tether_rate, 0.75, 1e-12);
  EXPECT_NEAR(peaks.tether_accel, 1.5, 1e-12);
}

TEST(TimeLaw, InteriorSlopeIsTheWeightedHarmonicMeanOfTheSecants) {
  // Secants 1 and 2 m/s over 1 s and 2 s: weights 2*2+1 = 5 and 2+2*1 = 4, slope 9/(5/1+4/2).
  Mission mission;
  mission.waypoints.push_back(At(0.0, {0, 0, 0}, 0.0, {0, 0, 1}, 2.0));
  mission.waypoints.push_back(At(1.0, {0, 0, 0}, 0.0, {1, 0, 1}, 2.0));
  mission.waypoints.push_back(At(3.0, {0, 0, 0}, 0.0, {5, 0, 1}, 2.0));
  const TimeLaw law(mission);
  EXPECT_NEAR(law.At(1.0).v_WA.x(), 9.0 / 7.0, 1e-12);
  // Where the data turn the slope is zero.
  mission.waypoints[2].p_WA.x() = 0.5;
  EXPECT_EQ(TimeLaw(mission).At(1.0).v_WA.x(), 0.0);
}

TEST(TimeLaw, SeededMonotoneDataNeverOvershoot) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> step(0.0, 2.0);
  std::uniform_real_distribution<double> duration(0.05, 3.0);
  for (int trial = 0; trial < 50; ++trial) {
    // Increasing x, decreasing y, and a z that rises then falls.
    Mission mission;
    double t = 0.0;
    Eigen::Vector3d p(0, 0, 0);
    for (int k = 0; k < 12; ++k) {
      mission.waypoints.push_back(At(t, p, 0.0, p, 1.0 + p.x()));
      t += duration(rng);
      p += Eigen::Vector3d(step(rng), -step(rng), k < 6 ? step(rng) : -step(rng));
    }
    for (const TimeLawEnds ends : {TimeLawEnds::kRest, TimeLawEnds::kShapePreserving}) {
      const TimeLaw law(mission, ends);
      for (std::size_t k = 0; k + 1 < mission.waypoints.size(); ++k) {
        const Waypoint& a = mission.waypoints[k];
        const Waypoint& b = mission.waypoints[k + 1];
        for (int j = 0; j <= 40; ++j) {
          const double tj = *a.time_s + (*b.time_s - *a.time_s) * j / 40.0;
          const MissionState s = law.At(tj);
          for (int axis = 0; axis < 3; ++axis) {
            const double low = std::min(a.p_WA[axis], b.p_WA[axis]);
            const double high = std::max(a.p_WA[axis], b.p_WA[axis]);
            EXPECT_GE(s.p_WA[axis], low - 1e-12) << "trial " << trial << " segment " << k;
            EXPECT_LE(s.p_WA[axis], high + 1e-12) << "trial " << trial << " segment " << k;
            EXPECT_GE(s.v_WA[axis] * (b.p_WA[axis] - a.p_WA[axis]), -1e-12);
          }
          EXPECT_GE(s.tether_length, a.tether_length - 1e-12);
          EXPECT_LE(s.tether_length, b.tether_length + 1e-12);
        }
      }
    }
  }
}

TEST(TimeLaw, ContinuousWithContinuousVelocityAtTheKnots) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coordinate(-3.0, 3.0);
  Mission mission;
  double t = 0.0;
  for (int k = 0; k < 8; ++k) {
    mission.waypoints.push_back(At(t,
                                   {coordinate(rng), coordinate(rng), 0},
                                   coordinate(rng),
                                   {coordinate(rng), coordinate(rng), 3 + coordinate(rng)},
                                   5 + coordinate(rng)));
    t += 0.5 + std::abs(coordinate(rng));
  }
  const TimeLaw law(mission);
  constexpr double kH = 1e-6;
  for (std::size_t k = 1; k + 1 < mission.waypoints.size(); ++k) {
    const double tk = *mission.waypoints[k].time_s;
    const Eigen::Matrix<double, 8, 3> left = Coordinates(law.At(tk - kH));
    const Eigen::Matrix<double, 8, 3> right = Coordinates(law.At(tk + kH));
    const Eigen::Matrix<double, 8, 3> at = Coordinates(law.At(tk));
    for (int c = 0; c < 8; ++c) {
      EXPECT_NEAR(left(c, 0), right(c, 0), 1e-5) << "knot " << k << " coordinate " << c;
      EXPECT_NEAR(left(c, 1), right(c, 1), 1e-4) << "knot " << k << " coordinate " << c;
      // The velocity is the derivative of the position.
      EXPECT_NEAR((right(c, 0) - left(c, 0)) / (2 * kH), at(c, 1), 1e-4);
    }
  }
  // Inside a segment the acceleration is the derivative of the velocity.
  const double tm = 0.5 * (*mission.waypoints[2].time_s + *mission.waypoints[3].time_s);
  const Eigen::Matrix<double, 8, 3> left = Coordinates(law.At(tm - kH));
  const Eigen::Matrix<double, 8, 3> right = Coordinates(law.At(tm + kH));
  const Eigen::Matrix<double, 8, 3> at = Coordinates(law.At(tm));
  for (int c = 0; c < 8; ++c) EXPECT_NEAR((right(c, 1) - left(c, 1)) / (2 * kH), at(c, 2), 1e-4);
}

TEST(TimeLaw, PassesThroughEveryWaypointAndClampsOutsideItsTimes) {
  const Mission mission = LinearMission({2.0, 3.0, 5.0});
  const TimeLaw law(mission);
  EXPECT_EQ(law.start_s(), 2.0);
  EXPECT_EQ(law.end_s(), 5.0);
  for (std::size_t k = 0; k < 3; ++k) {
    const MissionState s = law.At(*mission.waypoints[k].time_s);
    EXPECT_NEAR((s.p_WA - mission.waypoints[k].p_WA).norm(), 0.0, 1e-12);
    EXPECT_NEAR(s.tether_length, mission.waypoints[k].tether_length, 1e-12);
  }
  EXPECT_EQ(Coordinates(law.At(-10.0)), Coordinates(law.At(2.0)));
  EXPECT_EQ(Coordinates(law.At(99.0)), Coordinates(law.At(5.0)));
  EXPECT_EQ(law.At(-10.0).segment, 0u);
  EXPECT_EQ(law.At(99.0).segment, 1u);
  EXPECT_EQ(law.At(2.99).segment, 0u);
  EXPECT_EQ(law.At(3.0).segment, 1u);
}

TEST(TimeLaw, YawIsUnwrappedBeforeInterpolating) {
  // From 3 rad to -3 rad is 0.28 rad through pi, not 6 rad through 0.
  Mission mission;
  mission.waypoints.push_back(At(0.0, {0, 0, 0}, 3.0, {0, 0, 2}, 3.0));
  mission.waypoints.push_back(At(1.0, {0, 0, 0}, -3.0, {0, 0, 2}, 3.0));
  const TimeLaw law(mission);
  const double unwrapped_end = 2.0 * std::numbers::pi - 3.0;
  EXPECT_NEAR(law.At(1.0).yaw_WG, unwrapped_end, 1e-12);
  EXPECT_NEAR(law.At(0.5).yaw_WG, std::numbers::pi, 1e-12);
  for (double t = 0.0; t <= 1.0; t += 0.05) {
    EXPECT_GE(law.At(t).yaw_WG, 3.0 - 1e-12);
    EXPECT_LE(law.At(t).yaw_WG, unwrapped_end + 1e-12);
  }
}

TEST(TimeLaw, EqualTimesNeedEqualStates) {
  Mission mission = LinearMission({0.0, 1.0, 2.0});
  mission.waypoints.insert(mission.waypoints.begin() + 2, mission.waypoints[1]);
  const TimeLaw law(mission);
  EXPECT_EQ(law.knot_times().size(), 3u);
  // Waypoints 1 and 2 coincide: the pair holding t = 1.5 is (2, 3).
  EXPECT_EQ(law.At(0.5).segment, 0u);
  EXPECT_EQ(law.At(1.5).segment, 2u);
  mission.waypoints[2].p_WA.x() += 0.1;
  EXPECT_EQ(ErrorOf(mission),
            "time.time2.time = 1: must be > the previous time 1 (equal times need equal "
            "waypoints)");
}

TEST(TimeLaw, RefusesMissionsWithoutTimes) {
  Mission mission = LinearMission({0.0, 1.0});
  for (Waypoint& w : mission.waypoints) w.time_s.reset();
  EXPECT_EQ(ErrorOf(mission), "time: is missing: a time law needs a time at every waypoint");
  mission = LinearMission({0.0, 1.0});
  mission.waypoints[1].time_s = 0.5;
  mission.waypoints[0].time_s = 1.0;
  EXPECT_EQ(ErrorOf(mission), "time.time1.time = 0.5: must be >= the previous time 1");
}

TEST(TimeLaw, OneWaypointIsAConstantLaw) {
  const Mission mission = LinearMission({4.0});
  const TimeLaw law(mission);
  EXPECT_EQ(law.start_s(), 4.0);
  EXPECT_EQ(law.end_s(), 4.0);
  EXPECT_NEAR(law.At(7.0).p_WA.x(), -2.0, 1e-12);
  EXPECT_EQ(law.At(7.0).v_WA, Eigen::Vector3d::Zero());
}

}  // namespace
}  // namespace marsupial
