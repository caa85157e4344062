// TetherConfig: validation.
#include "marsupial/mission/tether_config.hpp"

#include "field_check.hpp"

namespace marsupial {

using detail::RequireAtLeast;
using detail::RequireNonNegative;
using detail::RequirePositive;

void TetherConfig::Validate() const {
  RequirePositive("max_length", max_length);
  RequireAtLeast("min_slack_ratio", min_slack_ratio, 1.0);
  RequirePositive("linear_density", linear_density);
  detail::RequireInRange("element_length", element_length, 0.0, 0.2);
  RequirePositive("radius", radius);
  RequirePositive("joint_radius", joint_radius);
  RequireNonNegative("joint_damping", joint_damping);
  RequireNonNegative("joint_stiffness", joint_stiffness);
  RequireAtLeast("initial_free_elements", initial_free_elements, 1);
  detail::RequireInRange(
      "initial_free_element_length", initial_free_element_length, 0.0, element_length);
  RequireAtLeast("coiled_elements", coiled_elements, 0);
  RequirePositive("helix_radius", helix_radius);
  RequireNonNegative("clearance", clearance);
  RequireNonNegative("friction", friction);
  if (max_tension) RequirePositive("max_tension", *max_tension);
}

}  // namespace marsupial
