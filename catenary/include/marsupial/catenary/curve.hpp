// Points, samples and tensions along a solved tether.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "marsupial/catenary/catenary.hpp"

namespace marsupial::catenary {

/// The point at arclength s_from_O [m] from O (clamped to [0, length]), world frame.
Eigen::Vector3d PointAtArclength(const Catenary& catenary, double s_from_O);

/// n >= 2 points evenly spaced in arclength; the first is O and the last is A.
std::vector<Eigen::Vector3d> SamplePoints(const Catenary& catenary, int n);

/// Tension [N] at arclength s [m] from O (clamped to [0, length]); +inf when taut.
double TensionAtArclength(const Catenary& catenary, double s);

/// The point at arclength s [m] in the tether's vertical plane: (x along e_WH, z up) from O.
Eigen::Vector2d PlanarPointAtArclength(const Catenary& catenary, double s);

}  // namespace marsupial::catenary
