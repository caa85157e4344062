// Exact point-to-tether distance and the tether-shape error metrics.
#pragma once

#include <span>

#include <Eigen/Core>

#include "marsupial/catenary/catenary.hpp"

namespace marsupial::catenary {

/// The point of the curve closest to a query point.
struct CurvePoint {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< World frame [m].
  double arclength = 0.0;                           ///< From O [m].
  double distance = 0.0;                            ///< To the query point [m].
};

/// The exact closest point of the curve to p_W (global minimum over the whole curve).
CurvePoint ClosestPoint(const Catenary& catenary, const Eigen::Vector3d& p_W);

/// Mean exact distance [m] of `points` to the curve; 0 for no points.
double MeanPerpendicularError(const Catenary& catenary, std::span<const Eigen::Vector3d> points);

/// The reference paper's metric: mean distance [m] of `points` to the nearest of `samples`
/// (>= 2) points evenly spaced in arclength along the curve; 0 for no points.
double NearestSampleError(const Catenary& catenary,
                          std::span<const Eigen::Vector3d> points,
                          int samples = 100);

}  // namespace marsupial::catenary
