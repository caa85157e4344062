// SolveCatenary: the shape of a tether hanging between two points, in every regime.
#pragma once

#include "marsupial/catenary/catenary.hpp"
#include "marsupial/catenary/problem.hpp"

namespace marsupial::catenary {

/// Solves the hanging tether of `problem` (length > 0, weight_per_length > 0, finite points).
/// Never fails: the status tells the regime (slack, taut, vertical, touches_ground).
Catenary SolveCatenary(const CatenaryProblem& problem);

}  // namespace marsupial::catenary
