// FeasibilityChecker: state and motion validity of the tethered UGV + UAV against a World.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "marsupial/maps/ugv_body.hpp"
#include "marsupial/maps/world.hpp"
#include "marsupial/mission/planner_config.hpp"
#include "marsupial/mission/robot_config.hpp"
#include "marsupial/mission/tether_config.hpp"
#include "marsupial/planner/robust_tether.hpp"
#include "marsupial/planner/tether_load.hpp"

namespace marsupial::planner {

/// Clearances from the obstacles (never the ground) [m].
struct Clearances {
  double ugv = 0.0;     ///< UGV body.
  double uav = 0.0;     ///< UAV centre.
  double tether = 0.0;  ///< Nearest tether point.
};

/// Why a joint state is not valid.
enum class StateStatus {
  kValid,
  kUgvNotDrivable,       ///< No drivable ground under the UGV.
  kUgvTooClose,          ///< UGV body closer to the obstacles than its clearance.
  kUavOutsideWorkspace,  ///< UAV outside the workspace box.
  kUavTooClose,          ///< UAV closer to the obstacles than its clearance.
  kUavTooLow,            ///< UAV centre lower above the ground than uav_ground_clearance.
  kTetherBlocked,        ///< No tether length in range keeps the tether clearance.
  kTetherTooTense,       ///< Lengths that keep the clearance load the UAV beyond its limits.
};

/// "valid", "ugv_not_drivable", ...
const char* ToString(StateStatus status);

/// A checked joint state with its tether.
struct StateCheck {
  StateStatus status = StateStatus::kValid;
  Eigen::Vector3d p_WG = Eigen::Vector3d::Zero();  ///< UGV pose point on the ground [m].
  Eigen::Vector3d p_WO = Eigen::Vector3d::Zero();  ///< Winch outlet [m].
  Eigen::Vector3d p_WA = Eigen::Vector3d::Zero();  ///< UAV [m].
  double tether_length = 0.0;  ///< Shortest length keeping the tether clearance [m].
  Clearances clearance;        ///< Field clearances (the tether's at tether_length).
};

/// The clearances a planner must keep and how finely it checks them.
struct FeasibilityOptions {
  double ugv_clearance = 0.3;     ///< [m].
  double uav_clearance = 0.4;     ///< [m].
  double tether_clearance = 0.2;  ///< [m].
  /// Added to each clearance checked on the distance field while planning, for its
  /// interpolation [m], >= 0 (the UGV body's exact check needs none).
  double margin = 0.03;
  double min_slack_ratio = 1.005;    ///< Tether length >= ratio x straight distance.
  double max_tether_length = 18.95;  ///< [m].
  /// Shortest length the winch hangs (TetherConfig::MinHangingLength) [m]: a plan never asks less.
  double min_tether_length = 0.5;
  double weight_per_length = 0.654;  ///< Tether weight [N/m].
  /// Spacing of checked catenary points [m], > 0: between two, the tether can come at most half
  /// of it nearer, so it is finer than the exact check's polyline (0.1 m).
  double tether_sample_spacing = 0.05;
  double motion_resolution = 0.05;  ///< Spacing of checked states along a motion [m], > 0.
  double length_tolerance = 0.005;  ///< Precision of the tether length search [m], > 0.
  /// Tether lengths keep the tether clearance and slack over these tolerances (robust lengths);
  /// none: at the planned state only (MakeFeasibilityOptions sets them from the scenario).
  std::optional<TrackingTolerances> robust{};
  /// Height of the UAV centre above the ground under it [m] (its radius plus kUavGroundMargin):
  /// the simulator holds the UAV's sphere out of the ground too.
  double uav_ground_clearance = 0.4;
  /// Largest tension at the UAV over the tracking tolerances [N] (TetherConfig::max_tension);
  /// none: not bounded.
  std::optional<double> max_tension{};
  /// A state is refused when its worst tension asks more thrust than this share of the limit;
  /// none: no thrust rule.
  std::optional<UavLoadLimits> uav_loads{};
  /// UGV body (maps::UgvBody), held at heading `ugv_yaw` [rad] along the whole plan (the UGV
  /// is holonomic). `ugv_radius` (the footprint's circumradius) is what the optimiser keeps
  /// around the body's axis [m].
  maps::UgvBody ugv_body{};
  double ugv_yaw = 0.0;
  double ugv_radius = 0.5;
  Eigen::Vector3d p_GO = Eigen::Vector3d(0.0, 0.0, 1.25);  ///< Outlet in the UGV frame [m].
};

/// Kept above the UAV's radius over the ground [m]: the verdict's UAV tracking limit.
inline constexpr double kUavGroundMargin = 0.1;

/// The options a scenario's robot, tether and planner settings imply.
FeasibilityOptions MakeFeasibilityOptions(const RobotConfig& robot,
                                          const TetherConfig& tether,
                                          const PlannerConfig& planner);

/// Checks states and motions against a World's distance field and ground. The UGV keeps the
/// heading options.ugv_yaw; the outlet is at p_GO rotated by it.
class FeasibilityChecker {
 public:
  FeasibilityChecker(const maps::World& world, const FeasibilityOptions& options);

  /// Ground height under the UGV at (x, y) [m]; `near_z` picks the level nearest below it.
  std::optional<double> GroundHeight(const Eigen::Vector2d& xy,
                                     std::optional<double> near_z = std::nullopt) const;
  /// UGV body clearance [m]: the distance from the checked body (maps::UgvBody, at ugv_yaw) at
  /// p_WG to the obstacle voxels whose top is above the ground it stands on. The field's bound,
  /// refined to about 4 cm cells, less the margin where it reaches `needed` plus the margin,
  /// else the exact distance to those voxels (which needs no margin); at least `needed` when the
  /// body keeps it, else a value below it. The first form takes the required clearance.
  double UgvClearance(const Eigen::Vector3d& p_WG) const;
  double UgvClearance(const Eigen::Vector3d& p_WG, double needed) const;
  /// UAV clearance from the field [m].
  double UavClearance(const Eigen::Vector3d& p_WA) const;
  /// False when the UAV centre is less than uav_ground_clearance above the ground under it.
  bool UavAboveGround(const Eigen::Vector3d& p_WA) const;
  /// The tether's clearance beyond `required` at length L [m], from the field at `count` >= 2
  /// catenary points (0: from tether_sample_spacing): with robust lengths, the smallest over the
  /// tracking tolerances (the displacement bound, less half a point spacing, the displaced polyline
  /// lying within that of the planned one), -1 - shortfall where the slack rule fails.
  double RobustTetherMargin(const Eigen::Vector3d& p_WO,
                            const Eigen::Vector3d& p_WA,
                            double length,
                            double ground_z,
                            double required,
                            int count = 0) const;
  /// Shortest length the slack rule allows: ratio x straight distance (with robust lengths,
  /// L - δ >= ratio x (|A - O| + r)) and never below min_tether_length [m].
  double ShortestAllowedLength(const Eigen::Vector3d& p_WO, const Eigen::Vector3d& p_WA) const;
  /// True when the tether's worst state over the tracking tolerances (WorstTensionState) keeps
  /// its tension at the UAV within max_tension and the thrust it asks (ThrustNeeded) within
  /// uav_loads.thrust_share of ThrustLimit.
  bool LoadsAllow(const Eigen::Vector3d& p_WO,
                  const Eigen::Vector3d& p_WA,
                  double length,
                  double ground_z) const;
  /// Catenary points from p_WO to p_WA for length L (resting on the ground at ground_z), with
  /// `count` points (0: from tether_sample_spacing).
  std::vector<Eigen::Vector3d> TetherPoints(const Eigen::Vector3d& p_WO,
                                            const Eigen::Vector3d& p_WA,
                                            double length,
                                            double ground_z,
                                            int count = 0) const;
  /// Smallest field distance over TetherPoints [m].
  double TetherClearance(const std::vector<Eigen::Vector3d>& points) const;
  /// Shortest feasible tether length by FindShortestTether, or nullopt.
  /// `loads`: also LoadsAllow; `loads_refused` (when given) tells whether it refused a length.
  std::optional<double> ShortestTether(const Eigen::Vector3d& p_WO,
                                       const Eigen::Vector3d& p_WA,
                                       double ground_z,
                                       bool loads = true,
                                       bool* loads_refused = nullptr) const;

  /// Checks a joint state; `near_z` as in GroundHeight.
  StateCheck CheckState(const Eigen::Vector2d& ugv_xy,
                        const Eigen::Vector3d& p_WA,
                        std::optional<double> near_z = std::nullopt) const;
  /// Checks the straight motion between two valid states with the tether length interpolated
  /// linearly: states every motion_resolution, each with its catenary, and the surface swept
  /// between consecutive catenaries free of obstacles.
  bool CheckMotion(const StateCheck& from, const StateCheck& to) const;
  /// The same for any tether lengths at the ends (used for optimised trajectories).
  bool CheckMotion(const StateCheck& from,
                   const StateCheck& to,
                   double from_length,
                   double to_length) const;

  /// The outlet of a UGV at p_WG with heading yaw [m].
  Eigen::Vector3d Outlet(const Eigen::Vector3d& p_WG, double yaw = 0.0) const;
  const FeasibilityOptions& options() const { return options_; }
  const maps::World& world() const { return world_; }

 private:
  bool SweptSurfaceClear(const std::vector<Eigen::Vector3d>& a,
                         const std::vector<Eigen::Vector3d>& b) const;

  const maps::World& world_;
  FeasibilityOptions options_;
};

}  // namespace marsupial::planner
