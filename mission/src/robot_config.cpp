// RobotConfig: validation of the UGV, UAV and winch parameters.
#include "marsupial/mission/robot_config.hpp"

#include "field_check.hpp"

namespace marsupial {

using detail::RequireAtLeast;
using detail::RequireNonNegative;
using detail::RequirePositive;

void UgvConfig::Validate() const {
  for (int axis = 0; axis < 3; ++axis) {
    if (!(std::isfinite(body_size[axis]) && body_size[axis] > 0.0)) {
      throw InputError("body_size", detail::FormatVector(body_size), "must be > 0 on every axis");
    }
  }
  RequirePositive("mass", mass);
  RequirePositive("cruise_speed", cruise_speed);
  RequireAtLeast("max_speed", max_speed, cruise_speed);
  RequirePositive("max_accel", max_accel);
  RequirePositive("max_yaw_rate", max_yaw_rate);
  RequireNonNegative("clearance", clearance);
}

void UavConfig::Validate() const {
  RequirePositive("mass", mass);
  RequirePositive("radius", radius);
  RequirePositive("cruise_speed", cruise_speed);
  RequireAtLeast("max_speed", max_speed, cruise_speed);
  RequirePositive("max_accel", max_accel);
  RequireNonNegative("slow_down_distance", slow_down_distance);
  if (!(std::isfinite(thrust_headroom) && thrust_headroom > 1.0)) {
    throw InputError("thrust_headroom", detail::FormatNumber(thrust_headroom), "must be > 1");
  }
  RequireNonNegative("clearance", clearance);
}

void WinchConfig::Validate() const {
  RequirePositive("drum_radius", drum_radius);
  RequirePositive("max_rate", max_rate);
  RequirePositive("max_accel", max_accel);
  RequirePositive("capacity", capacity);
  detail::RequireFinite("outlet", p_GO);
  detail::RequireFinite("platform", p_GP);
  RequirePositive("platform_radius", platform_radius);
}

void RobotConfig::Validate() const {
  detail::ValidatePart("ugv", ugv);
  detail::ValidatePart("uav", uav);
  detail::ValidatePart("winch", winch);
}

}  // namespace marsupial
