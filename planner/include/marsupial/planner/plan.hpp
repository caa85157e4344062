// Plan: a sampling plan over joint UGV + UAV states, then the trajectory optimisation.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "marsupial/maps/world.hpp"
#include "marsupial/mission/scenario.hpp"
#include "marsupial/mission/stop_condition.hpp"
#include "marsupial/planner/feasibility.hpp"
#include "marsupial/planner/verify.hpp"

namespace marsupial::planner {

/// How a planning query ended.
enum class PlanStatus {
  kSolved,
  kStartNotDrivable,       ///< No drivable ground under the UGV's start.
  kStartOutsideWorkspace,  ///< The UAV's start lies outside the workspace.
  kStartInCollision,       ///< The start breaks a clearance (UGV, UAV or tether).
  kGoalOutsideWorkspace,   ///< The UAV goal lies outside the workspace.
  kGoalInCollision,        ///< The UAV goal is closer to the obstacles than its clearance.
  kGoalUnreachable,        ///< No valid joint state (UGV position, tether) has the UAV at the goal.
  /// Every joint state with the UAV at the goal whose tether keeps its clearance loads the UAV
  /// beyond tether.max_tension or its thrust share.
  kTetherTooTense,
  kNoSolution,          ///< No path found within the time limit.
  kVerificationFailed,  ///< A path was found but fails the exact check.
  kInterrupted,         ///< The caller's stop condition ended it.
};

/// "solved", "start_not_drivable", ...
const char* ToString(PlanStatus status);

/// One waypoint of the planned, timed mission.
struct PlannedWaypoint {
  Eigen::Vector3d p_WG = Eigen::Vector3d::Zero();  ///< UGV pose point on the ground [m].
  double yaw_WG = 0.0;                             ///< UGV heading [rad].
  Eigen::Vector3d p_WA = Eigen::Vector3d::Zero();  ///< UAV [m].
  double tether_length = 0.0;                      ///< [m].
  double time_s = 0.0;                             ///< Time of arrival from the start [s].
  double predicted_tension_uav_n = 0.0;     ///< The planned catenary's tension at the UAV [N].
  double predicted_tension_outlet_n = 0.0;  ///< Its tension at the outlet [N].
};

/// Figures of one path (before or after optimisation).
struct PathFigures {
  double ugv_length = 0.0;     ///< [m].
  double uav_length = 0.0;     ///< [m].
  double duration_s = 0.0;     ///< At the speed limits [s].
  double turning_angle = 0.0;  ///< Summed UGV + UAV turning angle [rad].
  /// Summed UGV + UAV 1 - cos(turning angle) per waypoint, the reference planner's smoothness
  /// measure (sharp corners weigh more than the same turn spread over many waypoints).
  double smoothness = 0.0;
  double min_tether_length = 0.0;  ///< [m].
  /// Smallest tether length over straight outlet-UAV distance of the checked states.
  double min_slack_ratio = 0.0;
  double max_tether_length = 0.0;  ///< [m].
  Clearances clearance;            ///< Minimum exact clearances [m].
  std::size_t violations = 0;      ///< Exact-check violations.
};

/// Everything a query produced; `waypoints` is empty unless status is kSolved.
struct PlanResult {
  PlanStatus status = PlanStatus::kNoSolution;
  std::string reason;  ///< One line: what went wrong, with the numbers; or what was done.
  std::vector<PlannedWaypoint> waypoints;
  double time_to_first_solution_s = -1.0;
  double planning_time_s = 0.0;      ///< Sampling search and path post-processing [s].
  double optimization_time_s = 0.0;  ///< Optimisation and its re-check [s].
  long iterations = 0;               ///< Sampling planner iterations.
  PathFigures before;                ///< The sampled path, timed at the limits.
  PathFigures after;                 ///< The optimised path (equal to `before` when skipped).
  bool optimized = false;            ///< The optimiser ran.
  bool optimized_kept = false;       ///< Its result is the output.
  std::string optimization_note;     ///< Why it was kept or rejected.
  /// The exact check found the tether too short or too loaded between two sampled states, and
  /// the output's lengths were raised there until it passed (its figures are in `after`).
  bool lengths_repaired = false;
  double unknown_fraction = 0.0;  ///< Share of checked UAV states in unknown space.
};

/// The figures of the path a plan returns: `after` when the optimiser's or the length repair's
/// path is the output, else `before`.
inline const PathFigures& OutputFigures(const PlanResult& result) {
  return result.optimized_kept || result.lengths_repaired ? result.after : result.before;
}

/// How a plan is run, beside its scenario.
struct PlanOptions {
  /// Polled during the search and the optimisation; when it asks, Plan returns kInterrupted
  /// (within about a planner iteration or an optimiser step).
  StopCondition should_stop;
};

/// Plans the scenario's query on `world` (built for the scenario's map and workspace): checks
/// the start and the goal, searches with the configured OMPL planner, densifies and optimises
/// the path, and verifies it against the exact voxels. Expected failures come back as a status
/// with a reason. The result depends only on the scenario (its seed included) and the world, in
/// any process and after any other plan (PRM* aside: it grows its roadmap on a second thread).
/// Precondition: scenario.Validate() passed.
PlanResult Plan(const Scenario& scenario,
                const maps::World& world,
                const PlanOptions& options = {});

/// The exact-check options a scenario implies (clearances, body, outlet, tether weight).
VerifyOptions MakeVerifyOptions(const Scenario& scenario);

}  // namespace marsupial::planner
