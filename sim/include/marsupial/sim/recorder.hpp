// Recorder: where a simulation streams its rows (UAV, UGV, events, tether).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "marsupial/sim/sim_event.hpp"

namespace marsupial::sim {

/// One row of uav.csv.
struct UavRow {
  double t = 0.0;                                  ///< Simulated time [s].
  Eigen::Vector3d p_WA = Eigen::Vector3d::Zero();  ///< [m].
  Eigen::Vector3d v_WA = Eigen::Vector3d::Zero();  ///< [m/s].
  Eigen::Vector3d a_WA = Eigen::Vector3d::Zero();  ///< [m/s^2].
  Eigen::Quaterniond q_WA = Eigen::Quaterniond::Identity();
  Eigen::Vector3d target = Eigen::Vector3d::Zero();  ///< Commanded position [m].
  int waypoint = 0;                                  ///< Waypoint being tracked.
  double thrust = 0.0;                               ///< [N].
  double tension = 0.0;                              ///< Tether force on the UAV [N].
  bool airborne = false;
};

/// One row of ugv.csv.
// NOLINTNEXTLINE(clang-analyzer-optin.performance.Padding): fields in the columns' order.
struct UgvRow {
  double t = 0.0;
  Eigen::Vector3d p_WG = Eigen::Vector3d::Zero();    ///< [m].
  double yaw = 0.0;                                  ///< [rad].
  Eigen::Vector2d v_WG = Eigen::Vector2d::Zero();    ///< [m/s].
  double yaw_rate = 0.0;                             ///< [rad/s].
  Eigen::Vector2d target = Eigen::Vector2d::Zero();  ///< Commanded position [m].
  double target_yaw = 0.0;                           ///< [rad].
  int waypoint = 0;
  double tether_length = 0.0;  ///< Deployed length [m].
  double tether_rate = 0.0;    ///< Payout rate [m/s].
  double drum_angle = 0.0;     ///< [rad].
  double target_length = 0.0;  ///< Winch target [m].
  double tension_uav = 0.0;    ///< Tether force at the UAV end [N].
  double tension_drum = 0.0;   ///< Tether force at the drum end [N].
  int tether_contacts = 0;     ///< Elements touching the ground or the map.
};

/// One row of events.csv.
struct EventRow {
  double t = 0.0;
  SimEvent event = SimEvent::kStart;
  int waypoint = -1;   ///< Waypoint concerned, -1 for none.
  double value = 0.0;  ///< A number the event carries (a distance, a length) or 0.
  std::string detail;  ///< Free text, no commas or newlines.
};

/// One joint of the whole tether (hanging and coiled) at a recorded time.
struct TetherJointRow {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  ///< [m].
  double tension = 0.0;                           ///< [N].
  bool on_drum = false;
  /// Rest length of the tether from this joint to the next one (for the last hanging joint, to
  /// the outlet; for the last coiled one, 0) [m].
  double rest_length = 0.0;
};

/// Receives a simulation's rows as they happen.
class Recorder {
 public:
  virtual ~Recorder() = default;
  virtual void Uav(const UavRow& row) = 0;
  virtual void Ugv(const UgvRow& row) = 0;
  virtual void Event(const EventRow& row) = 0;
  /// All joints at time t, joint 0 at the UAV.
  virtual void Tether(double t, const std::vector<TetherJointRow>& joints) = 0;
  /// Pushes buffered rows out.
  virtual void Flush() = 0;
};

}  // namespace marsupial::sim
