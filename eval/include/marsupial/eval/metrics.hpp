// Metrics: the reference paper's figures of a run and the comparison of the run with its plan.
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "marsupial/eval/recording.hpp"
#include "marsupial/eval/statistics.hpp"
#include "marsupial/eval/validation.hpp"
#include "marsupial/maps/ugv_body.hpp"
#include "marsupial/mission/eval_config.hpp"
#include "marsupial/mission/mission.hpp"

namespace marsupial::maps {
struct World;
}  // namespace marsupial::maps

namespace marsupial::eval {

/// What the evaluation needs besides the recording.
struct EvaluationSetup {
  std::vector<Waypoint> waypoints;  ///< The mission the run executed (planned or given).
  Eigen::Vector3d p_GO = Eigen::Vector3d(0.0, 0.0, 1.25);  ///< Winch outlet in the UGV frame [m].
  maps::UgvBody ugv_body{};                                ///< The checked UGV body.
  double weight_per_length = 0.654;                        ///< Tether weight [N/m].
  /// Flat ground the tether may rest on [m] (flat-ground runs); none on maps.
  std::optional<double> ground_z;
  double outlet_exclusion =
      0.25;  ///< The paper's catenary figure drops joints this near the outlet [m].
  double clearance_max = 5.0;  ///< Clearances are searched up to this distance [m].
  /// Required clearances [m], shown beside the measured ones.
  double uav_clearance = 0.4;
  double ugv_clearance = 0.3;
  double tether_clearance = 0.2;
  double uav_radius = 0.3;  ///< UAV sphere: a contact when its centre is this near [m].
  /// A tether joint this near an obstacle is in contact [m] (the joint spheres' radius).
  double tether_contact_distance = 0.009;
  std::optional<double> max_tension{};  ///< Tension limit at the UAV [N]; none: not judged.
  EvalConfig eval{};                    ///< Margins and limits of the verdict.
};

/// The paper's Table 4/5 figures (section 4).
struct PaperMetrics {
  double sim_time = 0.0;          ///< [s].
  int targets_reached = 0;        ///< Waypoints reached.
  int targets_total = 0;          ///< Waypoints in the mission.
  double dist_ugv = 0.0;          ///< [m].
  double dist_uav = 0.0;          ///< [m].
  double tether_released = 0.0;   ///< [m].
  double tether_collected = 0.0;  ///< [m].
};

/// cat_error: the recorded tether against the catenary through its ends, over time.
struct CatenaryErrorMetrics {
  std::size_t frames = 0;             ///< Recorded tethers measured.
  std::size_t skipped = 0;            ///< Recorded tethers with fewer than three hanging joints.
  Statistics perpendicular;           ///< Mean exact joint distance per frame [m].
  Statistics perpendicular_percent;   ///< The same in % of the hanging length.
  Statistics nearest_sample;          ///< The paper's figure per frame [m].
  Statistics nearest_sample_percent;  ///< The same in % of the hanging length.
  std::vector<double> t;              ///< Times of the measured frames [s].
  std::vector<double> perpendicular_series;  ///< Per measured frame [m].
};

/// min_dist: distances to the obstacles (never the drivable ground), over time.
struct ClearanceMetrics {
  bool measured = false;                            ///< False without a map.
  double uav = 0.0;                                 ///< Smallest UAV-centre distance [m].
  double ugv = 0.0;                                 ///< Smallest UGV-body distance [m].
  double tether = 0.0;                              ///< Smallest tether-joint distance [m].
  double t_uav = 0.0, t_ugv = 0.0, t_tether = 0.0;  ///< When they occur [s].
  std::vector<double> t;  ///< Times of the series [s] (the tether frames' times).
  std::vector<double> uav_series, ugv_series, tether_series;  ///< [m].
};

/// The run against its plan at one waypoint.
struct WaypointComparison {
  int index = 0;
  bool reached = false;
  double t_end = 0.0;           ///< When the waypoint was reached or missed [s]; NaN if never.
  double uav_error = 0.0;       ///< UAV distance to the waypoint then [m].
  double ugv_error = 0.0;       ///< UGV horizontal distance to the waypoint then [m].
  double uav_leg_max = 0.0;     ///< Largest UAV distance from the leg to this waypoint [m].
  double ugv_leg_max = 0.0;     ///< The same for the UGV, horizontal [m].
  double planned_length = 0.0;  ///< [m].
  double actual_length = 0.0;   ///< Deployed length then [m].
  double catenary_mean = 0.0;   ///< Recorded tether then against the planned catenary: mean [m].
  double catenary_max = 0.0;    ///< and largest joint distance [m].
};

/// The run against its plan.
struct PlanComparison {
  Statistics uav_cross_track;     ///< UAV distance from its current leg, over time [m].
  Statistics ugv_cross_track;     ///< UGV horizontal distance from its leg, over time [m].
  Statistics uav_waypoint_error;  ///< Over the ended waypoints [m].
  Statistics ugv_waypoint_error;  ///< Over the ended waypoints [m].
  Statistics length_error;        ///< |actual - planned| at the ended waypoints [m].
  Statistics length_tracking;     ///< |actual - winch target| over time [m].
  Statistics catenary_mean;       ///< Per ended waypoint: mean joint distance to the plan [m].
  Statistics catenary_max;        ///< Per ended waypoint: largest joint distance to the plan [m].
  std::vector<WaypointComparison> waypoints;
};

/// Tether tension over the run.
struct TensionMetrics {
  bool measured = false;
  double uav_min = 0.0, uav_max = 0.0;  ///< At the UAV attachment [N].
  double max = 0.0;                     ///< Anywhere on the hanging tether [N].
};

/// Every figure of one run.
struct Metrics {
  PaperMetrics paper;
  CatenaryErrorMetrics cat_error;
  ClearanceMetrics min_dist;
  PlanComparison plan;
  TensionMetrics tension;
  Validation validation;  ///< The verdict: did the run keep to what the plan was checked for.
  std::map<std::string, int> events;  ///< Event counts by kind (contacts, clamps, warnings...).
};

/// Computes every figure. `world` may be null (flat ground without obstacles): no clearances.
/// `sim_time` [s] is the run's simulated duration (the last recorded time when NaN).
Metrics ComputeMetrics(const Recording& recording,
                       const EvaluationSetup& setup,
                       const maps::World* world,
                       double sim_time);

}  // namespace marsupial::eval
