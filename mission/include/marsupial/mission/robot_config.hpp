// RobotConfig: the UGV, the UAV and the winch that joins them, as plain parameters.
#pragma once

#include <cmath>

#include <Eigen/Core>

namespace marsupial {

/// The holonomic ground robot G. Its pose point is on the ground, at the centre of its footprint.
struct UgvConfig {
  Eigen::Vector3d body_size = Eigen::Vector3d(0.8, 0.6, 1.1);  ///< Body box L x W x H [m].
  double mass = 40.0;                                          ///< [kg], > 0.
  double cruise_speed = 0.07;  ///< Speed while tracking waypoints [m/s], > 0.
  double max_speed = 0.5;      ///< Speed limit [m/s], >= cruise_speed.
  double max_accel = 0.5;      ///< Acceleration limit [m/s^2], > 0.
  double max_yaw_rate = 0.5;   ///< Turn-rate limit [rad/s], > 0.
  double clearance = 0.3;      ///< Required distance from the body to the obstacles [m], >= 0.

  /// Radius of the circle around the pose point that holds the footprint [m].
  double FootprintRadius() const { return 0.5 * body_size.head<2>().norm(); }
  /// Throws InputError naming the first field that breaks its rule.
  void Validate() const;
  bool operator==(const UgvConfig&) const = default;
};

template <class V>
void VisitFields(UgvConfig& c, V&& v) {
  v("body_size", c.body_size);
  v("mass", c.mass);
  v("cruise_speed", c.cruise_speed);
  v("max_speed", c.max_speed);
  v("max_accel", c.max_accel);
  v("max_yaw_rate", c.max_yaw_rate);
  v("clearance", c.clearance);
}

/// The quadrotor A; its position is the tether attachment point.
struct UavConfig {
  double mass = 1.5;                ///< [kg], > 0.
  double radius = 0.3;              ///< Radius of the body including rotors [m], > 0.
  double cruise_speed = 0.15;       ///< Speed while tracking waypoints [m/s], > 0.
  double max_speed = 1.0;           ///< Speed limit [m/s], >= cruise_speed.
  double max_accel = 1.0;           ///< Acceleration limit [m/s^2], > 0.
  double slow_down_distance = 0.5;  ///< Distance to a target inside which it slows [m], >= 0.
  /// Maximum thrust as a multiple of the weight of the UAV plus the hanging tether, > 1.
  double thrust_headroom = 2.0;
  double clearance = 0.4;  ///< Required distance from the UAV to the obstacles [m], >= 0.

  /// Throws InputError naming the first field that breaks its rule.
  void Validate() const;
  bool operator==(const UavConfig&) const = default;
};

template <class V>
void VisitFields(UavConfig& c, V&& v) {
  v("mass", c.mass);
  v("radius", c.radius);
  v("cruise_speed", c.cruise_speed);
  v("max_speed", c.max_speed);
  v("max_accel", c.max_accel);
  v("slow_down_distance", c.slow_down_distance);
  v("thrust_headroom", c.thrust_headroom);
  v("clearance", c.clearance);
}

/// The winch on the UGV: a drum that pays the tether out through the outlet O, and the UAV's
/// take-off platform P. Positions are in the UGV frame G (x forward, z up, origin at the pose).
struct WinchConfig {
  double drum_radius = 0.1;  ///< Payout per drum angle [m/rad], > 0.
  double max_rate = 3.14;    ///< Drum speed limit [rad/s], > 0.
  double max_accel = 6.28;   ///< Drum acceleration limit [rad/s^2], > 0.
  double capacity = 18.95;   ///< Tether the drum holds [m], > 0.
  Eigen::Vector3d p_GO = Eigen::Vector3d(0.0, 0.0, 1.25);  ///< Tether outlet in G [m].
  Eigen::Vector3d p_GP = Eigen::Vector3d(0.3, 0.0, 1.2);   ///< UAV rest position in G [m].
  /// A UAV within this distance of the rest position is on the platform [m], > 0.
  double platform_radius = 0.5;

  /// Payout speed limit [m/s].
  double MaxPayoutRate() const { return drum_radius * max_rate; }
  /// Throws InputError naming the first field that breaks its rule.
  void Validate() const;
  bool operator==(const WinchConfig&) const = default;
};

template <class V>
void VisitFields(WinchConfig& c, V&& v) {
  v("drum_radius", c.drum_radius);
  v("max_rate", c.max_rate);
  v("max_accel", c.max_accel);
  v("capacity", c.capacity);
  v("outlet", c.p_GO);
  v("platform", c.p_GP);
  v("platform_radius", c.platform_radius);
}

/// The marsupial system: UGV, UAV and winch.
struct RobotConfig {
  UgvConfig ugv{};
  UavConfig uav{};
  WinchConfig winch{};

  /// Validates each part; errors name the part ("ugv.mass").
  void Validate() const;
  bool operator==(const RobotConfig&) const = default;
};

template <class V>
void VisitFields(RobotConfig& c, V&& v) {
  v("ugv", c.ugv);
  v("uav", c.uav);
  v("winch", c.winch);
}

/// World position of a point `p_GX` given in the frame of a UGV at `p_WG` with heading `yaw_WG`.
inline Eigen::Vector3d UgvPointInWorld(const Eigen::Vector3d& p_WG,
                                       double yaw_WG,
                                       const Eigen::Vector3d& p_GX) {
  const double c = std::cos(yaw_WG);
  const double s = std::sin(yaw_WG);
  return p_WG + Eigen::Vector3d(c * p_GX.x() - s * p_GX.y(), s * p_GX.x() + c * p_GX.y(), p_GX.z());
}

}  // namespace marsupial
