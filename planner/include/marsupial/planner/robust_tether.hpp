// Robust tether lengths: how far a planned catenary can move within the tracking tolerances.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

namespace marsupial::planner {

/// The states execution may produce around a planned one: the UAV anywhere in the ball of radius
/// `uav` around its planned point, the length anywhere in [L - length, L + length].
struct TrackingTolerances {
  double uav = 0.1;      ///< [m], >= 0.
  double length = 0.05;  ///< [m], >= 0.
};

/// The tether of one planned state.
struct TetherState {
  Eigen::Vector3d p_WO = Eigen::Vector3d::Zero();  ///< Winch outlet [m].
  Eigen::Vector3d p_WA = Eigen::Vector3d::Zero();  ///< UAV [m].
  double length = 0.0;                             ///< Planned length [m], > 0.
  double weight_per_length = 0.654;                ///< [N/m].
  std::optional<double> ground_z{};                ///< The tether may rest on the ground here.
};

/// Measured bound, per point, on how far the tether moves within the tolerances. The points are
/// the planned catenary's at arclength fractions `fractions` (in [0, 1]); the bound at a point is
/// kDisplacementFactor times the largest distance between it and the point at the same fraction
/// of the catenaries of 20 displaced states (the UAV at the ball's 6 poles along the chord and
/// two axes across it, and at its centre, each at L - δ, L, L + δ), plus kDisplacementSlack.
/// The distance field being 1-Lipschitz, a point of a displaced tether is then at least
/// d(planned point) - bound from the obstacles (docs/planner.md, "Robust lengths").
std::vector<double> TetherDisplacementBound(const TetherState& state,
                                            const TrackingTolerances& tolerances,
                                            const std::vector<double>& fractions);

/// The same at `count` >= 2 fractions evenly spaced from 0 to 1 (catenary::SamplePoints's),
/// measured at kBoundFractions of them at most: a point between two measured fractions takes
/// the larger of their bounds.
std::vector<double> TetherDisplacementBound(const TetherState& state,
                                            const TrackingTolerances& tolerances,
                                            int count);

/// Smallest slack over the tolerances: (L - δ) minus the largest straight distance
/// |A - O| + r_uav [m]; the tether is not taut anywhere in them when it is >= 0.
double RobustSlack(const TetherState& state, const TrackingTolerances& tolerances);

/// Safety factor and slack of the bound: the displaced samples miss states between them.
inline constexpr double kDisplacementFactor = 1.25;
inline constexpr double kDisplacementSlack = 0.005;  ///< [m].
inline constexpr int kBoundFractions = 33;

}  // namespace marsupial::planner
