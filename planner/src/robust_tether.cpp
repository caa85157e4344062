// The tether displacement bound over the tracking tolerances, from sampled displaced states.
#include "marsupial/planner/robust_tether.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>

#include <Eigen/Geometry>

#include "marsupial/catenary/curve.hpp"
#include "marsupial/catenary/solver.hpp"

namespace marsupial::planner {
namespace {

catenary::Catenary Shape(const TetherState& s, const Eigen::Vector3d& p_WA, double length) {
  return catenary::SolveCatenary({.p_WO = s.p_WO,
                                  .p_WA = p_WA,
                                  .length = std::max(length, 1e-6),
                                  .weight_per_length = s.weight_per_length,
                                  .ground_z = s.ground_z});
}

// The chord axis and two axes across it (horizontal, then the third).
std::array<Eigen::Vector3d, 3> ChordFrame(const Eigen::Vector3d& p_WO,
                                          const Eigen::Vector3d& p_WA) {
  const Eigen::Vector3d chord = p_WA - p_WO;
  const Eigen::Vector3d e_c = chord.norm() > 1e-9 ? chord.normalized() : Eigen::Vector3d::UnitZ();
  Eigen::Vector3d e_h = Eigen::Vector3d::UnitZ().cross(e_c);
  e_h = e_h.norm() > 1e-9 ? e_h.normalized() : Eigen::Vector3d::UnitX();
  return {e_c, e_h, e_c.cross(e_h)};
}

}  // namespace

std::vector<double> TetherDisplacementBound(const TetherState& state,
                                            const TrackingTolerances& tolerances,
                                            const std::vector<double>& fractions) {
  assert(tolerances.uav >= 0.0 && tolerances.length >= 0.0);
  const catenary::Catenary nominal = Shape(state, state.p_WA, state.length);
  std::vector<Eigen::Vector3d> planned(fractions.size());
  for (std::size_t k = 0; k < fractions.size(); ++k)
    planned[k] = catenary::PointAtArclength(nominal, fractions[k] * nominal.length);
  std::vector<double> largest(fractions.size(), 0.0);
  const auto add = [&](const Eigen::Vector3d& p_WA, double length) {
    const catenary::Catenary shape = Shape(state, p_WA, length);
    for (std::size_t k = 0; k < fractions.size(); ++k) {
      const Eigen::Vector3d p = catenary::PointAtArclength(shape, fractions[k] * shape.length);
      largest[k] = std::max(largest[k], (p - planned[k]).norm());
    }
  };
  const std::array<Eigen::Vector3d, 3> axes = ChordFrame(state.p_WO, state.p_WA);
  const double r = tolerances.uav;
  const double delta = tolerances.length;
  for (const double dl : {-delta, 0.0, delta}) {
    if (dl != 0.0) add(state.p_WA, state.length + dl);
    if (r == 0.0) continue;
    for (const Eigen::Vector3d& e : axes) {
      add(state.p_WA + r * e, state.length + dl);
      add(state.p_WA - r * e, state.length + dl);
    }
  }
  for (double& d : largest) d = kDisplacementFactor * d + kDisplacementSlack;
  return largest;
}

std::vector<double> TetherDisplacementBound(const TetherState& state,
                                            const TrackingTolerances& tolerances,
                                            int count) {
  assert(count >= 2);
  // Measured at up to kBoundFractions fractions; a point between two of them takes the larger.
  const int measured = std::min(count, kBoundFractions);
  std::vector<double> fractions(measured);
  for (int k = 0; k < measured; ++k) fractions[k] = static_cast<double>(k) / (measured - 1);
  std::vector<double> coarse = TetherDisplacementBound(state, tolerances, fractions);
  if (measured == count) return coarse;
  std::vector<double> bound(count);
  for (int k = 0; k < count; ++k) {
    const double at = static_cast<double>(k) / (count - 1) * (measured - 1);
    const int below = std::min(static_cast<int>(std::floor(at)), measured - 2);
    bound[k] = at == below ? coarse[below] : std::max(coarse[below], coarse[below + 1]);
  }
  return bound;
}

double RobustSlack(const TetherState& state, const TrackingTolerances& tolerances) {
  return state.length - tolerances.length - ((state.p_WA - state.p_WO).norm() + tolerances.uav);
}

}  // namespace marsupial::planner
