// Tests of StretchToLimits: seeded random timed missions, checked by finite differences of the
// stretched law against the limits.
#include "law_timing.hpp"

#include <algorithm>
#include <random>

#include <gtest/gtest.h>

namespace marsupial::planner {
namespace {

// Waypoints 0.5 m apart at most, timed as the planner times them: the slowest of the UGV and
// the UAV at cruise speed and the winch at its payout limit, never under 0.05 s.
Mission CruiseTimed(std::mt19937& rng, const RobotConfig& robot) {
  std::uniform_real_distribution<double> step(-0.35, 0.35);
  std::uniform_real_distribution<double> length_step(-0.3, 0.3);
  Mission mission;
  Eigen::Vector3d g(0, 0, 0);
  Eigen::Vector3d a(0.3, 0, 2);
  double length = 2.0;
  double t = 0.0;
  for (int k = 0; k < 30; ++k) {
    if (k > 0) {
      const Eigen::Vector3d g_next = g + Eigen::Vector3d(step(rng), step(rng), 0);
      const Eigen::Vector3d a_next = a + Eigen::Vector3d(step(rng), step(rng), step(rng));
      const double length_next = std::max(0.5, length + length_step(rng));
      t += std::max({(g_next - g).norm() / robot.ugv.cruise_speed,
                     (a_next - a).norm() / robot.uav.cruise_speed,
                     std::abs(length_next - length) / robot.winch.MaxPayoutRate(),
                     0.05});
      g = g_next;
      a = a_next;
      length = length_next;
    }
    mission.waypoints.push_back(
        {.p_WG = g, .yaw_WG = 0.0, .p_WA = a, .tether_length = length, .time_s = t});
  }
  return mission;
}

// The largest speeds and accelerations of the law by central differences every `h` [s],
// away from the knots (where the acceleration jumps).
TimeLawPeaks FiniteDifferencePeaks(const TimeLaw& law, double h) {
  TimeLawPeaks peaks;
  const std::vector<double>& knots = law.knot_times();
  for (std::size_t k = 0; k + 1 < knots.size(); ++k) {
    for (double t = knots[k] + h; t < knots[k + 1] - h; t += h) {
      const MissionState b = law.At(t - h);
      const MissionState c = law.At(t);
      const MissionState d = law.At(t + h);
      peaks.ugv_speed = std::max(peaks.ugv_speed, (d.p_WG - b.p_WG).head<2>().norm() / (2 * h));
      peaks.uav_speed = std::max(peaks.uav_speed, (d.p_WA - b.p_WA).norm() / (2 * h));
      peaks.tether_rate =
          std::max(peaks.tether_rate, std::abs(d.tether_length - b.tether_length) / (2 * h));
      peaks.ugv_accel =
          std::max(peaks.ugv_accel, (d.p_WG - 2 * c.p_WG + b.p_WG).head<2>().norm() / (h * h));
      peaks.uav_accel = std::max(peaks.uav_accel, (d.p_WA - 2 * c.p_WA + b.p_WA).norm() / (h * h));
      peaks.tether_accel =
          std::max(peaks.tether_accel,
                   std::abs(d.tether_length - 2 * c.tether_length + b.tether_length) / (h * h));
    }
  }
  return peaks;
}

RobotConfig TightRobot() {
  RobotConfig robot;
  robot.uav.max_speed = 0.17;
  robot.uav.max_accel = 0.05;
  robot.ugv.max_speed = 0.08;
  robot.ugv.max_accel = 0.03;
  robot.winch.max_accel = 0.5;
  return robot;
}

TEST(StretchToLimits, StretchedLawsKeepEveryLimitByFiniteDifferences) {
  const RobotConfig robot = TightRobot();
  std::mt19937 rng(42);
  for (int trial = 0; trial < 10; ++trial) {
    Mission mission = CruiseTimed(rng, robot);
    const Mission before = mission;
    EXPECT_GT(LimitRatio(FiniteDifferencePeaks(TimeLaw(mission), 0.01), robot), 1.0);
    EXPECT_LE(StretchToLimits(&mission, robot), 1.0) << "trial " << trial;
    EXPECT_LE(LimitRatio(FiniteDifferencePeaks(TimeLaw(mission), 0.01), robot), 1.0 + 1e-3);
    // Only times change, and none comes earlier relative to its predecessor.
    for (std::size_t i = 1; i < mission.waypoints.size(); ++i) {
      EXPECT_EQ(mission.waypoints[i].p_WA, before.waypoints[i].p_WA);
      EXPECT_GE(*mission.waypoints[i].time_s - *mission.waypoints[i - 1].time_s,
                *before.waypoints[i].time_s - *before.waypoints[i - 1].time_s);
    }
  }
}

TEST(StretchToLimits, AMissionWithinItsLimitsKeepsItsTimes) {
  std::mt19937 rng(5);
  Mission mission = CruiseTimed(rng, RobotConfig{});
  const Mission before = mission;
  RobotConfig roomy;
  roomy.uav.max_accel = 100.0;
  roomy.ugv.max_accel = 100.0;
  roomy.winch.max_accel = 1000.0;
  roomy.winch.max_rate = 1000.0;
  EXPECT_LE(StretchToLimits(&mission, roomy), 1.0);
  EXPECT_EQ(mission, before);
}

TEST(LimitRatio, SpeedsCountLinearlyAndAccelerationsBySquareRoot) {
  RobotConfig robot;
  robot.uav.max_speed = 1.0;
  robot.uav.max_accel = 1.0;
  EXPECT_DOUBLE_EQ(LimitRatio({.uav_speed = 0.5}, robot), 0.5);
  EXPECT_DOUBLE_EQ(LimitRatio({.uav_accel = 4.0}, robot), 2.0);
}

}  // namespace
}  // namespace marsupial::planner
