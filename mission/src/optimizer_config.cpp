// OptimizerConfig: validation.
#include "marsupial/mission/optimizer_config.hpp"

#include "field_check.hpp"

namespace marsupial {

void OptimizerWeights::Validate() const {
  OptimizerWeights copy = *this;
  VisitFields(copy,
              [](const char* name, double value) { detail::RequireNonNegative(name, value); });
}

void OptimizerConfig::Validate() const {
  detail::RequireAtLeast("max_iterations", max_iterations, 1);
  detail::ValidatePart("weights", weights);
}

}  // namespace marsupial
