// Lengthening a path where its exact check finds the tether too short or too loaded.
#pragma once

#include <functional>
#include <optional>

#include "marsupial/planner/verify.hpp"

#include "trajectory_optimizer.hpp"

namespace marsupial::planner {

/// A repaired path and its exact check.
struct RepairedPath {
  Trajectory trajectory;
  VerifyReport report;
};

/// How far the repair lengthens.
struct LengthRepairOptions {
  double max_length = 0.0;     ///< No waypoint's tether grows beyond this [m].
  double first_margin = 0.01;  ///< Beyond the shortfall, doubled each round [m].
  int rounds = 4;
};

/// The sampler checks states and straight motions between them; the exact check follows the
/// time law, whose length can dip below the slack rule, or whose load can pass its limit,
/// between two checked states. Lengthens the waypoints of each tether-too-short or tether-load
/// run by its shortfall plus a margin and checks again, for a few rounds. Nothing when the
/// check finds any other violation or the lengths would pass max_length.
std::optional<RepairedPath> RepairLengths(
    const Trajectory& trajectory,
    const VerifyReport& report,
    const std::function<VerifyReport(const Trajectory&)>& verify,
    const LengthRepairOptions& options);

}  // namespace marsupial::planner
