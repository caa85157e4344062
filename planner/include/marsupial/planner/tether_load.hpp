// TetherLoad: the tensions a planned catenary predicts and the thrust the UAV needs to hold it.
#pragma once

#include <Eigen/Core>

#include "marsupial/planner/robust_tether.hpp"

namespace marsupial::planner {

/// What a hanging tether asks of its ends.
struct TetherLoad {
  double tension_uav = 0.0;     ///< Tension at the UAV [N]; +inf when taut.
  double tension_outlet = 0.0;  ///< Tension at the outlet [N]; +inf when taut.
  /// Force of the tether on the UAV [N]: tension_uav along the curve's tangent at the UAV,
  /// pointing back along the tether.
  Eigen::Vector3d f_uav = Eigen::Vector3d::Zero();
};

/// The loads of the catenary of `state` (catenary::SolveCatenary).
TetherLoad PredictTetherLoad(const TetherState& state);

/// The UAV's limits that bound what its tether may load it with.
struct UavLoadLimits {
  double mass = 1.5;             ///< [kg], > 0.
  double max_accel = 1.0;        ///< [m/s^2], >= 0.
  double thrust_headroom = 2.0;  ///< Thrust limit over the weight of UAV and hanging tether, > 1.
  double linear_density = 0.01 / 0.15;  ///< Tether mass per length [kg/m].
  /// Share of the thrust limit a plan may use.
  double thrust_share = 0.8;
};

/// Thrust the UAV needs to hold the tether and still accelerate at max_accel [N]:
/// ‖m g ẑ − f_uav‖ + m a_max.
double ThrustNeeded(const TetherLoad& load, const UavLoadLimits& uav);

/// The simulator's thrust limit for a hanging length [m]: headroom × (m + ρ L) g [N].
double ThrustLimit(const UavLoadLimits& uav, double hanging_length);

/// The state over the tracking tolerances where the tension at the UAV is largest: the shortest
/// length, the UAV displaced outwards along the chord (the planned state without tolerances).
TetherState WorstTensionState(const TetherState& state, const TrackingTolerances& tolerances);

}  // namespace marsupial::planner
