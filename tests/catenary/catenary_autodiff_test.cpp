// Tests of the templated catenary formulas with double and with a forward-mode dual number.
#include "marsupial/catenary/catenary_autodiff.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "marsupial/catenary/curve.hpp"
#include "marsupial/catenary/solver.hpp"

#include "reference.hpp"

namespace dual {

/// A forward-mode dual number v + d ε (ε² = 0), standing in for a Ceres Jet.
struct Dual {
  double v = 0.0;
  double d = 0.0;
  Dual() = default;
  Dual(double value) : v(value) {}  // NOLINT(google-explicit-constructor): scalar promotion
  Dual(double value, double derivative) : v(value), d(derivative) {}
};

inline Dual operator-(const Dual& x) { return {-x.v, -x.d}; }
inline Dual operator+(const Dual& x, const Dual& y) { return {x.v + y.v, x.d + y.d}; }
inline Dual operator-(const Dual& x, const Dual& y) { return {x.v - y.v, x.d - y.d}; }
inline Dual operator*(const Dual& x, const Dual& y) { return {x.v * y.v, x.d * y.v + x.v * y.d}; }
inline Dual operator/(const Dual& x, const Dual& y) {
  return {x.v / y.v, (x.d * y.v - x.v * y.d) / (y.v * y.v)};
}
inline Dual operator+(double x, const Dual& y) { return Dual(x) + y; }
inline Dual operator-(double x, const Dual& y) { return Dual(x) - y; }
inline Dual operator*(double x, const Dual& y) { return Dual(x) * y; }
inline Dual operator/(double x, const Dual& y) { return Dual(x) / y; }
inline Dual operator+(const Dual& x, double y) { return x + Dual(y); }
inline Dual operator-(const Dual& x, double y) { return x - Dual(y); }
inline Dual operator*(const Dual& x, double y) { return x * Dual(y); }
inline Dual operator/(const Dual& x, double y) { return x / Dual(y); }
inline Dual& operator+=(Dual& x, const Dual& y) { return x = x + y; }
inline Dual& operator-=(Dual& x, const Dual& y) { return x = x - y; }
inline Dual& operator*=(Dual& x, const Dual& y) { return x = x * y; }
inline Dual& operator/=(Dual& x, const Dual& y) { return x = x / y; }
inline bool operator<(const Dual& x, const Dual& y) { return x.v < y.v; }
inline bool operator>(const Dual& x, const Dual& y) { return x.v > y.v; }
inline bool operator<=(const Dual& x, const Dual& y) { return x.v <= y.v; }
inline bool operator>=(const Dual& x, const Dual& y) { return x.v >= y.v; }
inline bool operator==(const Dual& x, const Dual& y) { return x.v == y.v; }
inline bool operator!=(const Dual& x, const Dual& y) { return x.v != y.v; }
inline Dual sqrt(  // NOLINT(readability-identifier-naming): std name for ADL
    const Dual& x) {
  const double r = std::sqrt(x.v);
  return {r, x.d / (2.0 * r)};
}
inline Dual log(  // NOLINT(readability-identifier-naming)
    const Dual& x) {
  return {std::log(x.v), x.d / x.v};
}
inline Dual log1p(  // NOLINT(readability-identifier-naming)
    const Dual& x) {
  return {std::log1p(x.v), x.d / (1.0 + x.v)};
}
inline Dual exp(  // NOLINT(readability-identifier-naming)
    const Dual& x) {
  return {std::exp(x.v), std::exp(x.v) * x.d};
}
inline Dual expm1(  // NOLINT(readability-identifier-naming)
    const Dual& x) {
  return {std::expm1(x.v), std::exp(x.v) * x.d};
}
inline Dual sinh(  // NOLINT(readability-identifier-naming)
    const Dual& x) {
  return {std::sinh(x.v), std::cosh(x.v) * x.d};
}
inline Dual cosh(  // NOLINT(readability-identifier-naming)
    const Dual& x) {
  return {std::cosh(x.v), std::sinh(x.v) * x.d};
}

}  // namespace dual

namespace Eigen {
template <>
struct NumTraits<dual::Dual> : NumTraits<double> {
  using Real = dual::Dual;
  using NonInteger = dual::Dual;
  using Nested = dual::Dual;
  using Literal = dual::Dual;
  enum {  // NOLINT(readability-identifier-naming): Eigen's names
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1
  };
};
}  // namespace Eigen

namespace marsupial::catenary {
namespace {

using dual::Dual;
using testing::ProblemSweep;

TEST(CatenaryAutodiff, DoubleFormulasMatchTheSolver) {
  ProblemSweep sweep(61);
  for (int i = 0; i < 20000; ++i) {
    const CatenaryProblem problem = sweep.Next();
    const Catenary c = SolveCatenary(problem);
    const double length = problem.length;
    if (c.status == CatenaryStatus::kSlack) {
      ASSERT_NEAR(CatenaryParameter(c.span, c.rise, length), c.a, 1e-12 * c.a) << i;
    }
    for (const double fraction : {0.0, 0.25, 0.5, 0.9, 1.0}) {
      const Eigen::Vector2d q = PlanarPointAtFraction(c.span, c.rise, length, fraction);
      ASSERT_LT((q - PlanarPointAtArclength(c, fraction * length)).norm(), 1e-9 * length) << i;
      const Eigen::Vector3d p =
          CatenaryPointAtFraction<double>(problem.p_WO, problem.p_WA, length, fraction);
      ASSERT_LT((p - PointAtArclength(c, fraction * length)).norm(), 1e-9 * length) << i;
    }
  }
}

TEST(CatenaryAutodiff, FollowsTheTautAndVerticalForms) {
  const Eigen::Vector3d outlet(1.0, 2.0, 0.0);
  const Eigen::Vector3d attachment(4.0, 6.0, 0.0);
  const Eigen::Vector3d taut = CatenaryPointAtFraction<double>(outlet, attachment, 4.0, 0.5);
  EXPECT_LT((taut - 0.5 * (outlet + attachment)).norm(), 1e-15);
  const Eigen::Vector3d top(1.0, 2.0, 3.0);
  const Catenary vertical = SolveCatenary({.p_WO = outlet, .p_WA = top, .length = 5.0});
  for (const double fraction : {0.1, 0.2, 0.7}) {
    EXPECT_LT((CatenaryPointAtFraction<double>(outlet, top, 5.0, fraction) -
               PointAtArclength(vertical, 5.0 * fraction))
                  .norm(),
              1e-15);
  }
}

TEST(CatenaryAutodiff, SmallAndLargeSinhcRootsHaveFullPrecision) {
  for (const double r_minus_1 : {1e-12, 1e-8, 1e-4, 0.01, 0.5, 3.0, 1e3, 1e9}) {
    const double alpha = SolveSinhc(r_minus_1);
    // sinh(alpha)/alpha - 1 by its series for small alpha, directly otherwise.
    const double alpha2 = alpha * alpha;
    const double ratio_minus_1 = alpha < 1e-2
                                     ? alpha2 / 6.0 * (1.0 + alpha2 / 20.0 * (1.0 + alpha2 / 42.0))
                                     : std::sinh(alpha) / alpha - 1.0;
    EXPECT_NEAR(ratio_minus_1, r_minus_1, 1e-14 * r_minus_1 + 1e-15 * (1.0 + r_minus_1))
        << r_minus_1;
  }
}

TEST(CatenaryAutodiff, FourNewtonStepsReachTheRoot) {
  for (int k = 0; k <= 2800; ++k) {
    const double r_minus_1 = std::pow(10.0, -16.0 + 0.01 * k);
    const double root = SolveSinhc(r_minus_1, 40);
    ASSERT_NEAR(SolveSinhc(r_minus_1, 4), root, 1e-13 * root) << r_minus_1;
  }
}

// Derivative by central differences of a double function.
template <typename F>
double CentralDifference(const F& f, double x, double step) {
  return (f(x + step) - f(x - step)) / (2.0 * step);
}

TEST(CatenaryAutodiff, DualDerivativesMatchFiniteDifferences) {
  ProblemSweep sweep(71);
  int checked = 0;
  for (int i = 0; i < 2000; ++i) {
    const CatenaryProblem problem = sweep.Next();
    const double length = problem.length;
    const double d = (problem.p_WA - problem.p_WO).norm();
    if (length - d < 1e-3 * d) continue;  // finite differences need room below the taut limit
    const double step = 1e-6 * (length - d);
    ++checked;
    for (int axis = 0; axis < 4; ++axis) {
      // Seed the derivative along one coordinate of A (axis 0..2) or along the length (3).
      const auto point = [&](double offset, double fraction) {
        Eigen::Vector3d a = problem.p_WA;
        double perturbed_length = length;
        if (axis < 3) {
          a[axis] += offset;
        } else {
          perturbed_length += offset;
        }
        return CatenaryPointAtFraction<double>(problem.p_WO, a, perturbed_length, fraction);
      };
      Eigen::Matrix<Dual, 3, 1> outlet_dual;
      Eigen::Matrix<Dual, 3, 1> attachment_dual;
      for (int k = 0; k < 3; ++k) {
        outlet_dual[k] = Dual(problem.p_WO[k]);
        attachment_dual[k] = Dual(problem.p_WA[k], axis == k ? 1.0 : 0.0);
      }
      const Dual length_dual(length, axis == 3 ? 1.0 : 0.0);
      for (const double fraction : {0.3, 0.75}) {
        const Eigen::Matrix<Dual, 3, 1> p =
            CatenaryPointAtFraction(outlet_dual, attachment_dual, length_dual, fraction);
        for (int k = 0; k < 3; ++k) {
          const double numeric = CentralDifference(
              [&](double offset) { return point(offset, fraction)[k]; }, 0.0, step);
          const double scale = 1.0 + std::abs(numeric);
          ASSERT_NEAR(p[k].d, numeric, 1e-5 * scale) << i << " axis " << axis << " k " << k;
          ASSERT_NEAR(p[k].v, point(0.0, fraction)[k], 1e-12 * length) << i;
        }
      }
    }
  }
  EXPECT_GT(checked, 1000);
}

TEST(CatenaryAutodiff, DualDerivativeOfTheParameterIsTheImplicitOneWhenNearlyTaut) {
  // Level span: sinh(alpha)/alpha = L/h, so dalpha/dL = 1 / (L (coth alpha - 1/alpha)) and
  // a = h / (2 alpha).
  const double h = 10.0;
  for (const double excess : {1e-6, 1e-4, 1e-2, 1.0}) {
    const double length = h * (1.0 + excess);
    const Dual a = CatenaryParameter(Dual(h), Dual(0.0), Dual(length, 1.0));
    const double alpha = h / (2.0 * a.v);
    const double dalpha_dlength = 1.0 / (length * (1.0 / std::tanh(alpha) - 1.0 / alpha));
    const double expected = -h / (2.0 * alpha * alpha) * dalpha_dlength;
    EXPECT_NEAR(a.d, expected, 1e-7 * std::abs(expected)) << excess;
  }
}

}  // namespace
}  // namespace marsupial::catenary
