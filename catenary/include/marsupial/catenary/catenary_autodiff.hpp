// Catenary formulas templated on the scalar type, usable with Ceres Jets (autodiff) and double.
#pragma once

#include <cmath>

#include <Eigen/Core>

#include "marsupial/catenary/catenary.hpp"

namespace marsupial::catenary {

/// Below this value of A = h/(2a) the functions of A use their Taylor series.
inline constexpr double kSeriesLimit = 0.1;

/// ln(sinh(A)/A) for A >= 0, accurate in absolute and (for small A) relative terms.
template <typename T>
T LogSinhcOf(const T& A) {
  using std::expm1;
  using std::log;
  if (A < kSeriesLimit) {
    // ln(sinh x / x) = sum 2^(2n) B_2n / (2n (2n)!) x^(2n).
    const T A2 = A * A;
    return A2 *
           (1.0 / 6.0 + A2 * (-1.0 / 180.0 +
                              A2 * (1.0 / 2835.0 + A2 * (-1.0 / 37800.0 + A2 * (1.0 / 467775.0)))));
  }
  // sinh(A) / A = (1 - exp(-2A)) / (2A) * exp(A).
  return A + log(-expm1(-2.0 * A) / (2.0 * A));
}

/// d/dA ln(sinh(A)/A) = coth(A) - 1/A.
template <typename T>
T LogSinhcSlope(const T& A) {
  using std::expm1;
  if (A < kSeriesLimit) {
    const T A2 = A * A;
    return A *
           (1.0 / 3.0 +
            A2 * (-1.0 / 45.0 + A2 * (2.0 / 945.0 + A2 * (-1.0 / 4725.0 + A2 * (2.0 / 93555.0)))));
  }
  const T em = expm1(-2.0 * A);
  return (2.0 + em) / (-em) - 1.0 / A;
}

/// A first guess for the root A of sinh(A)/A = 1 + r_minus_1 (r_minus_1 > 0).
template <typename T>
T SinhcStart(const T& r_minus_1) {
  using std::log;
  using std::sqrt;
  if (r_minus_1 < 2.0) {
    const T q = 1.2 * r_minus_1;
    return sqrt(10.0 * q / (sqrt(1.0 + q) + 1.0));
  }
  const T two_r = 2.0 * (1.0 + r_minus_1);
  return log(two_r) + log(log(two_r));
}

/// The root A > 0 of sinh(A)/A = 1 + r_minus_1 by a fixed number of Newton steps on
/// ln(sinh A / A) = ln r (convex in A, so the iteration cannot diverge).
template <typename T>
T SolveSinhc(const T& r_minus_1, int iterations = 7) {
  using std::log1p;
  const T log_r = log1p(r_minus_1);
  T A = SinhcStart(r_minus_1);
  for (int i = 0; i < iterations; ++i) {
    A = A - (LogSinhcOf(A) - log_r) / LogSinhcSlope(A);
  }
  return A;
}

/// r - 1 = sqrt(L^2 - v^2)/h - 1 without cancellation; d = sqrt(h^2 + v^2), L > d, h > 0.
template <typename T>
T SinhcRatioMinusOne(const T& h, const T& v, const T& d, const T& L) {
  using std::sqrt;
  return (L - d) * (L + d) / (h * (sqrt((L - v) * (L + v)) + h));
}

/// asinh(x), written with functions every autodiff scalar provides.
template <typename T>
T AsinhOf(const T& x) {
  using std::log1p;
  using std::sqrt;
  if (x < 0.0) return -AsinhOf(T(-x));
  return log1p(x + x * x / (1.0 + sqrt(1.0 + x * x)));
}

/// atanh(v / L) for |v| < L.
template <typename T>
T AtanhRatio(const T& v, const T& L) {
  using std::log1p;
  return 0.5 * log1p(2.0 * v / (L - v));
}

/// The catenary parameter a [m] of a tether of length L over horizontal span h and rise v,
/// valid for L > sqrt(h^2 + v^2) and h > 0.
template <typename T>
T CatenaryParameter(const T& h, const T& v, const T& L, int iterations = 7) {
  using std::sqrt;
  const T d = sqrt(h * h + v * v);
  return h / (2.0 * SolveSinhc(SinhcRatioMinusOne(h, v, d, L), iterations));
}

/// Point at `fraction` (0..1) of the arclength from O, in the vertical plane through O and A:
/// (x along the horizontal from O toward A, z up), both measured from O. h >= 0, L > 0. A taut
/// tether (L <= distance) is the straight chord; a vertical one (h <= kVerticalSpanRatio L) two
/// straight strands meeting at its lowest point. Ground contact is not modelled here.
template <typename T>
Eigen::Matrix<T, 2, 1> PlanarPointAtFraction(
    const T& h, const T& v, const T& L, double fraction, int iterations = 7) {
  using std::sinh;
  using std::sqrt;
  const T d = sqrt(h * h + v * v);
  const T s = fraction * L;
  if (L <= d) return Eigen::Matrix<T, 2, 1>(fraction * h, fraction * v);
  if (h <= kVerticalSpanRatio * L) {
    const T down = 0.5 * (L - v);  // strand from O down to the lowest point
    if (s <= down) return Eigen::Matrix<T, 2, 1>(0.5 * h * s / down, -s);
    return Eigen::Matrix<T, 2, 1>(0.5 * h + 0.5 * h * (s - down) / (L - down), s - 2.0 * down);
  }
  const T A = SolveSinhc(SinhcRatioMinusOne(h, v, d, L), iterations);
  const T a = h / (2.0 * A);
  const T u_O = AtanhRatio(v, L) - A;
  const T sigma_O = a * sinh(u_O);  // signed arclength of O from the vertex
  const T sigma = sigma_O + s;
  const T y_O = sqrt(a * a + sigma_O * sigma_O);
  const T y = sqrt(a * a + sigma * sigma);
  // Angle travelled from O, without cancellation when both points lie on one side of the vertex.
  T delta;
  if (sigma * sigma_O > 0.0) {
    delta = AsinhOf(T(s * (sigma + sigma_O) / (sigma * y_O + sigma_O * y)));
  } else {
    delta = AsinhOf(T(sigma / a)) - u_O;
  }
  return Eigen::Matrix<T, 2, 1>(a * delta, s * (sigma + sigma_O) / (y + y_O));
}

/// Point at `fraction` (0..1) of the arclength from O of a tether of length L hanging from
/// p_WO to p_WA (world frame, z up) [m].
template <typename T>
Eigen::Matrix<T, 3, 1> CatenaryPointAtFraction(const Eigen::Matrix<T, 3, 1>& p_WO,
                                               const Eigen::Matrix<T, 3, 1>& p_WA,
                                               const T& L,
                                               double fraction,
                                               int iterations = 7) {
  using std::sqrt;
  const T dx = p_WA.x() - p_WO.x();
  const T dy = p_WA.y() - p_WO.y();
  const T h2 = dx * dx + dy * dy;
  const T v = p_WA.z() - p_WO.z();
  const T h = h2 > 0.0 ? T(sqrt(h2)) : T(0.0);
  const Eigen::Matrix<T, 2, 1> q = PlanarPointAtFraction(h, v, L, fraction, iterations);
  if (!(h > 0.0)) return Eigen::Matrix<T, 3, 1>(p_WO.x(), p_WO.y(), p_WO.z() + q.y());
  const T scale = q.x() / h;
  return Eigen::Matrix<T, 3, 1>(p_WO.x() + scale * dx, p_WO.y() + scale * dy, p_WO.z() + q.y());
}

}  // namespace marsupial::catenary
