// Controller interfaces for the UAV, the UGV and the winch, and the default implementations.
#pragma once

#include <memory>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "marsupial/mission/robot_config.hpp"
#include "marsupial/mission/sim_config.hpp"

namespace marsupial::sim {

/// Ground truth of the UAV A, world frame W.
struct UavState {
  Eigen::Vector3d p_WA = Eigen::Vector3d::Zero();  ///< Position [m].
  Eigen::Vector3d v_WA = Eigen::Vector3d::Zero();  ///< Velocity [m/s].
  Eigen::Vector3d a_WA = Eigen::Vector3d::Zero();  ///< Acceleration over the last step [m/s^2].
  Eigen::Quaterniond q_WA = Eigen::Quaterniond::Identity();  ///< Attitude.
  Eigen::Vector3d w_A = Eigen::Vector3d::Zero();  ///< Body rates in the body frame [rad/s].
};

/// How the UAV is commanded.
enum class UavMode {
  kPosition,  ///< Go to `p_WA`, cruising at most `speed`.
  kVelocity,  ///< Hold the velocity `v_WA`.
  /// Follow a reference moving along `p_WA` with velocity `v_WA` and acceleration `a_WA`, fed
  /// forward; the speed limit is the UAV's max_speed, not `speed`.
  kTrajectory,
};

/// What the tracker asks of the UAV.
struct UavCommand {
  UavMode mode = UavMode::kPosition;
  Eigen::Vector3d p_WA = Eigen::Vector3d::Zero();  ///< Target position [m] (kPosition).
  /// Target velocity [m/s] (kVelocity, kTrajectory).
  Eigen::Vector3d v_WA = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_WA = Eigen::Vector3d::Zero();  ///< Target acceleration [m/s^2] (kTrajectory).
  double yaw = 0.0;                                ///< Target heading [rad].
  double speed = 0.15;                             ///< Cruise speed [m/s].
};

/// Collective thrust along the body z axis and body torques.
struct UavActuation {
  double thrust = 0.0;                                 ///< [N], >= 0.
  Eigen::Vector3d torque_A = Eigen::Vector3d::Zero();  ///< [N m], body frame.
};

/// Turns a UAV command into thrust and torques.
class UavController {
 public:
  virtual ~UavController() = default;
  /// One control update of period dt [s]; `max_thrust` [N] is the available thrust.
  virtual UavActuation Update(const UavState& state,
                              const UavCommand& command,
                              double max_thrust,
                              double dt) = 0;
  /// Starts the controller's estimate of the external force on the UAV at f_W [N] (a UAV that
  /// already holds a hanging tether); by default the estimate starts at zero.
  virtual void StartHolding(const Eigen::Vector3d& f_W) { (void)f_W; }
};

/// Ground truth of the UGV G.
struct UgvState {
  Eigen::Vector3d p_WG = Eigen::Vector3d::Zero();  ///< Pose point [m].
  double yaw = 0.0;                                ///< Heading [rad].
  Eigen::Vector2d v_WG = Eigen::Vector2d::Zero();  ///< Horizontal velocity [m/s].
  double yaw_rate = 0.0;                           ///< [rad/s].
};

/// How the UGV is commanded.
enum class UgvMode {
  kPosition,    ///< Go to `p_WG` and `yaw`, cruising at most `speed`.
  kTrajectory,  ///< Follow a reference at `p_WG`, `yaw` moving at `v_WG`, `yaw_rate`, fed forward.
};

/// What the tracker asks of the UGV.
struct UgvCommand {
  UgvMode mode = UgvMode::kPosition;
  Eigen::Vector2d p_WG = Eigen::Vector2d::Zero();  ///< Target position [m].
  double yaw = 0.0;                                ///< Target heading [rad].
  double speed = 0.07;                             ///< Cruise speed [m/s] (kPosition).
  Eigen::Vector2d v_WG = Eigen::Vector2d::Zero();  ///< Reference velocity [m/s] (kTrajectory).
  double yaw_rate = 0.0;                           ///< Reference turn rate [rad/s] (kTrajectory).
};

/// Velocity command of the holonomic base; the simulator applies speed and acceleration limits.
struct UgvMotion {
  Eigen::Vector2d v_WG = Eigen::Vector2d::Zero();  ///< [m/s].
  double yaw_rate = 0.0;                           ///< [rad/s].
};

/// Turns a UGV command into base velocities.
class UgvController {
 public:
  virtual ~UgvController() = default;
  virtual UgvMotion Update(const UgvState& state, const UgvCommand& command, double dt) = 0;
};

/// The winch: deployed length is its physical state.
struct WinchState {
  double length = 0.0;      ///< Deployed (hanging) length [m].
  double rate = 0.0;        ///< Payout rate [m/s], > 0 paying out.
  double drum_angle = 0.0;  ///< Drum angle since start [rad]; payout = drum radius x angle.
};

/// Turns a target length into a payout rate; the simulator applies the drum's limits.
class WinchController {
 public:
  virtual ~WinchController() = default;
  /// The payout rate to command [m/s].
  virtual double Update(const WinchState& state, double target_length, double dt) = 0;
  /// The payout rate to command [m/s] for a target length moving at `target_rate` [m/s]; by
  /// default the target's rate fed forward plus Update's correction.
  virtual double Track(const WinchState& state,
                       double target_length,
                       double target_rate,
                       double dt) {
    return target_rate + Update(state, target_length, dt);
  }
};

/// The default cascaded UAV controller: position -> velocity -> acceleration (with a
/// disturbance observer for the tether's pull) -> attitude -> body rates -> torques.
std::unique_ptr<UavController> MakeUavController(const UavConfig& uav,
                                                 const UavControllerGains& gains);
/// The default UGV controller: proportional with cruise speed and slow-down.
std::unique_ptr<UgvController> MakeUgvController(const UgvConfig& ugv,
                                                 const UgvControllerGains& gains);
/// The default winch controller: proportional on the length error.
std::unique_ptr<WinchController> MakeWinchController(const WinchConfig& winch,
                                                     const WinchControllerGains& gains);

/// A quadrotor's inertia about its body axes [kg m^2] for a UAV of `mass` and `radius`.
Eigen::Vector3d UavInertia(double mass, double radius);

}  // namespace marsupial::sim
