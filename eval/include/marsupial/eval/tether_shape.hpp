// How far a recorded tether is from the catenary through its ends, and from a planned catenary.
#pragma once

#include <optional>
#include <span>

#include <Eigen/Core>

#include "marsupial/catenary/catenary.hpp"

namespace marsupial::eval {

/// How the shape of a recorded tether is measured.
struct TetherShapeOptions {
  double weight_per_length = 0.654;  ///< Of the tether [N/m], > 0.
  /// The paper-compatible figure leaves out joints this near the outlet [m], >= 0.
  double outlet_exclusion = 0.25;
  int samples = 100;  ///< Curve samples of the paper-compatible figure, >= 2.
  /// Flat ground the catenary may rest on [m]; none: the curve hangs freely.
  std::optional<double> ground_z;
};

/// The shape error of one recorded tether against the catenary through its two ends with its
/// current hanging length (the polyline length of the hanging joints).
struct TetherShapeError {
  bool valid = false;   ///< False when fewer than three hanging joints were recorded.
  double length = 0.0;  ///< Hanging length [m].
  catenary::CatenaryStatus status = catenary::CatenaryStatus::kSlack;
  double mean_perpendicular = 0.0;  ///< Mean exact distance of the interior joints [m].
  double max_perpendicular = 0.0;   ///< Largest exact distance of an interior joint [m].
  /// The reference paper's figure: mean distance of the interior joints farther than
  /// outlet_exclusion from the outlet to the nearest of `samples` curve samples [m].
  double nearest_sample = 0.0;
};

/// Measures one recorded tether. `hanging` runs from the UAV attachment (first) to the outlet
/// (last), as the recorded joints do.
TetherShapeError MeasureTetherShape(std::span<const Eigen::Vector3d> hanging,
                                    const TetherShapeOptions& options = {});

/// Distances of points to a given curve (a planned catenary).
struct CurveDeviation {
  double mean = 0.0;  ///< Mean exact distance [m]; 0 for no points.
  double max = 0.0;   ///< Largest exact distance [m]; 0 for no points.
};

/// Exact distances of `points` to `curve`.
CurveDeviation MeasureCurveDeviation(const catenary::Catenary& curve,
                                     std::span<const Eigen::Vector3d> points);

}  // namespace marsupial::eval
