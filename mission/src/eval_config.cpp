// EvalConfig: validation.
#include "marsupial/mission/eval_config.hpp"

#include "field_check.hpp"

namespace marsupial {

void EvalConfig::Validate() const {
  detail::RequireNonNegative("clearance_slack", clearance_slack);
  detail::RequirePositive("uav_tracking_limit", uav_tracking_limit);
  detail::RequirePositive("ugv_tracking_limit", ugv_tracking_limit);
  detail::RequirePositive("length_tracking_limit", length_tracking_limit);
}

}  // namespace marsupial
