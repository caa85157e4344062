// Catenary formulas templated on the scalar type, usable with Ceres Jets (autodiff) and double.
#pragma once

#include <cmath>

#include <Eigen/Core>

#include "marsupial/catenary/catenary.hpp"

namespace marsupial::catenary {

/// Below this value of alpha = h/(2a) (the notes' A) the functions of alpha use their Taylor
/// series.
inline constexpr double kSeriesLimit = 0.1;

/// ln(sinh(alpha)/alpha) for alpha >= 0, accurate in absolute and (for small alpha) relative terms.
template <typename T>
T LogSinhcOf(const T& alpha) {
  using std::expm1;
  using std::log;
  if (alpha < kSeriesLimit) {
    // ln(sinh x / x) = sum 2^(2n) B_2n / (2n (2n)!) x^(2n).
    const T alpha2 = alpha * alpha;
    return alpha2 * (1.0 / 6.0 +
                     alpha2 * (-1.0 / 180.0 +
                               alpha2 * (1.0 / 2835.0 +
                                         alpha2 * (-1.0 / 37800.0 + alpha2 * (1.0 / 467775.0)))));
  }
  // sinh(alpha) / alpha = (1 - exp(-2 alpha)) / (2 alpha) * exp(alpha).
  return alpha + log(-expm1(-2.0 * alpha) / (2.0 * alpha));
}

/// d/dalpha ln(sinh(alpha)/alpha) = coth(alpha) - 1/alpha.
template <typename T>
T LogSinhcSlope(const T& alpha) {
  using std::expm1;
  if (alpha < kSeriesLimit) {
    const T alpha2 = alpha * alpha;
    return alpha *
           (1.0 / 3.0 +
            alpha2 * (-1.0 / 45.0 + alpha2 * (2.0 / 945.0 + alpha2 * (-1.0 / 4725.0 +
                                                                      alpha2 * (2.0 / 93555.0)))));
  }
  const T em = expm1(-2.0 * alpha);
  return (2.0 + em) / (-em) - 1.0 / alpha;
}

/// A first guess for the root alpha of sinh(alpha)/alpha = 1 + r_minus_1 (r_minus_1 > 0).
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

/// The root alpha > 0 of sinh(alpha)/alpha = 1 + r_minus_1 by a fixed number of Newton steps on
/// ln(sinh alpha / alpha) = ln r (convex in alpha, so the iteration cannot diverge).
template <typename T>
T SolveSinhc(const T& r_minus_1, int iterations = 6) {
  using std::log1p;
  const T log_r = log1p(r_minus_1);
  T alpha = SinhcStart(r_minus_1);
  for (int i = 0; i < iterations; ++i) {
    alpha = alpha - (LogSinhcOf(alpha) - log_r) / LogSinhcSlope(alpha);
  }
  return alpha;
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
T CatenaryParameter(const T& h, const T& v, const T& L, int iterations = 6) {
  using std::sqrt;
  const T d = sqrt(h * h + v * v);
  return h / (2.0 * SolveSinhc(SinhcRatioMinusOne(h, v, d, L), iterations));
}

/// A tether of length L over horizontal span h >= 0 and rise v, L > 0, solved once for any
/// number of points along it. Points lie in the vertical plane through O and A: (x along the
/// horizontal from O toward A, z up), both measured from O. A taut tether (L <= distance) is the
/// straight chord; a vertical one (h <= kVerticalSpanRatio L) two straight strands meeting at its
/// lowest point. Ground contact is not modelled here.
template <typename T>
class PlanarCatenaryCurve {
 public:
  PlanarCatenaryCurve(const T& h, const T& v, const T& L, int iterations = 6)
      : h_(h), v_(v), L_(L) {
    using std::sinh;
    using std::sqrt;
    const T d = sqrt(h * h + v * v);
    if (L <= d) {
      shape_ = Shape::kChord;
      return;
    }
    if (h <= kVerticalSpanRatio * L) {
      shape_ = Shape::kVertical;
      down_ = 0.5 * (L - v);  // strand from O down to the lowest point
      return;
    }
    shape_ = Shape::kCatenary;
    const T alpha = SolveSinhc(SinhcRatioMinusOne(h, v, d, L), iterations);
    a_ = h / (2.0 * alpha);
    u_outlet_ = AtanhRatio(v, L) - alpha;
    sigma_outlet_ = a_ * sinh(u_outlet_);  // signed arclength of O from the vertex
    y_outlet_ = sqrt(a_ * a_ + sigma_outlet_ * sigma_outlet_);
  }

  /// Point at `fraction` (0..1) of the arclength from O [m].
  Eigen::Matrix<T, 2, 1> PointAt(double fraction) const {
    using std::sqrt;
    const T s = fraction * L_;
    if (shape_ == Shape::kChord) return Eigen::Matrix<T, 2, 1>(fraction * h_, fraction * v_);
    if (shape_ == Shape::kVertical) {
      if (s <= down_) return Eigen::Matrix<T, 2, 1>(0.5 * h_ * s / down_, -s);
      return Eigen::Matrix<T, 2, 1>(0.5 * h_ + 0.5 * h_ * (s - down_) / (L_ - down_),
                                    s - 2.0 * down_);
    }
    const T sigma = sigma_outlet_ + s;
    const T y = sqrt(a_ * a_ + sigma * sigma);
    // Angle travelled from O, without cancellation when both points lie on one side of the vertex.
    T delta;
    if (sigma * sigma_outlet_ > 0.0) {
      delta = AsinhOf(T(s * (sigma + sigma_outlet_) / (sigma * y_outlet_ + sigma_outlet_ * y)));
    } else {
      delta = AsinhOf(T(sigma / a_)) - u_outlet_;
    }
    return Eigen::Matrix<T, 2, 1>(a_ * delta, s * (sigma + sigma_outlet_) / (y + y_outlet_));
  }

 private:
  enum class Shape { kChord, kVertical, kCatenary };
  Shape shape_ = Shape::kChord;
  T h_;
  T v_;
  T L_;
  T down_{};          // vertical: arclength from O to the lowest point [m]
  T a_{};             // catenary parameter [m]
  T u_outlet_{};      // sinh(u_outlet) a is O's signed arclength from the vertex
  T sigma_outlet_{};  // [m]
  T y_outlet_{};      // O's height above the directrix [m]
};

/// Point at `fraction` (0..1) of the arclength from O of PlanarCatenaryCurve(h, v, L) [m].
template <typename T>
Eigen::Matrix<T, 2, 1> PlanarPointAtFraction(
    const T& h, const T& v, const T& L, double fraction, int iterations = 6) {
  return PlanarCatenaryCurve<T>(h, v, L, iterations).PointAt(fraction);
}

/// A tether of length L hanging from p_WO to p_WA (world frame, z up) [m], solved once for any
/// number of points along it.
template <typename T>
class CatenaryCurve {
 public:
  CatenaryCurve(const Eigen::Matrix<T, 3, 1>& p_WO,
                const Eigen::Matrix<T, 3, 1>& p_WA,
                const T& L,
                int iterations = 6)
      : p_WO_(p_WO),
        dx_(p_WA.x() - p_WO.x()),
        dy_(p_WA.y() - p_WO.y()),
        h_(HorizontalSpan(dx_, dy_)),
        planar_(h_, T(p_WA.z() - p_WO.z()), L, iterations) {}

  /// Point at `fraction` (0..1) of the arclength from O [m].
  Eigen::Matrix<T, 3, 1> PointAt(double fraction) const {
    const Eigen::Matrix<T, 2, 1> q = planar_.PointAt(fraction);
    if (!(h_ > 0.0)) return Eigen::Matrix<T, 3, 1>(p_WO_.x(), p_WO_.y(), p_WO_.z() + q.y());
    const T scale = q.x() / h_;
    return Eigen::Matrix<T, 3, 1>(
        p_WO_.x() + scale * dx_, p_WO_.y() + scale * dy_, p_WO_.z() + q.y());
  }

 private:
  static T HorizontalSpan(const T& dx, const T& dy) {
    using std::sqrt;
    const T h2 = dx * dx + dy * dy;
    return h2 > 0.0 ? T(sqrt(h2)) : T(0.0);
  }
  Eigen::Matrix<T, 3, 1> p_WO_;
  T dx_;
  T dy_;
  T h_;
  PlanarCatenaryCurve<T> planar_;
};

/// Point at `fraction` (0..1) of the arclength from O of a tether of length L hanging from
/// p_WO to p_WA (world frame, z up) [m].
template <typename T>
Eigen::Matrix<T, 3, 1> CatenaryPointAtFraction(const Eigen::Matrix<T, 3, 1>& p_WO,
                                               const Eigen::Matrix<T, 3, 1>& p_WA,
                                               const T& L,
                                               double fraction,
                                               int iterations = 6) {
  return CatenaryCurve<T>(p_WO, p_WA, L, iterations).PointAt(fraction);
}

}  // namespace marsupial::catenary
