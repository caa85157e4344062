#include "length_repair.hpp"

#include <algorithm>
#include <cmath>

namespace marsupial::planner {
namespace {

bool IsLengthKind(ViolationKind kind) {
  return kind == ViolationKind::kTetherTooShort || kind == ViolationKind::kTetherLoad;
}

// The waypoints a violation's run touches, as indices into the path.
std::pair<std::size_t, std::size_t> Touched(const Violation& v, std::size_t count) {
  const auto first = static_cast<std::size_t>(std::max(0.0, std::floor(v.first_waypoint)));
  const auto last = static_cast<std::size_t>(std::max(0.0, std::ceil(v.last_waypoint)));
  return {std::min(first, count - 1), std::min(last, count - 1)};
}

}  // namespace

std::optional<RepairedPath> RepairLengths(
    const Trajectory& trajectory,
    const VerifyReport& report,
    const std::function<VerifyReport(const Trajectory&)>& verify,
    const LengthRepairOptions& options) {
  RepairedPath path{trajectory, report};
  double margin = options.first_margin;
  for (int round = 0; round < options.rounds && !path.report.ok(); ++round, margin *= 2.0) {
    for (const Violation& v : path.report.violations) {
      if (!IsLengthKind(v.kind)) return std::nullopt;
    }
    for (const Violation& v : path.report.violations) {
      // Too short: the length less its rule [m]; too loaded: a load, which more slack lowers.
      const double shortfall = v.kind == ViolationKind::kTetherTooShort ? -v.worst_value : 0.0;
      const auto [first, last] = Touched(v, path.trajectory.points.size());
      for (std::size_t i = first; i <= last; ++i) {
        double& length = path.trajectory.points[i].tether_length;
        length += shortfall + margin;
        if (length > options.max_length) return std::nullopt;
      }
    }
    path.report = verify(path.trajectory);
  }
  if (!path.report.ok()) return std::nullopt;
  return path;
}

}  // namespace marsupial::planner
