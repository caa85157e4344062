// Stops at a path's corners, so that its time law follows the straight motions between them.
#pragma once

#include <cstddef>
#include <vector>

#include "trajectory_optimizer.hpp"

namespace marsupial::planner {

/// The path with every point listed in `corners` (ascending indices, not the ends) held for
/// `dwell_s`: a second point equal to it follows, `dwell_s` later. The time law's slopes are
/// zero at both copies (a zero secant on one side), so on each segment between stops every
/// channel (UGV, UAV, tether length) advances by the same fraction at every instant, along the
/// straight motion the sampler checked, instead of each turning the corner at its own pace.
Trajectory StopAtCorners(const Trajectory& path,
                         const std::vector<std::size_t>& corners,
                         double dwell_s);

}  // namespace marsupial::planner
