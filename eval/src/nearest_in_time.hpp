// NearestInTime: the recorded sample nearest to a time.
#pragma once

#include <algorithm>
#include <cstddef>
#include <iterator>
#include <vector>

namespace marsupial::eval {

/// Index of the sample nearest in time to `t`; samples (with a member `t`) are sorted by time.
/// Precondition: not empty.
template <class Sample>
std::size_t NearestInTime(const std::vector<Sample>& samples, double t) {
  const auto after = std::lower_bound(
      samples.begin(), samples.end(), t, [](const Sample& s, double time) { return s.t < time; });
  if (after == samples.begin()) return 0;
  if (after == samples.end()) return samples.size() - 1;
  const auto before = std::prev(after);
  return static_cast<std::size_t>((t - before->t <= after->t - t ? before : after) -
                                  samples.begin());
}

}  // namespace marsupial::eval
