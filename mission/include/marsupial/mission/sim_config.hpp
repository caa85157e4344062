// SimConfig: how the simulator steps, tracks a mission, controls the robots and records.
#pragma once

#include <array>
#include <string_view>
#include <utility>

#include "marsupial/mission/enum_names.hpp"
#include "marsupial/mission/watchdog_config.hpp"

namespace marsupial {

/// Tether physics backend.
enum class TetherBackend {
  kOde,    ///< ODE bodies and joints stepped by QuickStep (the reference's approach).
  kExact,  ///< Direct linear-time solve of the chain.
};

template <>
struct EnumNames<TetherBackend> {
  static constexpr std::array<std::pair<TetherBackend, std::string_view>, 2> kNames{{
      {TetherBackend::kOde, "ode"},
      {TetherBackend::kExact, "exact"},
  }};
};

/// The joints between neighbouring tether elements in the ode backend.
enum class OdeJoint {
  kBall,       ///< Ball joints: bending and twist.
  kUniversal,  ///< Universal joints: bending only, as the reference simulator.
};

template <>
struct EnumNames<OdeJoint> {
  static constexpr std::array<std::pair<OdeJoint, std::string_view>, 2> kNames{{
      {OdeJoint::kBall, "ball"},
      {OdeJoint::kUniversal, "universal"},
  }};
};

/// Where the winch's target length comes from.
enum class WinchMode {
  kRtta,  ///< rtta_k x current outlet-to-UAV distance.
  kPtr,   ///< The mission's planned lengths.
};

template <>
struct EnumNames<WinchMode> {
  static constexpr std::array<std::pair<WinchMode, std::string_view>, 2> kNames{{
      {WinchMode::kRtta, "rtta"},
      {WinchMode::kPtr, "ptr"},
  }};
};

/// How the simulator follows a mission.
enum class TrackingMode {
  kAuto,        ///< kTrajectory when the mission has times, else kWaypoints.
  kWaypoints,   ///< Waypoint by waypoint at cruise speed, each ended at its tolerance.
  kTrajectory,  ///< The mission's time law, its velocity and acceleration fed forward.
};

template <>
struct EnumNames<TrackingMode> {
  static constexpr std::array<std::pair<TrackingMode, std::string_view>, 3> kNames{{
      {TrackingMode::kAuto, "auto"},
      {TrackingMode::kWaypoints, "waypoints"},
      {TrackingMode::kTrajectory, "trajectory"},
  }};
};

/// Cascaded UAV controller: position error -> velocity command -> acceleration -> thrust.
struct UavControllerGains {
  double position = 1.0;     ///< Velocity command per position error [1/s], > 0.
  double velocity = 15.0;    ///< Acceleration command per velocity error [1/s], > 0.
  double attitude = 1600.0;  ///< Angular acceleration per attitude error [1/s^2], > 0.
  double rate = 80.0;        ///< Angular acceleration per body-rate error [1/s], > 0.
  double yaw = 1.0;          ///< Yaw-rate command per yaw error [1/s], > 0.
  /// Time constant of the disturbance observer that estimates the tether's pull [s], > 0.
  double observer = 0.02;

  /// Throws InputError naming the first gain that is not finite and positive.
  void Validate() const;
  bool operator==(const UavControllerGains&) const = default;
};

template <class V>
void VisitFields(UavControllerGains& c, V&& v) {
  v("position", c.position);
  v("velocity", c.velocity);
  v("attitude", c.attitude);
  v("rate", c.rate);
  v("yaw", c.yaw);
  v("observer", c.observer);
}

/// UGV controller: position and heading errors -> velocity commands.
struct UgvControllerGains {
  double position = 1.0;  ///< Velocity command per position error [1/s], > 0.
  double yaw = 1.0;       ///< Yaw-rate command per heading error [1/s], > 0.

  /// Throws InputError naming the first gain that is not finite and positive.
  void Validate() const;
  bool operator==(const UgvControllerGains&) const = default;
};

template <class V>
void VisitFields(UgvControllerGains& c, V&& v) {
  v("position", c.position);
  v("yaw", c.yaw);
}

/// Winch controller: length error -> payout rate command.
struct WinchControllerGains {
  double length = 2.0;  ///< Payout rate per length error [1/s], > 0.

  /// Throws InputError unless the gain is finite and positive.
  void Validate() const;
  bool operator==(const WinchControllerGains&) const = default;
};

template <class V>
void VisitFields(WinchControllerGains& c, V&& v) {
  v("length", c.length);
}

/// The controllers' gains.
struct ControllerGains {
  UavControllerGains uav{};
  UgvControllerGains ugv{};
  WinchControllerGains winch{};

  /// Validates each block; errors name it ("uav.position").
  void Validate() const;
  bool operator==(const ControllerGains&) const = default;
};

template <class V>
void VisitFields(ControllerGains& c, V&& v) {
  v("uav", c.uav);
  v("ugv", c.ugv);
  v("winch", c.winch);
}

/// The simulator's configuration: the `sim` block of a scenario.
struct SimConfig {
  TetherBackend backend = TetherBackend::kExact;  ///< Tether physics.
  double step_s = 0.001;                          ///< Physics step [s], > 0.
  int ode_iterations = 50;                        ///< QuickStep iterations (ode backend), >= 1.
  /// Longest step of the exact backend's chain [s], > 0: within its stability limit it runs
  /// ahead of the world by up to this (step_s or less: lock-step with the world).
  double tether_max_step_s = 0.02;
  OdeJoint ode_joint = OdeJoint::kBall;         ///< Element-to-element joints (ode backend).
  TrackingMode tracking = TrackingMode::kAuto;  ///< How the mission is followed.
  /// Source of the winch's target length when tracking waypoints (a trajectory's is its law's).
  WinchMode winch_mode = WinchMode::kRtta;
  double rtta_k = 1.05;  ///< rtta: target length = k x outlet-to-UAV distance, >= 1.
  /// A target length below the straight distance d is raised to d x (1 + margin), >= 0.
  double short_length_margin = 0.02;
  double uav_tolerance = 0.15;        ///< UAV waypoint reached within this 3D distance [m], > 0.
  double ugv_tolerance = 0.15;        ///< UGV waypoint reached within this 2D distance [m], > 0.
  double tether_tolerance = 0.5;      ///< Tether length reached within this [m], > 0.
  double waypoint_timeout_s = 120.0;  ///< A waypoint not reached in this time is missed [s], > 0.
  /// Trajectory tracking: a waypoint is reached when every robot is within its tolerance inside
  /// this window centred on the waypoint's time [s], > 0.
  double arrival_window_s = 1.0;
  double settle_time_s = 5.0;  ///< Trajectory tracking runs on this long after the end [s], >= 0.
  /// The UAV's sphere and the UGV's body collide with the map's obstacles.
  bool body_contact = true;
  double robot_rate_hz = 20.0;      ///< Rows per second of uav.csv, ugv.csv [Hz], > 0.
  double tether_rate_hz = 5.0;      ///< Recorded tether shapes per second [Hz], > 0.
  bool realtime = false;            ///< Pace the run to the wall clock.
  double max_sim_time_s = 14400.0;  ///< The run stops (timed out) at this simulated time [s], > 0.
  /// The UAV must be airborne this long after take-off began, or the run diverges [s], > 0.
  double takeoff_timeout_s = 30.0;
  WatchdogConfig watchdogs{};  ///< What ends a run as diverged.
  ControllerGains gains{};     ///< Controller gains.

  /// Throws InputError naming the first field that breaks its rule.
  void Validate() const;
  bool operator==(const SimConfig&) const = default;
};

template <class V>
void VisitFields(SimConfig& c, V&& v) {
  v("backend", c.backend);
  v("step", c.step_s);
  v("ode_iterations", c.ode_iterations);
  v("tether_max_step", c.tether_max_step_s);
  v("ode_joint", c.ode_joint);
  v("tracking", c.tracking);
  v("winch_mode", c.winch_mode);
  v("rtta_k", c.rtta_k);
  v("short_length_margin", c.short_length_margin);
  v("uav_tolerance", c.uav_tolerance);
  v("ugv_tolerance", c.ugv_tolerance);
  v("tether_tolerance", c.tether_tolerance);
  v("waypoint_timeout", c.waypoint_timeout_s);
  v("arrival_window", c.arrival_window_s);
  v("settle_time", c.settle_time_s);
  v("body_contact", c.body_contact);
  v("robot_rate", c.robot_rate_hz);
  v("tether_rate", c.tether_rate_hz);
  v("realtime", c.realtime);
  v("max_sim_time", c.max_sim_time_s);
  v("takeoff_timeout", c.takeoff_timeout_s);
  v("watchdogs", c.watchdogs);
  v("gains", c.gains);
}

}  // namespace marsupial
