// Tensions at the ends of a planned catenary, and the UAV thrust they ask for.
#include "marsupial/planner/tether_load.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "marsupial/catenary/curve.hpp"
#include "marsupial/catenary/solver.hpp"
#include "marsupial/mission/tether_config.hpp"

namespace marsupial::planner {

TetherLoad PredictTetherLoad(const TetherState& state) {
  const catenary::Catenary shape =
      catenary::SolveCatenary({.p_WO = state.p_WO,
                               .p_WA = state.p_WA,
                               .length = std::max(state.length, 1e-6),
                               .weight_per_length = state.weight_per_length,
                               .ground_z = state.ground_z});
  TetherLoad load;
  load.tension_uav = shape.tension_A;
  load.tension_outlet = shape.tension_O;
  // The tangent at the UAV, from the last millimetre of the curve.
  const double ds = std::min(1e-3, 0.5 * shape.length);
  const Eigen::Vector3d before = catenary::PointAtArclength(shape, shape.length - ds);
  const Eigen::Vector3d tangent = (shape.p_WA - before).normalized();
  load.f_uav = -shape.tension_A * tangent;
  return load;
}

double ThrustNeeded(const TetherLoad& load, const UavLoadLimits& uav) {
  if (!std::isfinite(load.tension_uav)) return std::numeric_limits<double>::infinity();
  return (uav.mass * kGravity * Eigen::Vector3d::UnitZ() - load.f_uav).norm() +
         uav.mass * uav.max_accel;
}

double ThrustLimit(const UavLoadLimits& uav, double hanging_length) {
  return uav.thrust_headroom * (uav.mass + uav.linear_density * hanging_length) * kGravity;
}

TetherState WorstTensionState(const TetherState& state, const TrackingTolerances& tolerances) {
  TetherState worst = state;
  const Eigen::Vector3d chord = state.p_WA - state.p_WO;
  if (chord.norm() > 1e-9) worst.p_WA += tolerances.uav * chord.normalized();
  worst.length = state.length - tolerances.length;
  return worst;
}

}  // namespace marsupial::planner
