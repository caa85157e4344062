// The tether length search: a scan with growing steps, then bisection on the clearance boundary.
#include "marsupial/planner/tether_search.hpp"

#include <algorithm>
#include <cassert>

namespace marsupial::planner {

TetherSearchResult FindShortestTether(const std::function<double(double length)>& margin,
                                      double min_length,
                                      double max_length,
                                      const TetherSearchOptions& options) {
  assert(options.first_step > 0.0 && options.step_growth >= 1.0 && options.tolerance > 0.0);
  TetherSearchResult result;
  if (!(max_length >= min_length)) return result;
  auto evaluate = [&](double length) {
    ++result.evaluations;
    return margin(length);
  };
  double low = min_length;
  const double low_margin = evaluate(low);
  if (low_margin >= 0.0) {
    result.found = true;
    result.length = low;
    result.margin = low_margin;
    return result;
  }
  // Scan upward until the margin turns non-negative or the longest length has failed.
  double step = options.first_step;
  double high = low;
  double high_margin = low_margin;
  while (!(high_margin >= 0.0)) {
    low = high;
    if (low >= max_length) return result;
    high = std::min(low + step, max_length);
    high_margin = evaluate(high);
    step = std::min(step * options.step_growth, options.max_step);
  }
  // Bisect the bracket (low infeasible, high feasible).
  while (high - low > options.tolerance) {
    const double mid = 0.5 * (low + high);
    const double mid_margin = evaluate(mid);
    if (mid_margin >= 0.0) {
      high = mid;
      high_margin = mid_margin;
    } else {
      low = mid;
    }
  }
  result.found = true;
  result.length = high;
  result.margin = high_margin;
  return result;
}

}  // namespace marsupial::planner
