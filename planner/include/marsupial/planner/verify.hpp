// VerifyPath: an independent check of a tethered path against the exact occupied voxels.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "marsupial/maps/clearance.hpp"
#include "marsupial/maps/distance_field.hpp"
#include "marsupial/maps/occupancy_map.hpp"
#include "marsupial/maps/ugv_body.hpp"
#include "marsupial/mission/mission.hpp"
#include "marsupial/planner/feasibility.hpp"
#include "marsupial/planner/robust_tether.hpp"
#include "marsupial/planner/tether_load.hpp"

namespace marsupial::planner {

/// What is required and how densely it is checked.
struct VerifyOptions {
  double ugv_clearance = 0.3;     ///< [m]; the UGV body box is checked when > 0 or check_ugv.
  double uav_clearance = 0.4;     ///< [m].
  double tether_clearance = 0.2;  ///< [m].
  bool check_ugv = true;          ///< Check the UGV body box.
  maps::UgvBody ugv_body{};       ///< The checked UGV body.
  Eigen::Vector3d p_GO = Eigen::Vector3d(0.0, 0.0, 1.25);  ///< Outlet in the UGV frame [m].
  double weight_per_length = 0.654;                        ///< [N/m].
  /// States interpolated at most this far apart in UGV or UAV motion and in tether length [m], > 0.
  double step = 0.05;
  double tether_spacing = 0.1;  ///< Catenary polyline points at most this far apart [m], > 0.
  /// A tether may rest on the ground at the UGV's height (the ground is no obstacle).
  bool ground_contact = true;
  /// Robust lengths: each state's tether clearance is the smallest over the tracking tolerances
  /// (the exact clearance of the planned polyline less TetherDisplacementBound), and its length
  /// rule is RobustSlack >= 0; none: the planned state only (`marsupial verify --nominal`).
  std::optional<TrackingTolerances> robust{};
  /// Loads: the worst state over the tolerances (WorstTensionState) keeps its tension at the UAV
  /// within max_tension and the thrust it asks within the loads' share of the thrust limit.
  std::optional<double> max_tension{};
  std::optional<UavLoadLimits> loads{};  ///< None: no thrust rule.
};

/// Kinds of violation.
enum class ViolationKind {
  kUavClearance,
  kUgvClearance,
  kTetherClearance,
  kTetherTooShort,
  kTetherLoad,  ///< Tension at the UAV or the thrust it asks beyond its limit.
};

/// "uav_clearance", "ugv_clearance", "tether_clearance", "tether_too_short", "tether_load".
const char* ToString(ViolationKind kind);

/// A run of consecutive checked states breaking one rule, with its worst state.
struct Violation {
  ViolationKind kind = ViolationKind::kUavClearance;
  double first_waypoint = 0.0;  ///< Where the run starts, as waypoint index + fraction.
  double last_waypoint = 0.0;   ///< Where it ends.
  /// Clearance [m], length minus straight distance [m], or load limit minus load [N].
  double worst_value = 0.0;
  double required = 0.0;  ///< Required clearance [m], or 0 for the length rule.
  Eigen::Vector3d where = Eigen::Vector3d::Zero();  ///< Worst point [m].
  std::string reason;                               ///< One line saying what and where.
};

/// Result of a verification.
struct VerifyReport {
  Clearances minimum;  ///< Smallest exact clearances over all states [m].
  /// Smallest length minus straight distance [m] (with robust lengths, the smallest RobustSlack).
  double min_length_excess = 0.0;
  /// Smallest tether length over straight outlet-UAV distance of the checked states.
  double min_slack_ratio = 0.0;
  std::size_t states_checked = 0;
  std::vector<Violation> violations;
  bool ok() const { return violations.empty(); }
};

/// Checks every waypoint and states interpolated every options.step of motion or of tether-length
/// change, whichever needs more (positions and tether length linearly), each with its catenary,
/// against the exact occupied voxel cubes of `obstacles` (the UGV body as its upright box at the
/// waypoint's heading, against the voxels whose top is above its pose point's height: the floor it
/// stands on and the layers under it are no obstacle, as in FeasibilityChecker::UgvClearance), and
/// every tether length against the straight outlet-to-UAV distance. Clearances are searched up to
/// 0.8 m. A distance field of the same obstacles, when given, only saves time: its exact node
/// distances bound the true ones, so states it proves farther than the smallest clearance so far
/// are not searched; the report is the same. When every waypoint has a time, the states between
/// waypoints are the mission's time law (TimeLaw) at evenly spaced times, else straight segments.
/// Precondition: waypoints not empty; timed waypoints make a TimeLaw.
VerifyReport VerifyPath(const std::vector<Waypoint>& waypoints,
                        const maps::OccupancyMap& obstacles,
                        const VerifyOptions& options,
                        const maps::DistanceField* field = nullptr);

}  // namespace marsupial::planner
