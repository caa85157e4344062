// SimFlags: the simulator flags `simulate` and `run` share, applied to a scenario's sim block.
#pragma once

#include <string>

#include "marsupial/mission/sim_config.hpp"

namespace marsupial::cli {

/// --tracking, --winch and --backend as given (empty: not given).
struct SimFlags {
  std::string tracking;
  std::string winch;
  std::string backend;
};

/// Sets the given flags on `sim`. `mission_has_times` resolves `auto` tracking. Throws
/// InputError for a bad value, and for --winch when the tracking is (or resolves to)
/// `trajectory`: the winch then follows the time law's length.
void ApplySimFlags(const SimFlags& flags, bool mission_has_times, SimConfig* sim);

}  // namespace marsupial::cli
