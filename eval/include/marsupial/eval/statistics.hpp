// Statistics of recorded series: mean, median, extremes, path lengths, tether length changes.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include <Eigen/Core>

namespace marsupial::eval {

/// Summary of a series of values; every figure is NaN when the series is empty.
struct Statistics {
  std::size_t count = 0;
  double mean = 0.0;
  double median = 0.0;  ///< Mean of the two middle values for an even count.
  double min = 0.0;
  double max = 0.0;
};

/// Statistics of the finite values of `values` (NaN and infinities are left out).
Statistics Summarize(std::span<const double> values);

/// Sum of the Euclidean distances between successive points [m] (the paper's dist_ugv, dist_uav).
double PathLength(std::span<const Eigen::Vector3d> points);

/// The paper's tether_released and tether_collected [m].
struct LengthChanges {
  double released = 0.0;   ///< Sum of the positive increments of the length.
  double collected = 0.0;  ///< Sum of the magnitudes of the negative increments.
};

/// Sums the increments between successive lengths [m].
LengthChanges SumLengthChanges(std::span<const double> lengths);

/// Distance [m] from `p` to the segment [a, b] (to a when a == b).
double DistanceToSegment(const Eigen::Vector3d& p,
                         const Eigen::Vector3d& a,
                         const Eigen::Vector3d& b);

}  // namespace marsupial::eval
