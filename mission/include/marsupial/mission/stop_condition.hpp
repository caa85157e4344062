// StopCondition: a caller's request that a long call (plan, simulate, run) stop early.
#pragma once

#include <functional>

namespace marsupial {

/// Polled by long calls; returns true once they should stop. Empty: never stop. It is called
/// from the calling thread only and must be cheap (an atomic load, a signal flag).
using StopCondition = std::function<bool()>;

/// True when `stop` is set and asks to stop.
inline bool ShouldStop(const StopCondition& stop) { return stop && stop(); }

}  // namespace marsupial
