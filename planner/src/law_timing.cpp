// LawTiming: per-segment stretching against the robot's limits.
#include "law_timing.hpp"

#include <algorithm>
#include <cmath>

namespace marsupial::planner {
namespace {

// A segment over its limit is stretched by its ratio and this much more, so that the rounds
// converge from above rather than creep up to 1.
constexpr double kStretchMargin = 1.01;
// Largest stretch of one segment in one round: the neighbours' slopes change with it.
constexpr double kMaxStretch = 2.0;

}  // namespace

double LimitRatio(const TimeLawPeaks& peaks, const RobotConfig& robot) {
  const double winch_accel = robot.winch.drum_radius * robot.winch.max_accel;
  return std::max({peaks.ugv_speed / robot.ugv.max_speed,
                   peaks.uav_speed / robot.uav.max_speed,
                   peaks.yaw_rate / robot.ugv.max_yaw_rate,
                   peaks.tether_rate / robot.winch.MaxPayoutRate(),
                   std::sqrt(peaks.ugv_accel / robot.ugv.max_accel),
                   std::sqrt(peaks.uav_accel / robot.uav.max_accel),
                   std::sqrt(peaks.tether_accel / winch_accel)});
}

double StretchToLimits(Mission* mission, const RobotConfig& robot, int max_rounds) {
  std::vector<Waypoint>& w = mission->waypoints;
  double worst = 0.0;
  for (int round = 0; round <= max_rounds; ++round) {
    const TimeLaw law(*mission);
    const std::vector<double>& knots = law.knot_times();
    // Each knot segment's stretch, applied to the waypoint segments it spans.
    std::vector<double> stretch(w.size(), 1.0);
    worst = 0.0;
    for (std::size_t k = 0; k + 1 < knots.size(); ++k) {
      const double ratio = LimitRatio(SegmentPeaks(law, k), robot);
      worst = std::max(worst, ratio);
      if (ratio > 1.0)
        stretch[law.knot_waypoint(k)] = std::min(kMaxStretch, kStretchMargin * ratio);
    }
    if (worst <= 1.0 || round == max_rounds) break;
    double shift = 0.0;
    double previous = *w.front().time_s;
    for (std::size_t i = 1; i < w.size(); ++i) {
      const double dt = *w[i].time_s - previous;
      previous = *w[i].time_s;
      shift += dt * (stretch[i - 1] - 1.0);
      *w[i].time_s += shift;
    }
  }
  return worst;
}

}  // namespace marsupial::planner
