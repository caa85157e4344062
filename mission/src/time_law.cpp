// TimeLaw: knots, monotone slopes and Hermite evaluation.
#include "marsupial/mission/time_law.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>
#include <string>

#include "field_check.hpp"

namespace marsupial {
namespace {

// Two waypoints at one time must agree to this [m, rad].
constexpr double kEqualStateTolerance = 1e-9;

double WrapToPi(double angle) { return std::remainder(angle, 2.0 * std::numbers::pi); }

bool SameState(const Waypoint& a, const Waypoint& b) {
  return (a.p_WG - b.p_WG).lpNorm<Eigen::Infinity>() <= kEqualStateTolerance &&
         std::abs(WrapToPi(a.yaw_WG - b.yaw_WG)) <= kEqualStateTolerance &&
         (a.p_WA - b.p_WA).lpNorm<Eigen::Infinity>() <= kEqualStateTolerance &&
         std::abs(a.tether_length - b.tether_length) <= kEqualStateTolerance;
}

void RequireTimes(const Mission& mission) {
  mission.Validate();
  if (!mission.HasTimes()) {
    throw InputError("time", "", "is missing: a time law needs a time at every waypoint");
  }
  const std::vector<Waypoint>& w = mission.waypoints;
  for (std::size_t k = 1; k < w.size(); ++k) {
    if (*w[k].time_s > *w[k - 1].time_s || SameState(w[k], w[k - 1])) continue;
    throw InputError("time.time" + std::to_string(k) + ".time",
                     detail::FormatNumber(*w[k].time_s),
                     "must be > the previous time " + detail::FormatNumber(*w[k - 1].time_s) +
                         " (equal times need equal waypoints)");
  }
}

// Fritsch-Butland interior slope from the secants on either side and the segment durations.
double InteriorSlope(double delta_before, double delta_after, double h_before, double h_after) {
  if (delta_before * delta_after <= 0.0) return 0.0;
  const double w1 = 2.0 * h_after + h_before;
  const double w2 = h_after + 2.0 * h_before;
  return (w1 + w2) / (w1 / delta_before + w2 / delta_after);
}

// PCHIP's one-sided three-point end slope, limited so that it keeps the end segment monotone.
double EndSlope(double delta_end, double delta_next, double h_end, double h_next) {
  const double m = ((2.0 * h_end + h_next) * delta_end - h_end * delta_next) / (h_end + h_next);
  if (m * delta_end <= 0.0) return 0.0;
  if (delta_end * delta_next <= 0.0 && std::abs(m) > 3.0 * std::abs(delta_end)) {
    return 3.0 * delta_end;
  }
  return m;
}

}  // namespace

TimeLaw::TimeLaw(const Mission& mission, TimeLawEnds ends) {
  RequireTimes(mission);

  // Knots: one per distinct time, the yaw unwrapped from waypoint 0's.
  double yaw = mission.waypoints.front().yaw_WG;
  for (std::size_t k = 0; k < mission.waypoints.size(); ++k) {
    const Waypoint& w = mission.waypoints[k];
    if (k > 0) yaw += WrapToPi(w.yaw_WG - mission.waypoints[k - 1].yaw_WG);
    Values y;
    y << w.p_WG, yaw, w.p_WA, w.tether_length;
    if (!t_.empty() && *w.time_s == t_.back()) {
      waypoint_.back() = k;
      continue;
    }
    t_.push_back(*w.time_s);
    waypoint_.push_back(k);
    y_.push_back(y);
  }

  // Slopes per channel.
  const std::size_t n = t_.size();
  m_.assign(n, Values::Zero());
  if (n < 2) return;
  std::vector<Values> delta(n - 1);
  std::vector<double> h(n - 1);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    h[k] = t_[k + 1] - t_[k];
    delta[k] = (y_[k + 1] - y_[k]) / h[k];
  }
  for (int c = 0; c < kChannels; ++c) {
    for (std::size_t k = 1; k + 1 < n; ++k) {
      m_[k][c] = InteriorSlope(delta[k - 1][c], delta[k][c], h[k - 1], h[k]);
    }
    if (ends == TimeLawEnds::kRest) continue;
    if (n == 2) {
      m_[0][c] = m_[1][c] = delta[0][c];
      continue;
    }
    m_[0][c] = EndSlope(delta[0][c], delta[1][c], h[0], h[1]);
    m_[n - 1][c] = EndSlope(delta[n - 2][c], delta[n - 3][c], h[n - 2], h[n - 3]);
  }
}

MissionState TimeLaw::At(double t_s) const {
  const std::size_t n = t_.size();
  if (n < 2) {
    MissionState state = StateOf(y_.front(), Values::Zero(), Values::Zero());
    state.segment = 0;
    return state;
  }
  const double t = std::clamp(t_s, t_.front(), t_.back());
  // The knot segment [t_k, t_k+1) holding t; the last one holds the end.
  const auto after = std::upper_bound(t_.begin(), t_.end(), t);
  const std::size_t k =
      std::min<std::size_t>(static_cast<std::size_t>(after - t_.begin()), n - 1) - 1;
  return OnSegment(k, t);
}

MissionState TimeLaw::OnSegment(std::size_t k, double t_s) const {
  assert(k + 1 < t_.size());
  // Cubic Hermite basis on s in [0, 1] and its first two derivatives in s.
  const double h = t_[k + 1] - t_[k];
  const double s = (t_s - t_[k]) / h;
  const double s2 = s * s;
  const double s3 = s2 * s;
  const Values& y0 = y_[k];
  const Values& y1 = y_[k + 1];
  const Values m0 = h * m_[k];
  const Values m1 = h * m_[k + 1];
  const Values y = (2 * s3 - 3 * s2 + 1) * y0 + (s3 - 2 * s2 + s) * m0 + (-2 * s3 + 3 * s2) * y1 +
                   (s3 - s2) * m1;
  const Values dy = ((6 * s2 - 6 * s) * y0 + (3 * s2 - 4 * s + 1) * m0 + (-6 * s2 + 6 * s) * y1 +
                     (3 * s2 - 2 * s) * m1) /
                    h;
  const Values ddy =
      ((12 * s - 6) * y0 + (6 * s - 4) * m0 + (-12 * s + 6) * y1 + (6 * s - 2) * m1) / (h * h);
  MissionState state = StateOf(y, dy, ddy);
  state.segment = waypoint_[k];
  return state;
}

MissionState TimeLaw::StateOf(const Values& y, const Values& dy, const Values& ddy) {
  MissionState state;
  state.p_WG = y.segment<3>(0);
  state.v_WG = dy.segment<3>(0);
  state.a_WG = ddy.segment<3>(0);
  state.yaw_WG = y[3];
  state.yaw_rate_WG = dy[3];
  state.yaw_accel_WG = ddy[3];
  state.p_WA = y.segment<3>(4);
  state.v_WA = dy.segment<3>(4);
  state.a_WA = ddy.segment<3>(4);
  state.tether_length = y[7];
  state.tether_rate = dy[7];
  state.tether_accel = ddy[7];
  return state;
}

TimeLawPeaks SegmentPeaks(const TimeLaw& law, std::size_t k, int samples) {
  const double t0 = law.knot_times()[k];
  const double t1 = law.knot_times()[k + 1];
  TimeLawPeaks peaks;
  for (int j = 0; j <= samples; ++j) {
    const MissionState s = law.OnSegment(k, t0 + (t1 - t0) * j / samples);
    peaks.ugv_speed = std::max(peaks.ugv_speed, s.v_WG.head<2>().norm());
    peaks.yaw_rate = std::max(peaks.yaw_rate, std::abs(s.yaw_rate_WG));
    peaks.uav_speed = std::max(peaks.uav_speed, s.v_WA.norm());
    peaks.tether_rate = std::max(peaks.tether_rate, std::abs(s.tether_rate));
    if (j != 0 && j != samples) continue;
    peaks.ugv_accel = std::max(peaks.ugv_accel, s.a_WG.head<2>().norm());
    peaks.yaw_accel = std::max(peaks.yaw_accel, std::abs(s.yaw_accel_WG));
    peaks.uav_accel = std::max(peaks.uav_accel, s.a_WA.norm());
    peaks.tether_accel = std::max(peaks.tether_accel, std::abs(s.tether_accel));
  }
  return peaks;
}

}  // namespace marsupial
