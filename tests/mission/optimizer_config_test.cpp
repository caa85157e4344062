// Tests of OptimizerConfig.
#include "marsupial/mission/optimizer_config.hpp"

#include <gtest/gtest.h>

#include "marsupial/mission/input_error.hpp"

namespace marsupial {
namespace {

TEST(OptimizerConfig, DefaultsPassValidate) {
  EXPECT_NO_THROW(OptimizerConfig{}.Validate());
  EXPECT_NO_THROW(OptimizerWeights{}.Validate());
}

TEST(OptimizerConfig, ZeroWeightSwitchesAResidualOff) {
  OptimizerConfig optimizer;
  optimizer.weights.time = 0.0;
  EXPECT_NO_THROW(optimizer.Validate());
}

TEST(OptimizerConfig, NegativeWeightIsRejectedByName) {
  OptimizerConfig optimizer;
  optimizer.weights.tether_clearance = -2.0;
  try {
    optimizer.Validate();
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.field(), "weights.tether_clearance");
    EXPECT_EQ(error.value(), "-2");
  }
}

TEST(OptimizerConfig, ZeroIterationsAreRejected) {
  OptimizerConfig optimizer;
  optimizer.max_iterations = 0;
  EXPECT_THROW(optimizer.Validate(), InputError);
}

}  // namespace
}  // namespace marsupial
