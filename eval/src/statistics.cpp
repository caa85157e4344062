// Mean, median, extremes, path lengths and length increments of recorded series.
#include "marsupial/eval/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace marsupial::eval {

Statistics Summarize(std::span<const double> values) {
  std::vector<double> finite;
  finite.reserve(values.size());
  for (const double v : values) {
    if (std::isfinite(v)) finite.push_back(v);
  }
  Statistics s;
  s.count = finite.size();
  if (finite.empty()) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    s.mean = s.median = s.min = s.max = nan;
    return s;
  }
  std::sort(finite.begin(), finite.end());
  double sum = 0.0;
  for (const double v : finite) sum += v;
  s.mean = sum / static_cast<double>(finite.size());
  const std::size_t half = finite.size() / 2;
  s.median = finite.size() % 2 == 1 ? finite[half] : 0.5 * (finite[half - 1] + finite[half]);
  s.min = finite.front();
  s.max = finite.back();
  return s;
}

double PathLength(std::span<const Eigen::Vector3d> points) {
  double length = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) length += (points[i] - points[i - 1]).norm();
  return length;
}

LengthChanges SumLengthChanges(std::span<const double> lengths) {
  LengthChanges changes;
  for (std::size_t i = 1; i < lengths.size(); ++i) {
    const double step = lengths[i] - lengths[i - 1];
    if (step > 0.0) {
      changes.released += step;
    } else {
      changes.collected -= step;
    }
  }
  return changes;
}

double DistanceToSegment(const Eigen::Vector3d& p,
                         const Eigen::Vector3d& a,
                         const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double ab2 = ab.squaredNorm();
  if (ab2 == 0.0) return (p - a).norm();
  const double s = std::clamp((p - a).dot(ab) / ab2, 0.0, 1.0);
  return (p - (a + s * ab)).norm();
}

}  // namespace marsupial::eval
