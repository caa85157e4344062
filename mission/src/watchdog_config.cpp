// WatchdogConfig: validation.
#include "marsupial/mission/watchdog_config.hpp"

#include "field_check.hpp"

namespace marsupial {

void WatchdogConfig::Validate() const {
  detail::RequirePositive("below_ground_depth", below_ground_depth_m);
  detail::RequirePositive("below_ground_hold", below_ground_hold_s);
  detail::RequireNonNegative("workspace_margin", workspace_margin_m);
  detail::RequirePositive("stall_time", stall_time_s);
}

}  // namespace marsupial
