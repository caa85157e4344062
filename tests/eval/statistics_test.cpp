// Tests of the series statistics, path lengths and tether length increments.
#include "marsupial/eval/statistics.hpp"

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace marsupial::eval {
namespace {

TEST(Summarize, OddAndEvenCountsHaveTheirMedians) {
  const std::vector<double> odd{5.0, 1.0, 3.0};
  const Statistics s = Summarize(odd);
  EXPECT_EQ(s.count, 3u);
  EXPECT_DOUBLE_EQ(s.mean, 3.0);
  EXPECT_DOUBLE_EQ(s.median, 3.0);
  EXPECT_DOUBLE_EQ(s.min, 1.0);
  EXPECT_DOUBLE_EQ(s.max, 5.0);
  const std::vector<double> even{4.0, 1.0, 2.0, 10.0};
  EXPECT_DOUBLE_EQ(Summarize(even).median, 3.0);
  EXPECT_DOUBLE_EQ(Summarize(even).mean, 4.25);
}

TEST(Summarize, LeavesOutNonFiniteValuesAndGivesNanWhenNothingIsLeft) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> values{nan, 2.0, std::numeric_limits<double>::infinity(), 4.0};
  EXPECT_EQ(Summarize(values).count, 2u);
  EXPECT_DOUBLE_EQ(Summarize(values).mean, 3.0);
  const std::vector<double> none{nan};
  EXPECT_TRUE(std::isnan(Summarize(none).median));
  EXPECT_TRUE(std::isnan(Summarize(std::vector<double>{}).mean));
}

TEST(PathLength, SumsSuccessiveDisplacements) {
  const std::vector<Eigen::Vector3d> square{
      {0, 0, 0}, {3, 0, 0}, {3, 4, 0}, {3, 4, 12}, {3, 4, 12}, {0, 0, 0}};
  EXPECT_DOUBLE_EQ(PathLength(square), 3.0 + 4.0 + 12.0 + 0.0 + 13.0);
  EXPECT_DOUBLE_EQ(PathLength(std::vector<Eigen::Vector3d>{{1, 2, 3}}), 0.0);
}

TEST(PathLength, ADenselySampledCircleMeasuresItsCircumference) {
  std::vector<Eigen::Vector3d> circle;
  const int n = 20000;
  for (int i = 0; i <= n; ++i) {
    const double angle = 2.0 * M_PI * i / n;
    circle.emplace_back(2.0 * std::cos(angle), 2.0 * std::sin(angle), 1.0);
  }
  EXPECT_NEAR(PathLength(circle), 4.0 * M_PI, 1e-6);
}

TEST(SumLengthChanges, SplitsIncrementsBySign) {
  const std::vector<double> lengths{1.0, 2.0, 1.5, 1.5, 4.0, 3.0};
  const LengthChanges c = SumLengthChanges(lengths);
  EXPECT_DOUBLE_EQ(c.released, 1.0 + 2.5);
  EXPECT_DOUBLE_EQ(c.collected, 0.5 + 1.0);
}

TEST(SumLengthChanges, ReleasedMinusCollectedIsTheNetChangeOverRandomSeries) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> length(0.5, 20.0);
  for (int trial = 0; trial < 100; ++trial) {
    std::vector<double> lengths(1 + trial);
    for (double& l : lengths) l = length(random);
    const LengthChanges c = SumLengthChanges(lengths);
    EXPECT_GE(c.released, 0.0);
    EXPECT_GE(c.collected, 0.0);
    EXPECT_NEAR(c.released - c.collected, lengths.back() - lengths.front(), 1e-9);
  }
}

TEST(DistanceToSegment, MeasuresToTheInteriorOrTheNearerEnd) {
  const Eigen::Vector3d a(0, 0, 0);
  const Eigen::Vector3d b(4, 0, 0);
  EXPECT_DOUBLE_EQ(DistanceToSegment({2, 3, 0}, a, b), 3.0);
  EXPECT_DOUBLE_EQ(DistanceToSegment({-3, 4, 0}, a, b), 5.0);
  EXPECT_DOUBLE_EQ(DistanceToSegment({7, 0, 4}, a, b), 5.0);
  EXPECT_DOUBLE_EQ(DistanceToSegment({1, 1, 1}, a, a), std::sqrt(3.0));
}

}  // namespace
}  // namespace marsupial::eval
