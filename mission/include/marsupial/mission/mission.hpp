// Mission: the waypoints a marsupial system follows, the one currency of planner, simulator and
// evaluator.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

namespace marsupial {

/// One waypoint: where the UGV and the UAV go and how much tether is out.
struct Waypoint {
  Eigen::Vector3d p_WG = Eigen::Vector3d::Zero();  ///< UGV pose point in W [m].
  double yaw_WG = 0.0;                             ///< UGV heading about z [rad].
  Eigen::Vector3d p_WA = Eigen::Vector3d::Zero();  ///< UAV position in W [m].
  double tether_length = 1.0;      ///< Tether length from the winch outlet [m], > 0.
  std::optional<double> time_s{};  ///< Planned arrival time from the mission start [s].

  bool operator==(const Waypoint&) const = default;
};

/// A mission: waypoints in order. The UGV starts at waypoint 0; the UAV starts on the platform.
struct Mission {
  std::vector<Waypoint> waypoints{};

  /// True when every waypoint has a time.
  bool HasTimes() const;
  /// Throws InputError unless there is at least one waypoint, every number is finite, every
  /// tether length is > 0, and times are given for all waypoints or none, >= 0 and
  /// non-decreasing. Fields are named as in the mission file ("tether.length3.length").
  void Validate() const;

  bool operator==(const Mission&) const = default;
};

}  // namespace marsupial
