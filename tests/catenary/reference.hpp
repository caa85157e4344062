// Test-only reference tools: adaptive Gauss-Kronrod quadrature and the catenary in x form.
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <random>

#include <Eigen/Core>

#include "marsupial/catenary/catenary.hpp"
#include "marsupial/catenary/problem.hpp"

namespace marsupial::catenary::testing {

/// Adaptive Gauss-Kronrod (7, 15) quadrature of f over [lo, hi] to an absolute tolerance.
inline double Integrate(
    const std::function<double(double)>& f, double lo, double hi, double tolerance, int depth = 0) {
  static constexpr double kNodes[8] = {0.991455371120812639,
                                       0.949107912342758525,
                                       0.864864423359769073,
                                       0.741531185599394440,
                                       0.586087235467691130,
                                       0.405845151377397167,
                                       0.207784955007898468,
                                       0.0};
  static constexpr double kKronrod[8] = {0.022935322010529225,
                                         0.063092092629978553,
                                         0.104790010322250184,
                                         0.140653259715525919,
                                         0.169004726639267903,
                                         0.190350578064785410,
                                         0.204432940075298892,
                                         0.209482141084727828};
  static constexpr double kGauss[4] = {
      0.129484966168869693, 0.279705391489276668, 0.381830050505118945, 0.417959183673469388};
  const double mid = 0.5 * (lo + hi);
  const double half = 0.5 * (hi - lo);
  double kronrod = kKronrod[7] * f(mid);
  double gauss = kGauss[3] * f(mid);
  for (int i = 0; i < 7; ++i) {
    const double sum = f(mid - half * kNodes[i]) + f(mid + half * kNodes[i]);
    kronrod += kKronrod[i] * sum;
    if (i % 2 == 1) gauss += kGauss[i / 2] * sum;
  }
  kronrod *= half;
  gauss *= half;
  if (std::abs(kronrod - gauss) <= tolerance || depth >= 40) return kronrod;
  return Integrate(f, lo, mid, 0.5 * tolerance, depth + 1) +
         Integrate(f, mid, hi, 0.5 * tolerance, depth + 1);
}

/// A catenary arc written as z(x) = a cosh((x - x_vertex) / a) + c in the tether's plane.
struct XFormArc {
  double a = 0.0;
  double x_vertex = 0.0;
  double c = 0.0;
  double Height(double x) const { return a * std::cosh((x - x_vertex) / a) + c; }
  /// sqrt(1 + z'(x)^2).
  double Speed(double x) const {
    const double slope = std::sinh((x - x_vertex) / a);
    return std::sqrt(1.0 + slope * slope);
  }
  /// Arclength between x0 and x1 by quadrature (never by the closed form).
  double ArcLength(double x0, double x1, double tolerance) const {
    return Integrate([this](double x) { return Speed(x); }, x0, x1, tolerance);
  }
};

/// The x-form of an arc piece, anchored so that it passes through the piece's start.
inline XFormArc XFormOf(const CurvePiece& arc) {
  XFormArc f;
  f.a = arc.a;
  f.x_vertex = arc.start.x() - arc.a * arc.u_start;
  f.c = arc.start.y() - arc.a * std::cosh(arc.u_start);
  return f;
}

/// Random anchor pairs and lengths: spans log-uniform in [0.1, 50] m, any direction, slack
/// ratios L/d = 1 + 10^U(-6, log10 2).
class ProblemSweep {
 public:
  explicit ProblemSweep(std::uint64_t seed) : random_(seed) {}

  CatenaryProblem Next() {
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::normal_distribution<double> normal(0.0, 1.0);
    Eigen::Vector3d direction(normal(random_), normal(random_), normal(random_));
    direction.normalize();
    const double distance = 0.1 * std::pow(500.0, unit(random_));
    const double excess = std::pow(10.0, -6.0 + unit(random_) * (6.0 + std::log10(2.0)));
    CatenaryProblem problem;
    problem.p_WO = Eigen::Vector3d(
        20.0 * unit(random_) - 10.0, 20.0 * unit(random_) - 10.0, 10.0 * unit(random_));
    problem.p_WA = problem.p_WO + distance * direction;
    problem.length = distance * (1.0 + excess);
    problem.weight_per_length = 0.1 + 2.0 * unit(random_);
    return problem;
  }

 private:
  std::mt19937_64 random_;
};

}  // namespace marsupial::catenary::testing
