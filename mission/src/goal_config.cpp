// GoalConfig: validation.
#include "marsupial/mission/goal_config.hpp"

#include "field_check.hpp"

namespace marsupial {

void GoalConfig::Validate() const {
  detail::RequireFinite("uav_position", p_WA);
  detail::RequirePositive("tolerance", tolerance);
}

}  // namespace marsupial
