// PlannerConfig: validation.
#include "marsupial/mission/planner_config.hpp"

#include "field_check.hpp"

namespace marsupial {

using detail::RequireNonNegative;
using detail::RequirePositive;

void PlannerConfig::Validate() const {
  if (EnumName(planner).empty())
    throw InputError("planner", std::to_string(static_cast<int>(planner)), EnumRule<PlannerKind>());
  RequirePositive("time_limit", time_limit_s);
  if (EnumName(stop_rule).empty())
    throw InputError(
        "stop_rule", std::to_string(static_cast<int>(stop_rule)), EnumRule<StopRule>());
  detail::RequireAtLeast("iterations", iterations, 1);
  RequirePositive("convergence_ratio", convergence_ratio);
  RequirePositive("convergence_window", convergence_window_s);
  RequireNonNegative("ugv_cost_weight", ugv_cost_weight);
  RequireNonNegative("uav_cost_weight", uav_cost_weight);
  if (ugv_cost_weight == 0.0 && uav_cost_weight == 0.0) {
    throw InputError("uav_cost_weight", "0", "must be > 0 when ugv_cost_weight is 0");
  }
  RequirePositive("motion_check_resolution", motion_check_resolution);
  RequirePositive("length_search_tolerance", length_search_tolerance);
  RequireNonNegative("uav_tracking_tolerance", uav_tracking_tolerance);
  RequireNonNegative("length_tracking_tolerance", length_tracking_tolerance);
}

}  // namespace marsupial
