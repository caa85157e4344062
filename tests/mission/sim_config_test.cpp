// Tests of SimConfig.
#include "marsupial/mission/sim_config.hpp"

#include <gtest/gtest.h>

#include "marsupial/mission/input_error.hpp"

namespace marsupial {
namespace {

TEST(SimConfig, DefaultsPassValidate) {
  EXPECT_NO_THROW(SimConfig{}.Validate());
  EXPECT_NO_THROW(ControllerGains{}.Validate());
}

TEST(SimConfig, NegativeStepIsRejectedByItsKey) {
  SimConfig sim;
  sim.step_s = -1.0;
  try {
    sim.Validate();
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_STREQ(error.what(), "step = -1: must be > 0");
  }
}

TEST(SimConfig, GainErrorsNameTheBlock) {
  SimConfig sim;
  sim.gains.winch.length = 0.0;
  try {
    sim.Validate();
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.field(), "gains.winch.length");
  }
}

TEST(SimConfig, RttaFactorBelowOneIsRejected) {
  SimConfig sim;
  sim.rtta_k = 0.9;
  EXPECT_THROW(sim.Validate(), InputError);
}

TEST(SimConfig, EnumNames) {
  EXPECT_EQ(EnumName(TetherBackend::kExact), "exact");
  EXPECT_EQ(EnumFromName<WinchMode>("ptr"), WinchMode::kPtr);
}

}  // namespace
}  // namespace marsupial
