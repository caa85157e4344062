// What ExactChain's sources share: the rows of its banded system and the contacts' tolerance.
#pragma once

#include <cstddef>

namespace marsupial::sim {

/// Rows of the unknowns in the chain's right-hand side and solution: joint impulse P_j at 2j,
/// angular velocity w_i at 2i + 1.
inline std::size_t ImpulseRow(int j) { return 2 * static_cast<std::size_t>(j); }
inline std::size_t SpinRow(int i) { return ImpulseRow(i) + 1; }

/// Contact iterations stop once no contact's velocity would change by more than this [m/s].
inline constexpr double kContactVelocityTolerance = 1e-5;

}  // namespace marsupial::sim
