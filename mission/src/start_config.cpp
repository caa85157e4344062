// StartConfig: validation.
#include "marsupial/mission/start_config.hpp"

#include "field_check.hpp"

namespace marsupial {

void StartConfig::Validate() const {
  detail::RequireFinite("ugv_position", p_WG_xy);
  detail::RequireFinite("ugv_yaw", yaw_WG);
  if (p_WA) detail::RequireFinite("uav_position", *p_WA);
}

}  // namespace marsupial
