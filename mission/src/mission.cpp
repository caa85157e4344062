// Mission: validation.
#include "marsupial/mission/mission.hpp"

#include <cmath>
#include <string>

#include "field_check.hpp"

namespace marsupial {
namespace {

void RequireFinitePosition(const std::string& block, std::size_t k, const Eigen::Vector3d& p) {
  static constexpr const char* kAxes[] = {"x", "y", "z"};
  for (int axis = 0; axis < 3; ++axis) {
    if (!std::isfinite(p[axis])) {
      throw InputError(block + ".poses" + std::to_string(k) + ".pose.position." + kAxes[axis],
                       detail::FormatNumber(p[axis]),
                       "must be finite");
    }
  }
}

}  // namespace

bool Mission::HasTimes() const {
  if (waypoints.empty()) return false;
  for (const Waypoint& waypoint : waypoints) {
    if (!waypoint.time_s) return false;
  }
  return true;
}

void Mission::Validate() const {
  if (waypoints.empty()) throw InputError("marsupial_ugv", "", "must hold at least one waypoint");
  const bool timed = waypoints.front().time_s.has_value();
  for (std::size_t k = 0; k < waypoints.size(); ++k) {
    const Waypoint& waypoint = waypoints[k];
    const std::string index = std::to_string(k);
    RequireFinitePosition("marsupial_ugv", k, waypoint.p_WG);
    if (!std::isfinite(waypoint.yaw_WG)) {
      throw InputError("marsupial_ugv.poses" + index + ".pose.orientation",
                       "yaw " + detail::FormatNumber(waypoint.yaw_WG),
                       "must be finite");
    }
    RequireFinitePosition("marsupial_uav", k, waypoint.p_WA);
    const std::string length_field = "tether.length" + index + ".length";
    if (!(std::isfinite(waypoint.tether_length) && waypoint.tether_length > 0.0)) {
      throw InputError(length_field, detail::FormatNumber(waypoint.tether_length), "must be > 0");
    }
    const std::string time_field = "time.time" + index + ".time";
    if (waypoint.time_s.has_value() != timed) {
      throw InputError(time_field,
                       "",
                       timed ? "is missing: give every waypoint a time or none"
                             : "given: give every waypoint a time or none");
    }
    if (!timed) continue;
    const double t = *waypoint.time_s;
    if (!(std::isfinite(t) && t >= 0.0)) {
      throw InputError(time_field, detail::FormatNumber(t), "must be >= 0");
    }
    if (k > 0 && t < *waypoints[k - 1].time_s) {
      throw InputError(
          time_field,
          detail::FormatNumber(t),
          "must be >= the previous time " + detail::FormatNumber(*waypoints[k - 1].time_s));
    }
  }
}

}  // namespace marsupial
