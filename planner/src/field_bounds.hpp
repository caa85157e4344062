// Lower bounds of a body's clearance from a distance field, refined where they matter.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "marsupial/maps/distance_field.hpp"

namespace marsupial::planner {

/// The most a trilinearly interpolated distance field can exceed the true distance: the node
/// values are exact and the distance is 1-Lipschitz, so the true distance is at least the
/// interpolant minus the longest node-to-point distance of a grid cell, sqrt(3) x resolution
/// (plus float round-off) [m].
double InterpolationSlack(const maps::DistanceField& field);

/// A lower bound of the distance [m] from the box of half extents `half` posed at X_WB to the
/// field's obstacles: each cell of the box lies in the ball through its corners, so its
/// clearance is at least d(centre) - slack - radius. Cells whose bound is below `needed` are
/// split until they are `finest` [m] across; the answer is the smallest bound when every cell
/// reaches `needed`, else the first bound below it that no split can raise.
double BoxClearanceBound(const maps::DistanceField& field,
                         const Eigen::Isometry3d& X_WB,
                         const Eigen::Vector3d& half,
                         double needed,
                         double finest,
                         double slack);

}  // namespace marsupial::planner
