// OptimizeTrajectory: Ceres least squares over waypoint positions, tether lengths and times.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "marsupial/maps/world.hpp"
#include "marsupial/mission/optimizer_config.hpp"
#include "marsupial/mission/robot_config.hpp"
#include "marsupial/mission/stop_condition.hpp"
#include "marsupial/planner/feasibility.hpp"

#include "drivable_field.hpp"

namespace marsupial::planner {

/// One waypoint of a timed trajectory.
struct TrajectoryPoint {
  Eigen::Vector3d p_WG = Eigen::Vector3d::Zero();  ///< UGV pose point on the ground [m].
  Eigen::Vector3d p_WA = Eigen::Vector3d::Zero();  ///< UAV [m].
  double tether_length = 0.0;                      ///< [m].
};

/// Waypoints and the time between successive ones (dt.size() == points.size() - 1) [s].
struct Trajectory {
  std::vector<TrajectoryPoint> points;
  std::vector<double> dt;
};

/// Speed and acceleration limits the timing respects.
struct MotionLimits {
  double ugv_speed = 0.07;     ///< [m/s].
  double uav_speed = 0.15;     ///< [m/s].
  double winch_rate = 0.314;   ///< [m/s].
  double ugv_accel = 0.5;      ///< [m/s^2].
  double uav_accel = 1.0;      ///< [m/s^2].
  double winch_accel = 0.628;  ///< [m/s^2].
  double min_dt = 0.05;        ///< Shortest time between waypoints [s].
};

/// The limits of a robot configuration: waypoints are tracked at cruise speed.
MotionLimits MakeMotionLimits(const RobotConfig& robot);

/// Time of each segment at the speed limits (the slowest of UGV, UAV and winch sets it).
std::vector<double> TimeAtLimits(const std::vector<TrajectoryPoint>& points,
                                 const MotionLimits& limits);
/// Raises each dt to at least the time the speed limits need.
void EnforceSpeedLimits(Trajectory& trajectory, const MotionLimits& limits);

/// What the optimiser did.
struct OptimizerOutcome {
  Trajectory trajectory;
  bool usable = false;  ///< The solver ran and every waypoint has ground under its UGV.
  int iterations = 0;
  double initial_cost = 0.0;
  double final_cost = 0.0;
  std::string message;  ///< Ceres' summary line, or why the result is not usable.
};

/// Waypoints first..last (index plus fraction) where a check found a violation.
struct WaypointSpan {
  double first = 0.0;
  double last = 0.0;
};
/// The spans where a trajectory fails a check (none: it passes).
using ViolationFinder = std::function<std::vector<WaypointSpan>(const Trajectory&)>;

/// Minimises the weighted residuals of `config` over UGV (x, y), UAV (x, y, z), tether length
/// and segment times, keeping the first waypoint and the last UAV position fixed. The UGV's
/// height follows the ground after the solve; lengths are clamped to their bounds and the
/// times raised to the speed limits. The clearance residuals (at the waypoints and halfway
/// between them) aim for the required clearance plus feasibility.margin plus `buffer` [m].
/// When `find_violations` finds some in the result, the targets there are raised by 0.1 m and
/// the problem solved again (twice at most): the last result is returned.
OptimizerOutcome OptimizeTrajectory(const Trajectory& input,
                                    const maps::World& world,
                                    const DrivableField& drivable,
                                    const FeasibilityOptions& feasibility,
                                    const MotionLimits& limits,
                                    const OptimizerConfig& config,
                                    const ViolationFinder& find_violations = {},
                                    double buffer = 0.1,
                                    const StopCondition& should_stop = {});

/// How the trajectory is straightened before the solve.
struct ShortcutOptions {
  int attempts_per_waypoint = 3;  ///< Shortcut attempts per waypoint of the input, >= 0.
  int max_attempts = 150;         ///< At most this many attempts.
  std::uint32_t seed = 1;         ///< Seed of the pairs tried (the result is deterministic).
};

/// Partial shortcuts (Geraerts and Overmars 2007): for seeded pairs of waypoints (i, j), the UGV,
/// the UAV or both move onto the straight line between their positions at i and j (each at the
/// fraction of its own path it had covered), every new waypoint with its shortest feasible
/// tether; kept when every new state and every motion passes `checker` and the moved path is
/// shorter. The ends stay; times at the limits.
Trajectory ShortcutTrajectory(const Trajectory& input,
                              const FeasibilityChecker& checker,
                              const MotionLimits& limits,
                              const ShortcutOptions& options = {});

/// Sum of turning angles along a polyline [rad] (steps shorter than 1 mm are skipped).
double TurningAngle(const std::vector<Eigen::Vector3d>& points);
/// Sum of 1 - cos(turning angle) along a polyline (steps shorter than 1 mm are skipped).
double TurningCost(const std::vector<Eigen::Vector3d>& points);

}  // namespace marsupial::planner
