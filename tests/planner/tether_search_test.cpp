// Tests of the tether length search: scan with growing steps, then bisection.
#include "marsupial/planner/tether_search.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace marsupial::planner {
namespace {

TEST(FindShortestTether, ShortestLengthFeasibleIsReturnedAtOnce) {
  const TetherSearchResult r = FindShortestTether([](double) { return 0.1; }, 4.0, 10.0);
  ASSERT_TRUE(r.found);
  EXPECT_DOUBLE_EQ(r.length, 4.0);
  EXPECT_EQ(r.evaluations, 1);
}

TEST(FindShortestTether, FindsAMonotoneBoundaryWithinTheTolerance) {
  TetherSearchOptions options;
  options.tolerance = 0.001;
  const TetherSearchResult r =
      FindShortestTether([](double length) { return length - 5.3217; }, 4.0, 10.0, options);
  ASSERT_TRUE(r.found);
  EXPECT_GE(r.length, 5.3217);
  EXPECT_LE(r.length, 5.3217 + options.tolerance);
  EXPECT_GE(r.margin, 0.0);
}

TEST(FindShortestTether, ReportsNoLengthWhenEveryLengthFails) {
  int calls = 0;
  const TetherSearchResult r = FindShortestTether(
      [&](double) {
        ++calls;
        return -1.0;
      },
      2.0,
      8.0);
  EXPECT_FALSE(r.found);
  EXPECT_EQ(r.evaluations, calls);
  // Growing steps capped at 0.25 m: far fewer calls than a 5 mm ladder (1200).
  EXPECT_LT(calls, 40);
}

TEST(FindShortestTether, TheLongestLengthIsTried) {
  const TetherSearchResult r =
      FindShortestTether([](double length) { return length >= 8.0 ? 0.0 : -1.0; }, 2.0, 8.0);
  ASSERT_TRUE(r.found);
  EXPECT_DOUBLE_EQ(r.length, 8.0);
}

TEST(FindShortestTether, EmptyRangeFindsNothing) {
  EXPECT_FALSE(FindShortestTether([](double) { return 1.0; }, 5.0, 4.0).found);
}

TEST(FindShortestTether, FindsTheFirstWindowOfAWindowedMargin) {
  // Feasible only for L in [6.4, 6.9] and beyond 9: the first window is the answer.
  const auto margin = [](double length) {
    return (length >= 6.4 && length <= 6.9) || length >= 9.0 ? 0.05 : -0.05;
  };
  const TetherSearchResult r = FindShortestTether(margin, 5.0, 12.0);
  ASSERT_TRUE(r.found);
  EXPECT_GE(r.length, 6.4);
  EXPECT_LE(r.length, 6.4 + 0.005);
}

TEST(FindShortestTether, SeededSweepAgainstAFineScan) {
  // Margins with one boundary L* drawn at random; the search must land within the tolerance.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> boundary(1.0, 15.0);
  for (int i = 0; i < 200; ++i) {
    const double l_star = boundary(rng);
    const TetherSearchResult r =
        FindShortestTether([&](double length) { return std::tanh(length - l_star); }, 1.0, 15.0);
    ASSERT_TRUE(r.found);
    EXPECT_GE(r.length, l_star - 1e-12);
    EXPECT_LE(r.length, l_star + 0.005);
  }
}

}  // namespace
}  // namespace marsupial::planner
