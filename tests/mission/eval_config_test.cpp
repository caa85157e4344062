// Tests of EvalConfig.
#include "marsupial/mission/eval_config.hpp"

#include <string>

#include <gtest/gtest.h>

#include "marsupial/mission/input_error.hpp"

namespace marsupial {
namespace {

TEST(EvalConfig, DefaultsPassValidate) { EXPECT_NO_THROW(EvalConfig{}.Validate()); }

TEST(EvalConfig, NegativeSlackIsRejectedWithItsRule) {
  try {
    EvalConfig{.clearance_slack = -0.01}.Validate();
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.field(), "clearance_slack");
    EXPECT_EQ(std::string(error.what()), "clearance_slack = -0.01: must be >= 0");
  }
}

TEST(EvalConfig, ZeroTrackingLimitIsRejected) {
  try {
    EvalConfig{.length_tracking_limit = 0.0}.Validate();
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.field(), "length_tracking_limit");
  }
}

}  // namespace
}  // namespace marsupial
