// Tests of GoalConfig.
#include "marsupial/mission/goal_config.hpp"

#include <gtest/gtest.h>

#include "marsupial/mission/input_error.hpp"

namespace marsupial {
namespace {

TEST(GoalConfig, DefaultsPassValidate) { EXPECT_NO_THROW(GoalConfig{}.Validate()); }

TEST(GoalConfig, ZeroToleranceIsRejected) {
  try {
    GoalConfig{.tolerance = 0.0}.Validate();
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.field(), "tolerance");
  }
}

}  // namespace
}  // namespace marsupial
