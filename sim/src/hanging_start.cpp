// The simulator's start shape for an airborne UAV: the tether's static catenary.
#include "marsupial/sim/hanging_start.hpp"

#include <algorithm>
#include <cmath>

#include "marsupial/catenary/curve.hpp"
#include "marsupial/catenary/solver.hpp"
#include "marsupial/mission/tether_config.hpp"

namespace marsupial::sim {

std::optional<HangingStart> CatenaryStart(const TetherLayout& layout,
                                          double linear_density,
                                          const Eigen::Vector3d& p_WA,
                                          const Eigen::Vector3d& p_WO,
                                          double length,
                                          std::optional<double> ground_z) {
  if (length <= (p_WA - p_WO).norm() + 1e-9) return std::nullopt;
  catenary::CatenaryProblem problem;
  problem.p_WO = p_WO;
  problem.p_WA = p_WA;
  problem.length = length;
  problem.weight_per_length = linear_density * kGravity;
  problem.ground_z = ground_z;
  const catenary::Catenary curve = catenary::SolveCatenary(problem);
  if (curve.status == catenary::CatenaryStatus::kTaut || !std::isfinite(curve.tension_A)) {
    return std::nullopt;
  }
  HangingStart start;
  const int last = layout.LastHangingJoint(length);
  // Joint k + 1 is where the curve leaves the sphere of the element's length about joint k
  // (arc lengths from the UAV): chords equal the element lengths, the last element to the
  // outlet takes the few micrometres the chords cut off the curve.
  auto at = [&](double s_from_uav) {
    return catenary::PointAtArclength(curve, length - s_from_uav);
  };
  start.p_W_joints.push_back(p_WA);
  double s = 0.0;
  for (int k = 1; k <= last; ++k) {
    const double l = layout.element_lengths[k - 1];
    const Eigen::Vector3d& from = start.p_W_joints.back();
    double lo = s + l;
    double hi = std::min(length, s + 2.0 * l);
    // A curve that stays within the sphere folds back (a tether piled on the ground).
    if ((at(hi) - from).norm() < l) return std::nullopt;
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (lo + hi);
      ((at(mid) - from).norm() < l ? lo : hi) = mid;
    }
    s = hi;
    start.p_W_joints.push_back(at(s));
  }
  // A last element the chords have eaten up: no start at rest of this length here.
  if ((start.p_W_joints.back() - p_WO).norm() < 1e-6) return std::nullopt;
  start.p_W_joints.push_back(p_WO);
  // The pull acts along the tether's tangent at the UAV, towards the outlet.
  const double ds = std::min(1e-4, 0.5 * length);
  const Eigen::Vector3d tangent = catenary::PointAtArclength(curve, length - ds) - p_WA;
  if (tangent.norm() > 0.0) start.f_W_uav = curve.tension_A * tangent.normalized();
  for (const Eigen::Vector3d& p : start.p_W_joints) {
    if (!p.allFinite()) return std::nullopt;
  }
  return start;
}

}  // namespace marsupial::sim
