// A few Coulomb contacts coupled through their dense Delassus matrix, solved by active sets.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

namespace marsupial::sim {

/// Most contacts a block holds.
inline constexpr int kBlockContactsMax = 16;
using BlockMatrix = Eigen::
    Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 3 * kBlockContactsMax, 3 * kBlockContactsMax>;
using BlockVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 3 * kBlockContactsMax, 1>;

/// How a contact meets Coulomb's law: not known yet, apart (no impulse), sticking (no velocity
/// error) or sliding (on its friction cone's boundary, against the slip).
enum class CoulombState : signed char { kUnknown, kApart, kStick, kSlide };
using CoulombStates = std::array<CoulombState, kBlockContactsMax>;

/// Finds the impulses `impulse` (three per contact, world frame) for which the velocity errors
/// u = e + W impulse obey Coulomb's law at every contact of unit normal `normals[c]`: the normal
/// impulse and error are non-negative with one of them zero, and the tangential impulse is
/// within `friction` times the normal one, with no tangential error inside the cone and against
/// the slip on its boundary. Starts from `impulse` and `states` (a contact of unknown state from
/// that of the impulse that would clear its own error alone) and returns the states found;
/// errors within `tolerance` [m/s] count as zero. Returns false when the states have not
/// settled (or cycle).
bool SolveCoulombBlock(const BlockMatrix& w,
                       const BlockVector& e,
                       const std::vector<Eigen::Vector3d>& normals,
                       double friction,
                       double tolerance,
                       BlockVector* impulse,
                       CoulombStates* states);

}  // namespace marsupial::sim
