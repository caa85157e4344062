// Tests of points, samples and tensions along a solved tether.
#include "marsupial/catenary/curve.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "marsupial/catenary/solver.hpp"

#include "reference.hpp"

namespace marsupial::catenary {
namespace {

using testing::ProblemSweep;
using testing::XFormOf;

TEST(PointAtArclength, LiesOnTheCatenaryAtTheArclengthMeasuredByQuadrature) {
  ProblemSweep sweep(11);
  for (int i = 0; i < 3000; ++i) {
    const CatenaryProblem problem = sweep.Next();
    const Catenary c = SolveCatenary(problem);
    if (c.status != CatenaryStatus::kSlack) continue;
    const double L = problem.length;
    const testing::XFormArc x_form = XFormOf(c.pieces[0]);
    for (const double fraction : {0.1, 0.37, 0.5, 0.81}) {
      const double s = fraction * L;
      const Eigen::Vector2d q = PlanarPointAtArclength(c, s);
      ASSERT_NEAR(x_form.Height(q.x()), q.y(), 1e-9 * L) << i;
      ASSERT_NEAR(x_form.ArcLength(0.0, q.x(), 1e-13 * L), s, 1e-9 * L) << i;
      const Eigen::Vector3d p = PointAtArclength(c, s);
      ASSERT_LT((p - (c.p_WO + c.e_WH * q.x() + Eigen::Vector3d::UnitZ() * q.y())).norm(),
                1e-12 * L);
    }
  }
}

TEST(PointAtArclength, ClampsToTheEnds) {
  const Catenary c = SolveCatenary({.p_WO = Eigen::Vector3d(0.0, 0.0, 1.0),
                                    .p_WA = Eigen::Vector3d(3.0, 4.0, 2.0),
                                    .length = 7.0});
  EXPECT_LT((PointAtArclength(c, -1.0) - c.p_WO).norm(), 1e-15);
  EXPECT_LT((PointAtArclength(c, 9.0) - c.p_WA).norm(), 1e-12);
}

TEST(SamplePoints, AreEvenlySpacedInArclengthFromOToA) {
  const Catenary c = SolveCatenary({.p_WO = Eigen::Vector3d(1.0, 0.0, 2.0),
                                    .p_WA = Eigen::Vector3d(7.0, 3.0, 5.0),
                                    .length = 10.0});
  ASSERT_EQ(c.status, CatenaryStatus::kSlack);
  const std::vector<Eigen::Vector3d> two = SamplePoints(c, 2);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two.front(), c.p_WO);
  EXPECT_EQ(two.back(), c.p_WA);
  const int n = 41;
  const std::vector<Eigen::Vector3d> points = SamplePoints(c, n);
  ASSERT_EQ(points.size(), static_cast<std::size_t>(n));
  EXPECT_EQ(points.front(), c.p_WO);
  EXPECT_EQ(points.back(), c.p_WA);
  const testing::XFormArc x_form = XFormOf(c.pieces[0]);
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const double x0 = (points[i] - c.p_WO).dot(c.e_WH);
    const double x1 = (points[i + 1] - c.p_WO).dot(c.e_WH);
    EXPECT_NEAR(x_form.ArcLength(x0, x1, 1e-14), 10.0 / (n - 1), 1e-11) << i;
  }
}

TEST(SamplePoints, FollowTheVerticalStrands) {
  const Catenary c = SolveCatenary({.p_WO = Eigen::Vector3d(0.0, 0.0, 4.0),
                                    .p_WA = Eigen::Vector3d(0.0, 0.0, 2.0),
                                    .length = 4.0});
  ASSERT_EQ(c.status, CatenaryStatus::kVertical);
  const std::vector<Eigen::Vector3d> points = SamplePoints(c, 5);
  const double expected_z[] = {4.0, 3.0, 2.0, 1.0, 2.0};  // bottom at (4 + 2 - 4) / 2 = 1
  for (int i = 0; i < 5; ++i) {
    EXPECT_LT(
        (points[static_cast<std::size_t>(i)] - Eigen::Vector3d(0.0, 0.0, expected_z[i])).norm(),
        1e-15)
        << i;
  }
}

// T(s) - T(0) = w (z(s) - z(0)) holds along any hanging tether in equilibrium (slack, vertical
// or partly lying on frictionless ground).
TEST(TensionAtArclength, GrowsWithHeightByTheWeightPerLength) {
  ProblemSweep sweep(12);
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 3000; ++i) {
    CatenaryProblem problem = sweep.Next();
    if (i % 2 == 1) {
      const Catenary free = SolveCatenary(problem);
      const double top = std::min(problem.p_WO.z(), problem.p_WA.z());
      problem.ground_z = free.lowest_point.z() + (top - free.lowest_point.z()) * unit(random);
    }
    const Catenary c = SolveCatenary(problem);
    const double w = problem.weight_per_length;
    const double L = problem.length;
    ASSERT_NEAR(TensionAtArclength(c, 0.0), c.tension_O, 1e-12 * c.tension_O) << i;
    ASSERT_NEAR(TensionAtArclength(c, L), c.tension_A, 1e-9 * c.tension_A) << i;
    for (const double fraction : {0.2, 0.5, 0.9}) {
      const double s = fraction * L;
      const double rise = PointAtArclength(c, s).z() - problem.p_WO.z();
      ASSERT_NEAR(TensionAtArclength(c, s) - c.tension_O, w * rise, 1e-9 * (c.tension_O + w * L))
          << i;
    }
  }
}

TEST(TensionAtArclength, IsTheHorizontalTensionAtTheVertex) {
  const double w = 0.654;
  const Catenary c = SolveCatenary({.p_WO = Eigen::Vector3d(0.0, 0.0, 0.0),
                                    .p_WA = Eigen::Vector3d(10.0, 0.0, 0.0),
                                    .length = 12.0,
                                    .weight_per_length = w});
  EXPECT_NEAR(TensionAtArclength(c, 6.0), w * c.a, 1e-12);
  EXPECT_NEAR(TensionAtArclength(c, 0.0), TensionAtArclength(c, 12.0), 1e-12);
  const Catenary taut = SolveCatenary(
      {.p_WO = Eigen::Vector3d::Zero(), .p_WA = Eigen::Vector3d(10.0, 0.0, 0.0), .length = 10.0});
  EXPECT_EQ(TensionAtArclength(taut, 3.0), std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace marsupial::catenary
