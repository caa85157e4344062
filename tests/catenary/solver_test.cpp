// Tests of SolveCatenary: closed forms, a seeded sweep, and every regime with its continuity.
#include "marsupial/catenary/solver.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>

#include <gtest/gtest.h>

#include "marsupial/catenary/curve.hpp"

#include "reference.hpp"

namespace marsupial::catenary {
namespace {

using testing::Integrate;
using testing::ProblemSweep;
using testing::XFormOf;

constexpr double kInf = std::numeric_limits<double>::infinity();

// Length of the returned curve measured piece by piece: arcs by quadrature of their x form
// between the x of their ends, segments by their geometric length.
double MeasuredLength(const Catenary& c, double tolerance) {
  double total = 0.0;
  for (int i = 0; i < c.piece_count; ++i) {
    const CurvePiece& piece = c.pieces[static_cast<std::size_t>(i)];
    if (piece.kind == CurvePieceKind::kArc) {
      total += XFormOf(piece).ArcLength(piece.start.x(), piece.end.x(), tolerance);
    } else {
      total += (piece.end - piece.start).norm();
    }
  }
  return total;
}

// Largest gap between consecutive pieces and between the x form of each arc and its end.
double PieceGap(const Catenary& c) {
  double gap = c.pieces[0].start.norm();
  for (int i = 0; i < c.piece_count; ++i) {
    const CurvePiece& piece = c.pieces[static_cast<std::size_t>(i)];
    if (piece.kind == CurvePieceKind::kArc) {
      gap = std::max(gap, std::abs(XFormOf(piece).Height(piece.end.x()) - piece.end.y()));
    }
    if (i + 1 < c.piece_count) {
      gap = std::max(gap, (c.pieces[static_cast<std::size_t>(i + 1)].start - piece.end).norm());
    }
  }
  const CurvePiece& last = c.pieces[static_cast<std::size_t>(c.piece_count - 1)];
  return std::max(gap, (last.end - Eigen::Vector2d(c.span, c.rise)).norm());
}

double EndpointResidual(const Catenary& c) {
  return std::max((PointAtArclength(c, 0.0) - c.p_WO).norm(),
                  (PointAtArclength(c, c.length) - c.p_WA).norm());
}

// A of sinh(A)/A = r by bisection in long double: an independent reference.
double SinhcRootByBisection(long double r) {
  long double lo = 1e-12L;
  long double hi = 50.0L;
  for (int i = 0; i < 200; ++i) {
    const long double mid = 0.5L * (lo + hi);
    if (std::sinh(mid) / mid < r) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return static_cast<double>(0.5L * (lo + hi));
}

TEST(SolveCatenary, SymmetricLevelSpanMatchesTheClosedForm) {
  const double a = 5.0;
  const double h = 10.0;
  const double w = 0.654;
  const double length = 2.0 * a * std::sinh(h / (2.0 * a));
  const Catenary c = SolveCatenary({.p_WO = Eigen::Vector3d(1.0, 2.0, 3.0),
                                    .p_WA = Eigen::Vector3d(1.0, 2.0 + h, 3.0),
                                    .length = length,
                                    .weight_per_length = w});
  EXPECT_EQ(c.status, CatenaryStatus::kSlack);
  EXPECT_NEAR(c.a, a, 1e-12);
  const double sag = a * (std::cosh(h / (2.0 * a)) - 1.0);
  EXPECT_NEAR(c.sag, sag, 1e-12);
  EXPECT_LT((c.lowest_point - Eigen::Vector3d(1.0, 2.0 + h / 2.0, 3.0 - sag)).norm(), 1e-12);
  EXPECT_NEAR(c.horizontal_tension, w * a, 1e-12);
  EXPECT_NEAR(c.tension_O, w * a * std::cosh(h / (2.0 * a)), 1e-12);
  EXPECT_NEAR(c.tension_A, c.tension_O, 1e-12);
  EXPECT_LT((c.e_WH - Eigen::Vector3d::UnitY()).norm(), 1e-15);
  EXPECT_LT((PointAtArclength(c, length / 2.0) - c.lowest_point).norm(), 1e-12);
}

TEST(SolveCatenary, NearlyTautSpanKeepsItsSag) {
  // L / D = 1.005 over level spans: about 0.22, 0.43 and 0.87 m, never the straight line.
  const double A = SinhcRootByBisection(1.005L);
  for (const double span : {5.0, 10.0, 20.0}) {
    const double a = span / (2.0 * A);
    const double expected = a * (std::cosh(A) - 1.0);
    const Catenary c = SolveCatenary({.p_WO = Eigen::Vector3d::Zero(),
                                      .p_WA = Eigen::Vector3d(span, 0.0, 0.0),
                                      .length = 1.005 * span});
    EXPECT_EQ(c.status, CatenaryStatus::kSlack);
    EXPECT_NEAR(c.sag, expected, 1e-12 * span) << span;
    EXPECT_NEAR(c.sag / span, 0.0434, 0.0005) << span;
    EXPECT_NEAR(c.a, a, 1e-10 * a) << span;
  }
}

TEST(SolveCatenary, NearlyTautSagKeepsFullPrecisionDownToOnePartInAMillion) {
  for (const double excess : {1e-6, 1e-8, 1e-10}) {
    const double A = SinhcRootByBisection(1.0L + static_cast<long double>(excess));
    const double span = 10.0;
    const double expected = span / (2.0 * A) * (std::cosh(A) - 1.0);
    const Catenary c = SolveCatenary({.p_WO = Eigen::Vector3d::Zero(),
                                      .p_WA = Eigen::Vector3d(0.0, span, 0.0),
                                      .length = span * (1.0 + excess)});
    EXPECT_EQ(c.status, CatenaryStatus::kSlack);
    // The bisection reference is exact to long double; the input length carries 1e-16.
    EXPECT_NEAR(c.sag, expected, 1e-16 / excess * expected + 1e-15) << excess;
  }
}

TEST(SolveCatenary, RandomSweepHitsBothEndsWithTheRightLength) {
  ProblemSweep sweep(20240601);
  double worst_residual = 0.0;
  double worst_length_error = 0.0;
  int vertical = 0;
  constexpr int kCases = 100000;
  for (int i = 0; i < kCases; ++i) {
    const CatenaryProblem problem = sweep.Next();
    const Catenary c = SolveCatenary(problem);
    const double L = problem.length;
    ASSERT_TRUE(c.status == CatenaryStatus::kSlack || c.status == CatenaryStatus::kVertical) << i;
    vertical += c.status == CatenaryStatus::kVertical ? 1 : 0;
    const double residual = std::max(EndpointResidual(c), PieceGap(c)) / L;
    const double length_error = std::abs(MeasuredLength(c, 1e-13 * L) - L) / L;
    worst_residual = std::max(worst_residual, residual);
    worst_length_error = std::max(worst_length_error, length_error);
    ASSERT_LE(residual, 1e-9) << i;
    ASSERT_LE(length_error, 1e-9) << i;
    ASSERT_GE(c.sag, 0.0) << i;
    ASSERT_TRUE(std::isfinite(c.tension_O) && std::isfinite(c.tension_A)) << i;
  }
  std::cout << "sweep of " << kCases << ": worst endpoint residual " << worst_residual
            << " L, worst arclength error " << worst_length_error << " L, vertical " << vertical
            << "\n";
  ::testing::Test::RecordProperty("worst_residual_over_L", std::to_string(worst_residual));
  ::testing::Test::RecordProperty("worst_length_error_over_L", std::to_string(worst_length_error));
}

TEST(SolveCatenary, NearlyVerticalSweepHitsBothEndsWithTheRightLength) {
  // Spans from 1e-10 L to 1e-3 L, across the switch to the vertical form at 1e-9 L.
  std::mt19937_64 random(314);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int vertical = 0;
  for (int i = 0; i < 10000; ++i) {
    const double L = 0.1 * std::pow(500.0, unit(random));
    const double v = (2.0 * unit(random) - 1.0) * L * (1.0 - std::pow(10.0, -6.0 * unit(random)));
    const double h = L * std::pow(10.0, -10.0 + 7.0 * unit(random));
    const double angle = 6.283185307179586 * unit(random);
    const Eigen::Vector3d O(unit(random), unit(random), unit(random));
    const Eigen::Vector3d A = O + Eigen::Vector3d(h * std::cos(angle), h * std::sin(angle), v);
    const Catenary c = SolveCatenary({.p_WO = O, .p_WA = A, .length = L});
    ASSERT_TRUE(c.status == CatenaryStatus::kSlack || c.status == CatenaryStatus::kVertical) << i;
    vertical += c.status == CatenaryStatus::kVertical ? 1 : 0;
    ASSERT_LE(EndpointResidual(c), 1e-9 * L) << i;
    ASSERT_LE(PieceGap(c), 1e-9 * L) << i;
    ASSERT_NEAR(MeasuredLength(c, 1e-13 * L), L, 1e-9 * L) << i;
    ASSERT_NEAR(c.lowest_point.z(), 0.5 * (O.z() + A.z() - L), 1e-6 * L + 2.0 * h) << i;
    ASSERT_NEAR(c.tension_O + c.tension_A, c.weight_per_length * L, 1e-6 * L + 10.0 * h) << i;
  }
  EXPECT_GT(vertical, 1000);
}

TEST(SolveCatenary, TensionsMatchTheAnalyticValues) {
  // H = w a and T = sqrt(H^2 + V^2) at each end, V = w times the arc from the vertex, measured
  // by quadrature of the x form.
  ProblemSweep sweep(7);
  for (int i = 0; i < 20000; ++i) {
    const CatenaryProblem problem = sweep.Next();
    const Catenary c = SolveCatenary(problem);
    if (c.status != CatenaryStatus::kSlack) continue;
    const double w = problem.weight_per_length;
    const testing::XFormArc x_form = XFormOf(c.pieces[0]);
    const double tolerance = 1e-13 * (problem.length + std::abs(x_form.x_vertex));
    const double arc_O = x_form.ArcLength(x_form.x_vertex, 0.0, tolerance);
    const double arc_A = x_form.ArcLength(x_form.x_vertex, c.span, tolerance);
    const double H = w * c.a;
    ASSERT_NEAR(c.horizontal_tension, H, 1e-12 * H) << i;
    const double T_O = std::hypot(H, w * arc_O);
    const double T_A = std::hypot(H, w * arc_A);
    ASSERT_NEAR(c.tension_O, T_O, 1e-9 * T_O) << i;
    ASSERT_NEAR(c.tension_A, T_A, 1e-9 * T_A) << i;
    // The vertical components carry the tether's weight: V_A - V_O = w L.
    const double V_O = std::sqrt(std::max(0.0, c.tension_O * c.tension_O - H * H));
    const double V_A = std::sqrt(std::max(0.0, c.tension_A * c.tension_A - H * H));
    const double signed_V_O = x_form.x_vertex > 0.0 ? -V_O : V_O;
    const double signed_V_A = x_form.x_vertex > c.span ? -V_A : V_A;
    ASSERT_NEAR(signed_V_A - signed_V_O, w * problem.length, 1e-7 * (c.tension_O + c.tension_A))
        << i;
  }
}

TEST(SolveCatenary, SagIsTheLargestDropBelowTheChord) {
  ProblemSweep sweep(99);
  for (int i = 0; i < 300; ++i) {
    const CatenaryProblem problem = sweep.Next();
    const Catenary c = SolveCatenary(problem);
    if (c.status != CatenaryStatus::kSlack) continue;
    const testing::XFormArc x_form = XFormOf(c.pieces[0]);
    const auto drop = [&](double x) {
      return c.rise * x / c.span - (x_form.Height(x) - x_form.Height(0.0));
    };
    // Dense scan, then golden-section refinement around the best sample.
    constexpr int kSamples = 2000;
    int best = 0;
    for (int k = 1; k <= kSamples; ++k) {
      if (drop(c.span * k / kSamples) > drop(c.span * best / kSamples)) best = k;
    }
    double lo = c.span * std::max(0, best - 1) / kSamples;
    double hi = c.span * std::min(kSamples, best + 1) / kSamples;
    for (int k = 0; k < 200; ++k) {
      const double m1 = lo + 0.381966 * (hi - lo);
      const double m2 = hi - 0.381966 * (hi - lo);
      if (drop(m1) < drop(m2)) {
        lo = m1;
      } else {
        hi = m2;
      }
    }
    ASSERT_NEAR(c.sag, drop(0.5 * (lo + hi)), 1e-11 * problem.length) << i;
  }
}

TEST(SolveCatenary, TautTetherIsTheStraightSegment) {
  const Eigen::Vector3d O(1.0, 1.0, 0.0);
  const Eigen::Vector3d A(4.0, 5.0, 2.0);
  const double d = (A - O).norm();
  for (const double length : {0.5 * d, d}) {
    const Catenary c = SolveCatenary({.p_WO = O, .p_WA = A, .length = length});
    EXPECT_EQ(c.status, CatenaryStatus::kTaut);
    EXPECT_DOUBLE_EQ(c.length, d);
    EXPECT_EQ(c.sag, 0.0);
    EXPECT_EQ(c.a, kInf);
    EXPECT_EQ(c.tension_O, kInf);
    EXPECT_EQ(c.tension_A, kInf);
    EXPECT_EQ(TensionAtArclength(c, 0.5 * d), kInf);
    EXPECT_LT((PointAtArclength(c, 0.25 * d) - (O + 0.25 * (A - O))).norm(), 1e-14);
    EXPECT_LT((c.lowest_point - O).norm(), 1e-15);
  }
  // A vertical taut tether hangs from its upper end.
  const Catenary up =
      SolveCatenary({.p_WO = O, .p_WA = O + Eigen::Vector3d(0.0, 0.0, 3.0), .length = 3.0});
  EXPECT_EQ(up.status, CatenaryStatus::kTaut);
  EXPECT_DOUBLE_EQ(up.tension_O, 0.0);
  EXPECT_DOUBLE_EQ(up.tension_A, 0.654 * 3.0);
}

TEST(SolveCatenary, NearlyTautTetherConvergesToTheTautSegment) {
  const Eigen::Vector3d O(0.0, 0.0, 0.0);
  const Eigen::Vector3d A(6.0, -3.0, 4.0);
  const double d = A.norm();
  double previous_sag = kInf;
  for (const double excess : {1e-4, 1e-6, 1e-8, 1e-10, 1e-12, 1e-14}) {
    const Catenary c = SolveCatenary({.p_WO = O, .p_WA = A, .length = d * (1.0 + excess)});
    ASSERT_EQ(c.status, CatenaryStatus::kSlack);
    // sag ~ h sqrt(6 (r - 1)) / 4: shrinks like the square root of the excess.
    EXPECT_LT(c.sag, previous_sag);
    EXPECT_LT(c.sag, 2.0 * d * std::sqrt(excess));
    EXPECT_GT(c.sag, 0.1 * d * std::sqrt(excess));
    previous_sag = c.sag;
    const Eigen::Vector3d mid = PointAtArclength(c, 0.5 * c.length);
    EXPECT_LT((mid - 0.5 * A).norm(), 2.0 * d * std::sqrt(excess));
    EXPECT_LE(EndpointResidual(c), 1e-12 * d);
  }
}

TEST(SolveCatenary, VerticalTetherHangsAsTwoStrands) {
  const double w = 0.5;
  const Catenary c = SolveCatenary({.p_WO = Eigen::Vector3d(1.0, 2.0, 0.0),
                                    .p_WA = Eigen::Vector3d(1.0, 2.0, 3.0),
                                    .length = 5.0,
                                    .weight_per_length = w});
  ASSERT_EQ(c.status, CatenaryStatus::kVertical);
  // Bottom at (z1 + z2 - L) / 2 = -1: one metre down from O, four up to A.
  EXPECT_LT((c.lowest_point - Eigen::Vector3d(1.0, 2.0, -1.0)).norm(), 1e-15);
  EXPECT_LT((PointAtArclength(c, 1.0) - c.lowest_point).norm(), 1e-15);
  EXPECT_LT((PointAtArclength(c, 0.5) - Eigen::Vector3d(1.0, 2.0, -0.5)).norm(), 1e-15);
  EXPECT_LT((PointAtArclength(c, 3.0) - Eigen::Vector3d(1.0, 2.0, 1.0)).norm(), 1e-15);
  EXPECT_DOUBLE_EQ(c.tension_O, w * 1.0);
  EXPECT_DOUBLE_EQ(c.tension_A, w * 4.0);
  EXPECT_DOUBLE_EQ(c.horizontal_tension, 0.0);
  EXPECT_DOUBLE_EQ(TensionAtArclength(c, 1.0), 0.0);
  EXPECT_DOUBLE_EQ(TensionAtArclength(c, 2.0), w * 1.0);
  EXPECT_DOUBLE_EQ(c.sag, 4.0);  // A at 3 above the bottom at -1
  // Coincident ends: two strands of L/2.
  const Catenary folded = SolveCatenary(
      {.p_WO = Eigen::Vector3d::Zero(), .p_WA = Eigen::Vector3d::Zero(), .length = 2.0});
  EXPECT_EQ(folded.status, CatenaryStatus::kVertical);
  EXPECT_DOUBLE_EQ(folded.lowest_point.z(), -1.0);
}

// Largest distance between the points of two tethers at the same arclengths.
double ShapeGap(const Catenary& a, const Catenary& b) {
  double gap = 0.0;
  for (int k = 0; k <= 200; ++k) {
    const double s = a.length * k / 200.0;
    gap = std::max(gap, (PointAtArclength(a, s) - PointAtArclength(b, s)).norm());
  }
  return gap;
}

TEST(SolveCatenary, NearlyVerticalTetherApproachesTheStrands) {
  const double L = 7.0;
  const Eigen::Vector3d O(0.0, 0.0, 1.0);
  const Eigen::Vector3d up(0.0, 0.0, 2.5);
  const Catenary vertical = SolveCatenary({.p_WO = O, .p_WA = O + up, .length = L});
  ASSERT_EQ(vertical.status, CatenaryStatus::kVertical);
  for (const double h : {1e-2, 1e-4, 1e-6, 1e-8}) {
    const Eigen::Vector3d offset(h * 0.6, h * 0.8, 0.0);
    const Catenary c = SolveCatenary({.p_WO = O, .p_WA = O + up + offset, .length = L});
    ASSERT_EQ(c.status, CatenaryStatus::kSlack) << h;
    EXPECT_LE(EndpointResidual(c), 1e-12 * L) << h;
    // Within the span (horizontally) and the rounding of the bottom (about a) of the strands.
    EXPECT_LT(ShapeGap(c, vertical), 1.1 * h) << h;
    EXPECT_NEAR(c.lowest_point.z(), vertical.lowest_point.z(), h) << h;
    EXPECT_NEAR(c.tension_O, vertical.tension_O, 1e-2 * h * vertical.tension_O + 1e-12) << h;
    EXPECT_NEAR(c.tension_A, vertical.tension_A, 1e-2 * h * vertical.tension_A + 1e-12) << h;
  }
}

TEST(SolveCatenary, SwitchToTheVerticalFormIsContinuous) {
  const double L = 7.0;
  const Eigen::Vector3d O(0.0, 0.0, 1.0);
  const Eigen::Vector3d A(0.0, 0.0, 3.5);
  const Eigen::Vector3d side(1.0, 0.0, 0.0);
  const double threshold = kVerticalSpanRatio * L;
  const auto solve = [&](double h) {
    return SolveCatenary({.p_WO = O, .p_WA = A + h * threshold * side, .length = L});
  };
  const Catenary below = solve(1.0 - 1e-4);
  const Catenary above = solve(1.0 + 1e-4);
  const Catenary further = solve(1.0 + 3e-4);
  ASSERT_EQ(below.status, CatenaryStatus::kVertical);
  ASSERT_EQ(above.status, CatenaryStatus::kSlack);
  EXPECT_LT(ShapeGap(below, above), 2.0 * threshold);
  EXPECT_LT((below.lowest_point - above.lowest_point).norm(), 2.0 * threshold);
  // The sag varies with ln h; across the switch it changes no more than over an equal step
  // beside it.
  EXPECT_LT(std::abs(below.sag - above.sag), 1.5 * std::abs(further.sag - above.sag));
  EXPECT_NEAR(below.tension_O, above.tension_O, 1e-8 * below.tension_O);
  EXPECT_NEAR(below.tension_A, above.tension_A, 1e-8 * below.tension_A);
  EXPECT_LE(EndpointResidual(below), 1e-12 * L);
  EXPECT_LE(EndpointResidual(above), 1e-12 * L);
}

TEST(SolveCatenary, GroundBelowTheCurveChangesNothing) {
  const CatenaryProblem free{.p_WO = Eigen::Vector3d(0.0, 0.0, 1.0),
                             .p_WA = Eigen::Vector3d(8.0, 0.0, 3.0),
                             .length = 11.0};
  const Catenary c = SolveCatenary(free);
  CatenaryProblem grounded = free;
  grounded.ground_z = c.lowest_point.z() - 1e-9;
  const Catenary g = SolveCatenary(grounded);
  EXPECT_EQ(g.status, CatenaryStatus::kSlack);
  EXPECT_EQ(ShapeGap(c, g), 0.0);
  // A ground above an end is not applicable: the tether hangs freely.
  grounded.ground_z = 2.0;
  EXPECT_EQ(SolveCatenary(grounded).status, CatenaryStatus::kSlack);
}

TEST(SolveCatenary, TouchDownIsContinuous) {
  const CatenaryProblem free{.p_WO = Eigen::Vector3d(0.0, 0.0, 1.0),
                             .p_WA = Eigen::Vector3d(0.0, 8.0, 3.0),
                             .length = 11.0};
  const Catenary c = SolveCatenary(free);
  double previous_gap = kInf;
  for (const double depth : {1e-2, 1e-4, 1e-6, 1e-8, 1e-10}) {
    CatenaryProblem grounded = free;
    grounded.ground_z = c.lowest_point.z() + depth;
    const Catenary g = SolveCatenary(grounded);
    ASSERT_EQ(g.status, CatenaryStatus::kTouchesGround) << depth;
    EXPECT_GT(g.lying_length, 0.0);
    const double gap = ShapeGap(c, g);
    EXPECT_LT(gap, previous_gap) << depth;
    EXPECT_LT(gap, 100.0 * std::sqrt(depth)) << depth;
    previous_gap = gap;
    EXPECT_NEAR(g.a, c.a, 100.0 * std::sqrt(depth) * c.a) << depth;
    EXPECT_NEAR(g.tension_A, c.tension_A, 100.0 * std::sqrt(depth) * c.tension_A) << depth;
    EXPECT_NEAR(g.lowest_point.z(), c.lowest_point.z(), 1.01 * depth) << depth;
    EXPECT_LE(EndpointResidual(g), 1e-12 * free.length);
    EXPECT_NEAR(MeasuredLength(g, 1e-14), free.length, 1e-12 * free.length);
  }
  EXPECT_LT(previous_gap, 1e-4);
}

TEST(SolveCatenary, LyingTetherMatchesTheClosedForm) {
  // Build the answer first: a = 2, arcs rising k1 = 3 and k2 = 1 from vertices on the ground,
  // 4 m lying between them.
  const double a = 2.0;
  const double k1 = 3.0;
  const double k2 = 1.0;
  const double lying = 4.0;
  const double w = 0.3;
  const auto reach = [&](double k) { return a * std::acosh(1.0 + k / a); };
  const auto arc = [&](double k) { return std::sqrt(k * k + 2.0 * a * k); };
  const double h = reach(k1) + lying + reach(k2);
  const double L = arc(k1) + lying + arc(k2);
  const Catenary c = SolveCatenary({.p_WO = Eigen::Vector3d(0.0, 0.0, 3.5),
                                    .p_WA = Eigen::Vector3d(h, 0.0, 1.5),
                                    .length = L,
                                    .weight_per_length = w,
                                    .ground_z = 0.5});
  ASSERT_EQ(c.status, CatenaryStatus::kTouchesGround);
  EXPECT_NEAR(c.a, a, 1e-12);
  EXPECT_NEAR(c.lying_length, lying, 1e-12);
  EXPECT_NEAR(c.horizontal_tension, w * a, 1e-12);
  EXPECT_NEAR(c.tension_O, w * (a + k1), 1e-12);
  EXPECT_NEAR(c.tension_A, w * (a + k2), 1e-12);
  EXPECT_NEAR(TensionAtArclength(c, arc(k1) + 0.5 * lying), w * a, 1e-12);
  EXPECT_NEAR(c.lowest_point.z(), 0.5, 1e-15);
  EXPECT_NEAR(c.lowest_point.x(), reach(k1) + 0.5 * lying, 1e-12);
  const Eigen::Vector3d on_ground = PointAtArclength(c, arc(k1) + 1.0);
  EXPECT_LT((on_ground - Eigen::Vector3d(reach(k1) + 1.0, 0.0, 0.5)).norm(), 1e-12);
  EXPECT_LE(EndpointResidual(c), 1e-13 * L);
}

TEST(SolveCatenary, TetherLongerThanItsStrandsAndSpanLiesFolded) {
  // L > h + k1 + k2: no horizontal tension; the lying part doubles back to the foot of A.
  const double w = 0.654;
  const Catenary c = SolveCatenary({.p_WO = Eigen::Vector3d(0.0, 0.0, 2.0),
                                    .p_WA = Eigen::Vector3d(3.0, 0.0, 1.0),
                                    .length = 10.0,
                                    .ground_z = 0.0});
  ASSERT_EQ(c.status, CatenaryStatus::kTouchesGround);
  EXPECT_EQ(c.a, 0.0);
  EXPECT_DOUBLE_EQ(c.lying_length, 7.0);
  EXPECT_DOUBLE_EQ(c.tension_O, w * 2.0);
  EXPECT_DOUBLE_EQ(c.tension_A, w * 1.0);
  EXPECT_DOUBLE_EQ(TensionAtArclength(c, 4.0), 0.0);
  EXPECT_LT((PointAtArclength(c, 2.0 + 5.0) - Eigen::Vector3d(5.0, 0.0, 0.0)).norm(), 1e-14);
  EXPECT_LE(EndpointResidual(c), 1e-14);
  EXPECT_NEAR(MeasuredLength(c, 1e-14), 10.0, 1e-14);
  // A vertical tether on the ground: strands down to it and the rest lying folded.
  const Catenary v = SolveCatenary({.p_WO = Eigen::Vector3d(0.0, 0.0, 2.0),
                                    .p_WA = Eigen::Vector3d(0.0, 0.0, 1.0),
                                    .length = 5.0,
                                    .ground_z = 0.0});
  ASSERT_EQ(v.status, CatenaryStatus::kTouchesGround);
  EXPECT_DOUBLE_EQ(v.lying_length, 2.0);
  EXPECT_LE(EndpointResidual(v), 1e-14);
}

TEST(SolveCatenary, GroundSweepHitsBothEndsWithTheRightLength) {
  ProblemSweep sweep(4242);
  std::mt19937_64 random(17);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int touching = 0;
  for (int i = 0; i < 20000; ++i) {
    CatenaryProblem problem = sweep.Next();
    const Catenary free = SolveCatenary(problem);
    const double top = std::min(problem.p_WO.z(), problem.p_WA.z());
    const double bottom = free.lowest_point.z();
    problem.ground_z = bottom + (top - bottom) * unit(random);
    const Catenary c = SolveCatenary(problem);
    const double L = problem.length;
    if (bottom >= top) {
      ASSERT_NE(c.status, CatenaryStatus::kTouchesGround) << i;
      continue;
    }
    ASSERT_EQ(c.status, CatenaryStatus::kTouchesGround) << i;
    ++touching;
    ASSERT_LE(EndpointResidual(c), 1e-9 * L) << i;
    ASSERT_LE(PieceGap(c), 1e-9 * L) << i;
    ASSERT_NEAR(MeasuredLength(c, 1e-13 * L), L, 1e-9 * L) << i;
    ASSERT_GE(c.lying_length, 0.0);
    ASSERT_NEAR(c.lowest_point.z(), *problem.ground_z, 1e-12 * L) << i;
    for (int k = 0; k <= 20; ++k) {
      ASSERT_GE(PointAtArclength(c, L * k / 20.0).z(), *problem.ground_z - 1e-9 * L) << i;
    }
  }
  EXPECT_GT(touching, 5000);
}

TEST(CatenaryStatus, HasTheNamesOfTheCli) {
  EXPECT_STREQ(ToString(CatenaryStatus::kSlack), "slack");
  EXPECT_STREQ(ToString(CatenaryStatus::kTaut), "taut");
  EXPECT_STREQ(ToString(CatenaryStatus::kVertical), "vertical");
  EXPECT_STREQ(ToString(CatenaryStatus::kTouchesGround), "touches_ground");
}

}  // namespace
}  // namespace marsupial::catenary
