// The "hanging" scene's start shape: joints at equal arc length along the catenary of length
// n * element from the outlet p_WO to a UAV at 45 degrees elevation, the tether 20 % longer than
// their distance.
#pragma once

#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "marsupial/catenary/curve.hpp"
#include "marsupial/catenary/solver.hpp"

namespace marsupial::bench {

inline std::vector<Eigen::Vector3d> HangingCatenaryJoints(int n,
                                                          double element,
                                                          const Eigen::Vector3d& p_WO) {
  const double length = n * element;
  const double leg = length / 1.2 * std::sqrt(0.5);
  catenary::CatenaryProblem problem;
  problem.p_WO = p_WO;
  problem.p_WA = p_WO + Eigen::Vector3d(leg, 0.0, leg);
  problem.length = length;
  const catenary::Catenary curve = catenary::SolveCatenary(problem);
  std::vector<Eigen::Vector3d> joints;
  joints.reserve(static_cast<std::size_t>(n) + 1);
  for (int j = 0; j <= n; ++j) joints.push_back(catenary::PointAtArclength(curve, j * element));
  return joints;
}

}  // namespace marsupial::bench
