// SimConfig: validation.
#include "marsupial/mission/sim_config.hpp"

#include "field_check.hpp"

namespace marsupial {

using detail::RequireAtLeast;
using detail::RequireNonNegative;
using detail::RequirePositive;

void UavControllerGains::Validate() const {
  RequirePositive("position", position);
  RequirePositive("velocity", velocity);
  RequirePositive("attitude", attitude);
  RequirePositive("rate", rate);
  RequirePositive("yaw", yaw);
  RequirePositive("observer", observer);
}

void UgvControllerGains::Validate() const {
  RequirePositive("position", position);
  RequirePositive("yaw", yaw);
}

void WinchControllerGains::Validate() const { RequirePositive("length", length); }

void ControllerGains::Validate() const {
  detail::ValidatePart("uav", uav);
  detail::ValidatePart("ugv", ugv);
  detail::ValidatePart("winch", winch);
}

void SimConfig::Validate() const {
  if (EnumName(backend).empty())
    throw InputError(
        "backend", std::to_string(static_cast<int>(backend)), EnumRule<TetherBackend>());
  RequirePositive("step", step_s);
  RequireAtLeast("ode_iterations", ode_iterations, 1);
  RequirePositive("tether_max_step", tether_max_step_s);
  if (EnumName(ode_joint).empty())
    throw InputError(
        "ode_joint", std::to_string(static_cast<int>(ode_joint)), EnumRule<OdeJoint>());
  if (EnumName(tracking).empty())
    throw InputError(
        "tracking", std::to_string(static_cast<int>(tracking)), EnumRule<TrackingMode>());
  if (EnumName(winch_mode).empty())
    throw InputError(
        "winch_mode", std::to_string(static_cast<int>(winch_mode)), EnumRule<WinchMode>());
  RequireAtLeast("rtta_k", rtta_k, 1.0);
  RequireNonNegative("short_length_margin", short_length_margin);
  RequirePositive("uav_tolerance", uav_tolerance);
  RequirePositive("ugv_tolerance", ugv_tolerance);
  RequirePositive("tether_tolerance", tether_tolerance);
  RequirePositive("waypoint_timeout", waypoint_timeout_s);
  RequirePositive("arrival_window", arrival_window_s);
  RequireNonNegative("settle_time", settle_time_s);
  RequirePositive("robot_rate", robot_rate_hz);
  RequirePositive("tether_rate", tether_rate_hz);
  RequirePositive("max_sim_time", max_sim_time_s);
  RequirePositive("takeoff_timeout", takeoff_timeout_s);
  detail::ValidatePart("watchdogs", watchdogs);
  detail::ValidatePart("gains", gains);
}

}  // namespace marsupial
