// Validation: whether a run kept to what its plan was checked for, with the figures that decide.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "marsupial/eval/recording.hpp"
#include "marsupial/eval/statistics.hpp"

namespace marsupial::maps {
struct World;
}  // namespace marsupial::maps

namespace marsupial::eval {

struct EvaluationSetup;
struct PaperMetrics;
struct PlanComparison;

/// Clearances above this are reported as this value [m] (as verify does).
inline constexpr double kValidationSearchCap = 0.8;

/// The simulated minimum clearance of one body against the obstacles.
struct BodyClearance {
  double min_m = std::numeric_limits<double>::infinity();  ///< Exact voxel distance [m].
  double required_m = 0.0;                                 ///< [m].
  double t_s = std::numeric_limits<double>::quiet_NaN();   ///< When it occurs [s].
};

/// Clearances of the UAV centre, the UGV body (verify's box) and the tether (every recorded joint
/// off the drum, those resting on the ground included, as a polyline).
struct ValidationClearances {
  bool measured = false;  ///< False without a map.
  BodyClearance uav, ugv, tether;
};

/// Contact episodes of one body with obstacles: runs of consecutive measured states in contact.
struct ContactEpisodes {
  int count = 0;
  double first_t_s = std::numeric_limits<double>::quiet_NaN();  ///< Start of the first [s].
  double duration_s = 0.0;                                      ///< Time in contact [s].
};

struct Contacts {
  ContactEpisodes uav, ugv, tether;
};

/// Errors against the plan's time law at equal times, or at the waypoint ends for a plan
/// without times (then reported, not judged).
struct Tracking {
  bool timed = false;           ///< Against the time law (judged) or at waypoint ends (not).
  Statistics uav, ugv, length;  ///< UAV 3D, UGV horizontal, |deployed - planned| length [m].
  /// When each largest error occurs [s] (NaN at waypoint ends).
  double uav_max_t_s = std::numeric_limits<double>::quiet_NaN();
  double ugv_max_t_s = std::numeric_limits<double>::quiet_NaN();
  double length_max_t_s = std::numeric_limits<double>::quiet_NaN();
  double uav_limit_m = 0.0, ugv_limit_m = 0.0, length_limit_m = 0.0;
};

/// Per tether frame, the hanging joints (not resting on the ground) against the planned catenary
/// at that time and against the catenary through the simulated ends with the simulated length.
struct CatenaryDeviation {
  Statistics planned_mean, planned_max;            ///< Over frames, of per-frame mean, max [m].
  Statistics through_ends_mean, through_ends_max;  ///< The same through the simulated ends [m].
  std::vector<double> t;                           ///< Times of the measured frames [s].
  std::vector<double> planned_series, through_ends_series;  ///< Per-frame max [m].
};

/// Tension at the UAV attachment, simulated against the planned catenary's.
struct TensionComparison {
  bool measured = false;                                      ///< Tensions were recorded.
  bool planned = false;                                       ///< The plan predicts some.
  Statistics relative_error;                                  ///< |simulated / planned - 1|.
  double max_n = std::numeric_limits<double>::quiet_NaN();    ///< Simulated maximum [N].
  double t_max_s = std::numeric_limits<double>::quiet_NaN();  ///< When [s].
  std::optional<double> limit_n{};                            ///< tether.max_tension [N].
  std::vector<double> t, simulated_n, planned_n;              ///< Series [s], [N]; NaN: none.
};

/// The verdict and the figures it rests on.
struct Validation {
  bool validated = false;
  std::vector<std::string> reasons;  ///< Why not, one line each with its numbers.
  double law_start_s = 0.0;          ///< Recorded time of the time law's time 0 [s].
  ValidationClearances clearance;
  Contacts contacts;
  Tracking tracking;
  CatenaryDeviation catenary_deviation;
  TensionComparison tension_uav;
};

/// Judges a recorded run. Validated when every target is reached, no body has a contact episode
/// with an obstacle, each clearance is at least its required one less eval.clearance_slack, the
/// tracking errors of a timed plan stay within their limits and the tension at the UAV within
/// tether.max_tension where set. `world` null: flat ground without obstacles (no clearance, no
/// contact). `plan` holds the waypoint-end errors used for a plan without times.
Validation ValidateRun(const Recording& recording,
                       const EvaluationSetup& setup,
                       const maps::World* world,
                       const PaperMetrics& paper,
                       const PlanComparison& plan);

/// Marks `validation` not validated when the simulation did not complete (`status` from
/// summary.json, `message` its reason).
void AddSimulationStatus(const std::string& status,
                         const std::string& message,
                         Validation* validation);

}  // namespace marsupial::eval
