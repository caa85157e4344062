// CatenaryProblem: a tether of given length and weight hanging between two points.
#pragma once

#include <optional>

#include <Eigen/Core>

namespace marsupial::catenary {

/// A tether hanging between the winch outlet O and the UAV attachment A, world frame W, z up.
struct CatenaryProblem {
  Eigen::Vector3d p_WO = Eigen::Vector3d::Zero();  ///< Winch outlet [m].
  Eigen::Vector3d p_WA = Eigen::Vector3d::Zero();  ///< UAV attachment [m].
  double length = 0.0;                             ///< Tether length between O and A [m], > 0.
  double weight_per_length = 0.654;                ///< [N/m], > 0; 0.01 kg per 0.15 m.
  /// Height of flat frictionless ground [m] on which the tether may lie; used only when both
  /// ends are at or above it.
  std::optional<double> ground_z = std::nullopt;
};

}  // namespace marsupial::catenary
