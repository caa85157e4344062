// Scenario: validation of every block and of the rules that join them.
#include "marsupial/mission/scenario.hpp"

#include "field_check.hpp"

namespace marsupial {

void Scenario::Validate() const {
  detail::ValidatePart("map", map);
  detail::ValidatePart("workspace", workspace);
  detail::ValidatePart("start", start);
  detail::ValidatePart("goal", goal);
  detail::ValidatePart("robot", robot);
  detail::ValidatePart("tether", tether);
  detail::ValidatePart("planner", planner);
  detail::ValidatePart("optimizer", optimizer);
  detail::ValidatePart("sim", sim);
  detail::ValidatePart("eval", eval);

  // The drum must hold the usable tether and the tether the simulator starts with.
  const double capacity = robot.winch.capacity;
  const double slack = 1e-9 * capacity;
  if (tether.max_length > capacity + slack) {
    throw InputError("tether.max_length",
                     detail::FormatNumber(tether.max_length),
                     "must be <= robot.winch.capacity = " + detail::FormatNumber(capacity));
  }
  if (tether.InitialLength() > capacity + slack) {
    throw InputError("tether.coiled_elements",
                     std::to_string(tether.coiled_elements),
                     "the initial tether (" + detail::FormatNumber(tether.InitialLength()) +
                         " m) must fit robot.winch.capacity = " + detail::FormatNumber(capacity));
  }
}

}  // namespace marsupial
