// Tests of the tether displacement bound and the robust slack rule.
#include "marsupial/planner/robust_tether.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "marsupial/catenary/curve.hpp"
#include "marsupial/catenary/solver.hpp"

namespace marsupial::planner {
namespace {

// A displaced state of the ball x length interval: on the sphere or inside it, at L - δ, L + δ
// or between.
struct Displaced {
  Eigen::Vector3d p_WA;
  double length;
};
Displaced Displace(const TetherState& s, const TrackingTolerances& t, int k, std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Eigen::Vector3d u(normal(rng), normal(rng), normal(rng));
  u.normalize();
  const double radius = k % 2 == 0 ? t.uav : t.uav * std::cbrt(unit(rng));
  const double dl =
      k % 4 < 2 ? (k % 4 == 0 ? -t.length : t.length) : t.length * (2 * unit(rng) - 1);
  return {s.p_WA + radius * u, s.length + dl};
}

// For seeded random spans (1-14 m, any elevation) at lengths from the robust minimum to 1.3 x the
// distance, 200 displaced states each: every point of a displaced catenary is within the bound
// of the planned point at the same arclength fraction.
TEST(TetherDisplacementBound, CoversASeededSweepOfDisplacedStates) {
  std::mt19937_64 rng(15);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const TrackingTolerances tolerances;
  const int count = 41;
  double tightest = 0.0;
  for (int c = 0; c < 60; ++c) {
    const double span = 1.0 + 13.0 * unit(rng);
    const double elevation = (unit(rng) - 0.3) * 1.4;
    const double heading = 2 * M_PI * unit(rng);
    TetherState s;
    s.p_WO = Eigen::Vector3d(0, 0, 1.25);
    s.p_WA = s.p_WO + span * Eigen::Vector3d(std::cos(elevation) * std::cos(heading),
                                             std::cos(elevation) * std::sin(heading),
                                             std::sin(elevation));
    const double shortest = span + tolerances.uav + tolerances.length + 0.01;
    s.length = shortest + (0.3 * span) * unit(rng) * unit(rng);
    if (c % 3 == 0) s.ground_z = 0.0;
    const std::vector<double> bound = TetherDisplacementBound(s, tolerances, count);
    ASSERT_EQ(bound.size(), static_cast<std::size_t>(count));
    const catenary::Catenary planned =
        catenary::SolveCatenary({.p_WO = s.p_WO,
                                 .p_WA = s.p_WA,
                                 .length = s.length,
                                 .weight_per_length = s.weight_per_length,
                                 .ground_z = s.ground_z});
    for (int k = 0; k < 200; ++k) {
      const Displaced d = Displace(s, tolerances, k, rng);
      const catenary::Catenary shape =
          catenary::SolveCatenary({.p_WO = s.p_WO,
                                   .p_WA = d.p_WA,
                                   .length = d.length,
                                   .weight_per_length = s.weight_per_length,
                                   .ground_z = s.ground_z});
      for (int i = 0; i < count; ++i) {
        const double f = static_cast<double>(i) / (count - 1);
        const double moved = (catenary::PointAtArclength(shape, f * shape.length) -
                              catenary::PointAtArclength(planned, f * planned.length))
                                 .norm();
        EXPECT_LE(moved, bound[i]) << "span " << span << " length " << s.length << " point " << i;
        tightest = std::max(tightest, moved / bound[i]);
      }
    }
  }
  // The bound is not loose by much more than its factor.
  EXPECT_GT(tightest, 0.6);
}

TEST(TetherDisplacementBound, IsTheSlackAloneWithoutTolerances) {
  const TetherState s{.p_WO = {0, 0, 1}, .p_WA = {5, 0, 2}, .length = 5.5};
  for (const double b : TetherDisplacementBound(s, {.uav = 0.0, .length = 0.0}, 11))
    EXPECT_DOUBLE_EQ(b, kDisplacementSlack);
}

TEST(RobustSlack, IsTheShortestLengthLessTheLongestDistance) {
  const TetherState s{.p_WO = {0, 0, 0}, .p_WA = {3, 4, 0}, .length = 5.3};
  EXPECT_NEAR(RobustSlack(s, {.uav = 0.1, .length = 0.05}), 5.3 - 0.05 - 5.1, 1e-12);
}

}  // namespace
}  // namespace marsupial::planner
