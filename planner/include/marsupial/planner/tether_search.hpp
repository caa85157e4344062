// FindShortestTether: the shortest tether length whose hanging shape keeps its clearance.
#pragma once

#include <functional>

namespace marsupial::planner {

/// How the length search steps and stops.
struct TetherSearchOptions {
  double first_step = 0.01;  ///< First scan step beyond the shortest length [m], > 0.
  double step_growth = 1.5;  ///< Each scan step is this times the previous one, >= 1.
  double max_step = 0.25;    ///< Scan steps never exceed this [m]: narrower windows may be missed.
  double tolerance = 0.004;  ///< Bisection stops when the bracket is this narrow [m], > 0.
};

/// What the search found.
struct TetherSearchResult {
  bool found = false;   ///< A length in [min_length, max_length] met the clearance.
  double length = 0.0;  ///< The shortest such length found [m] (valid when found).
  double margin = 0.0;  ///< margin(length): clearance beyond the required one [m].
  int evaluations = 0;  ///< Calls of the margin function.
};

/// Searches [min_length, max_length] for the shortest L with margin(L) >= 0, where margin(L) is
/// the tether's clearance minus the required one for a tether of length L. Scans upward from
/// min_length with geometrically growing steps (capped at options.max_step) until the margin
/// turns non-negative, then bisects the last bracket down to options.tolerance, so the result
/// lies within the tolerance of the first feasible boundary the scan meets.
TetherSearchResult FindShortestTether(const std::function<double(double length)>& margin,
                                      double min_length,
                                      double max_length,
                                      const TetherSearchOptions& options = {});

}  // namespace marsupial::planner
