// Tests of the exact point-to-tether distance and the shape error metrics.
#include "marsupial/catenary/distance.hpp"

#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "marsupial/catenary/curve.hpp"
#include "marsupial/catenary/solver.hpp"

#include "reference.hpp"

namespace marsupial::catenary {
namespace {

using testing::ProblemSweep;

// Brute force: the nearest of dense samples, refined by golden section on its neighbourhood.
double BruteForceDistance(const Catenary& c, const Eigen::Vector3d& p) {
  constexpr int kSamples = 4000;
  const auto distance = [&](double s) { return (PointAtArclength(c, s) - p).norm(); };
  int best = 0;
  double best_distance = distance(0.0);
  for (int k = 1; k <= kSamples; ++k) {
    const double d = distance(c.length * k / kSamples);
    if (d < best_distance) {
      best_distance = d;
      best = k;
    }
  }
  double lo = c.length * std::max(0, best - 1) / kSamples;
  double hi = c.length * std::min(kSamples, best + 1) / kSamples;
  for (int k = 0; k < 100; ++k) {
    const double m1 = lo + 0.381966011250105 * (hi - lo);
    const double m2 = hi - 0.381966011250105 * (hi - lo);
    if (distance(m1) < distance(m2)) {
      hi = m2;
    } else {
      lo = m1;
    }
  }
  return std::min(best_distance, distance(0.5 * (lo + hi)));
}

TEST(ClosestPoint, AgreesWithBruteForceDenseSampling) {
  ProblemSweep sweep(31);
  std::mt19937_64 random(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int i = 0; i < 300; ++i) {
    CatenaryProblem problem = sweep.Next();
    if (i % 3 == 2) {
      const Catenary free = SolveCatenary(problem);
      problem.ground_z =
          0.5 * (free.lowest_point.z() + std::min(problem.p_WO.z(), problem.p_WA.z()));
    }
    const Catenary c = SolveCatenary(problem);
    const double L = problem.length;
    const Eigen::Vector3d centre = 0.5 * (c.p_WO + c.p_WA);
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector3d p =
          centre + 0.6 * L * Eigen::Vector3d(unit(random), unit(random), unit(random));
      const CurvePoint hit = ClosestPoint(c, p);
      const double brute = BruteForceDistance(c, p);
      ASSERT_LE(hit.distance, brute + 1e-12 * L) << i;
      ASSERT_NEAR(hit.distance, brute, 1e-9 * L) << i;
      ASSERT_NEAR((hit.point - p).norm(), hit.distance, 1e-12 * L) << i;
      ASSERT_LT((PointAtArclength(c, hit.arclength) - hit.point).norm(), 1e-9 * L) << i;
    }
  }
}

TEST(ClosestPoint, IsExactOnNearlyVerticalTethers) {
  std::mt19937_64 random(4);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (const double h : {1e-3, 1e-5, 1e-7, 1e-8, 1e-9}) {
    const Catenary c = SolveCatenary({.p_WO = Eigen::Vector3d(0.0, 0.0, 0.0),
                                      .p_WA = Eigen::Vector3d(h, 0.0, 1.5),
                                      .length = 4.0});
    for (int k = 0; k <= 40; ++k) {
      const double s = 4.0 * k / 40.0;
      const Eigen::Vector3d p = PointAtArclength(c, s);
      ASSERT_LT(ClosestPoint(c, p).distance, 1e-12) << h << " " << k;
      ASSERT_NEAR(ClosestPoint(c, p + Eigen::Vector3d(0.0, 0.3, 0.0)).distance, 0.3, 1e-12) << h;
      const Eigen::Vector3d q = p + Eigen::Vector3d(unit(random), unit(random), unit(random));
      ASSERT_NEAR(ClosestPoint(c, q).distance, BruteForceDistance(c, q), 1e-9) << h << " " << k;
    }
  }
}

TEST(ClosestPoint, FindsTheNearerOfTwoFootPointsAboveADeepSag) {
  // A point above the vertex of a deep symmetric sag has two feet, one on each side.
  const Catenary c = SolveCatenary({.p_WO = Eigen::Vector3d(0.0, 0.0, 0.0),
                                    .p_WA = Eigen::Vector3d(2.0, 0.0, 0.0),
                                    .length = 10.0});
  const Eigen::Vector3d above = c.lowest_point + Eigen::Vector3d(0.01, 0.0, 3.0);
  const CurvePoint hit = ClosestPoint(c, above);
  EXPECT_NEAR(hit.distance, BruteForceDistance(c, above), 1e-12);
  EXPECT_GT(hit.point.x(), c.lowest_point.x());
  EXPECT_GT(hit.distance, 0.01);
}

TEST(ClosestPoint, IsExactOnSegmentsOfTautAndVerticalTethers) {
  const Catenary taut = SolveCatenary(
      {.p_WO = Eigen::Vector3d::Zero(), .p_WA = Eigen::Vector3d(4.0, 0.0, 3.0), .length = 5.0});
  const CurvePoint hit =
      ClosestPoint(taut, Eigen::Vector3d(4.0, 2.0, 3.0) * 0.5 + Eigen::Vector3d(-0.6, 0.0, 0.8));
  EXPECT_NEAR(hit.distance, std::sqrt(1.0 + 1.0), 1e-14);
  EXPECT_NEAR(hit.arclength, 2.5, 1e-14);
  const Catenary vertical = SolveCatenary(
      {.p_WO = Eigen::Vector3d::Zero(), .p_WA = Eigen::Vector3d(0.0, 0.0, 2.0), .length = 4.0});
  const CurvePoint below = ClosestPoint(vertical, Eigen::Vector3d(0.3, 0.4, -5.0));
  EXPECT_NEAR(below.distance, std::sqrt(0.25 + 16.0), 1e-14);
  EXPECT_NEAR(below.arclength, 1.0, 1e-14);
}

TEST(MeanPerpendicularError, IsZeroOnTheCurveAndTheOffsetAlongTheNormal) {
  ProblemSweep sweep(41);
  for (int i = 0; i < 200; ++i) {
    const Catenary c = SolveCatenary(sweep.Next());
    if (c.status != CatenaryStatus::kSlack) continue;
    const double L = c.length;
    std::vector<Eigen::Vector3d> on_curve;
    std::vector<Eigen::Vector3d> below;
    std::vector<Eigen::Vector3d> beside;
    const double offset = 0.05 * L;
    const Eigen::Vector3d e_normal(-c.e_WH.y(), c.e_WH.x(), 0.0);
    for (int k = 1; k < 20; ++k) {
      const double s = L * k / 20.0;
      const Eigen::Vector3d p = PointAtArclength(c, s);
      const Eigen::Vector3d tangent =
          (PointAtArclength(c, s + 1e-6 * L) - PointAtArclength(c, s - 1e-6 * L)).normalized();
      // Outward (downward) normal in the plane: the curve is convex, so the foot stays p.
      Eigen::Vector3d normal = tangent.cross(e_normal).normalized();
      if (normal.z() > 0.0) normal = -normal;
      on_curve.push_back(p);
      below.push_back(p + offset * normal);
      beside.push_back(p + offset * e_normal);
    }
    ASSERT_LT(MeanPerpendicularError(c, on_curve), 1e-9 * L) << i;
    ASSERT_NEAR(MeanPerpendicularError(c, below), offset, 1e-7 * L) << i;
    ASSERT_NEAR(MeanPerpendicularError(c, beside), offset, 1e-9 * L) << i;
  }
  const Catenary c = SolveCatenary(
      {.p_WO = Eigen::Vector3d::Zero(), .p_WA = Eigen::Vector3d(1.0, 0.0, 0.0), .length = 2.0});
  EXPECT_EQ(MeanPerpendicularError(c, {}), 0.0);
}

TEST(NearestSampleError, HasTheFloorOfTheReferenceMetricOnAPerfectTether) {
  // Points spread evenly along a perfect tether sit on average a quarter of the sample spacing
  // from the nearest of 100 samples: L / 396.
  const Catenary c = SolveCatenary({.p_WO = Eigen::Vector3d(0.0, 0.0, 0.0),
                                    .p_WA = Eigen::Vector3d(30.0, 0.0, 10.0),
                                    .length = 33.0});
  std::vector<Eigen::Vector3d> points;
  for (int k = 0; k < 99000; ++k)
    points.push_back(PointAtArclength(c, c.length * (k + 0.5) / 99000));
  EXPECT_NEAR(NearestSampleError(c, points), c.length / 396.0, 0.005 * c.length / 396.0);
  EXPECT_LT(MeanPerpendicularError(c, points), 1e-9 * c.length);
  // At the samples themselves the metric vanishes.
  const std::vector<Eigen::Vector3d> samples = SamplePoints(c, 100);
  EXPECT_LT(NearestSampleError(c, samples), 1e-9 * c.length);
  EXPECT_EQ(NearestSampleError(c, {}), 0.0);
}

TEST(NearestSampleError, IsNeverBelowTheExactDistance) {
  ProblemSweep sweep(51);
  std::mt19937_64 random(8);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int i = 0; i < 100; ++i) {
    const Catenary c = SolveCatenary(sweep.Next());
    std::vector<Eigen::Vector3d> points;
    for (int k = 0; k < 10; ++k) {
      points.push_back(PointAtArclength(c, c.length * 0.1 * k) +
                       0.1 * c.length * Eigen::Vector3d(unit(random), unit(random), unit(random)));
    }
    ASSERT_GE(NearestSampleError(c, points, 50) + 1e-12, MeanPerpendicularError(c, points)) << i;
  }
}

}  // namespace
}  // namespace marsupial::catenary
