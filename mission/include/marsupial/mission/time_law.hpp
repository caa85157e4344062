// TimeLaw: the one interpolant of a timed mission, shared by planner, verify, simulator and
// evaluation.
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "marsupial/mission/mission.hpp"

namespace marsupial {

/// Every robot's state at one time of a timed mission, with its first two time derivatives.
struct MissionState {
  Eigen::Vector3d p_WG = Eigen::Vector3d::Zero();  ///< UGV pose point [m].
  Eigen::Vector3d v_WG = Eigen::Vector3d::Zero();  ///< [m/s].
  Eigen::Vector3d a_WG = Eigen::Vector3d::Zero();  ///< [m/s^2].
  /// UGV heading [rad], continuous in time: waypoint yaws unwrapped from waypoint 0's, so it
  /// may leave (-pi, pi].
  double yaw_WG = 0.0;
  double yaw_rate_WG = 0.0;                        ///< [rad/s].
  double yaw_accel_WG = 0.0;                       ///< [rad/s^2].
  Eigen::Vector3d p_WA = Eigen::Vector3d::Zero();  ///< UAV [m].
  Eigen::Vector3d v_WA = Eigen::Vector3d::Zero();  ///< [m/s].
  Eigen::Vector3d a_WA = Eigen::Vector3d::Zero();  ///< [m/s^2].
  double tether_length = 0.0;                      ///< [m].
  double tether_rate = 0.0;                        ///< [m/s].
  double tether_accel = 0.0;                       ///< [m/s^2].
  std::size_t segment = 0;  ///< Index i of the waypoint pair (i, i+1) holding t.
};

/// The velocity a time law has at its first and last waypoint.
enum class TimeLawEnds {
  kRest,            ///< Zero: the robots start and end at rest (the default).
  kShapePreserving  ///< PCHIP's one-sided three-point slopes (linear data stays linear).
};

/// C^1 piecewise-cubic Hermite interpolant without overshoot through a timed mission's
/// waypoints, per coordinate (UGV point, unwrapped UGV yaw, UAV point, tether length): interior
/// slopes are Fritsch-Butland's weighted harmonic mean of the neighbouring secants (as MATLAB's
/// pchip), zero where the data turn, so each coordinate stays between its values at the two
/// ends of every segment (Fritsch & Carlson 1980, monotone piecewise cubic interpolation).
class TimeLaw {
 public:
  /// Throws InputError unless the mission validates, every waypoint has a time and the times
  /// strictly increase; two waypoints may share a time only when their states are equal.
  explicit TimeLaw(const Mission& mission, TimeLawEnds ends = TimeLawEnds::kRest);

  /// The state at `t_s`, clamped to [start_s(), end_s()] (outside it, the state at the nearer
  /// end, its derivatives included).
  MissionState At(double t_s) const;

  /// The state on the cubic of knot segment k, [knot_times()[k], knot_times()[k + 1]], at
  /// `t_s` in that interval (its ends give the one-sided limits of the accelerations).
  /// Precondition: k + 1 < knot_times().size().
  MissionState OnSegment(std::size_t k, double t_s) const;

  double start_s() const { return t_.front(); }
  double end_s() const { return t_.back(); }
  /// Distinct knot times [s], increasing; knot k is waypoint knot_waypoint(k).
  const std::vector<double>& knot_times() const { return t_; }
  std::size_t knot_waypoint(std::size_t k) const { return waypoint_[k]; }

 private:
  static constexpr int kChannels = 8;  // p_WG (3), yaw_WG, p_WA (3), tether_length.
  using Values = Eigen::Matrix<double, kChannels, 1>;
  static MissionState StateOf(const Values& y, const Values& dy, const Values& ddy);

  std::vector<double> t_;
  std::vector<std::size_t> waypoint_;
  std::vector<Values> y_;  // Values at the knots.
  std::vector<Values> m_;  // Slopes at the knots [unit/s].
};

/// The largest rates of a time law over one knot segment: norms of the horizontal UGV and the
/// 3D UAV velocity and acceleration, and magnitudes of the yaw's and the tether length's.
struct TimeLawPeaks {
  double ugv_speed = 0.0;     ///< [m/s].
  double ugv_accel = 0.0;     ///< [m/s^2].
  double yaw_rate = 0.0;      ///< [rad/s].
  double yaw_accel = 0.0;     ///< [rad/s^2].
  double uav_speed = 0.0;     ///< [m/s].
  double uav_accel = 0.0;     ///< [m/s^2].
  double tether_rate = 0.0;   ///< [m/s].
  double tether_accel = 0.0;  ///< [m/s^2].
};

/// The peaks over knot segment k: accelerations exactly (linear in time on a cubic, so largest
/// at an end), velocities from `samples` + 1 evenly spaced points (velocities are quadratic in
/// time; 32 samples miss a peak by less than 0.1 %). Precondition: k + 1 < knot_times().size().
TimeLawPeaks SegmentPeaks(const TimeLaw& law, std::size_t k, int samples = 32);

}  // namespace marsupial
