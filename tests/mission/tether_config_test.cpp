// Tests of TetherConfig.
#include "marsupial/mission/tether_config.hpp"

#include <gtest/gtest.h>

#include "marsupial/mission/input_error.hpp"

namespace marsupial {
namespace {

TEST(TetherConfig, DefaultsPassValidate) { EXPECT_NO_THROW(TetherConfig{}.Validate()); }

TEST(TetherConfig, DefaultsMatchThePapersTable) {
  const TetherConfig tether;
  EXPECT_NEAR(tether.linear_density * tether.element_length, 0.01, 1e-15);
  EXPECT_NEAR(tether.WeightPerLength(), 0.01 / 0.15 * 9.80665, 1e-12);
  EXPECT_NEAR(tether.InitialLength(), 18.95, 1e-12);
}

TEST(TetherConfig, ElementLongerThanTwentyCentimetresIsRejected) {
  TetherConfig tether;
  tether.element_length = 0.25;
  try {
    tether.Validate();
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.field(), "element_length");
    EXPECT_EQ(error.value(), "0.25");
    EXPECT_EQ(error.rule(), "must be > 0 and <= 0.2");
  }
}

TEST(TetherConfig, SlackRatioBelowOneIsRejected) {
  TetherConfig tether;
  tether.min_slack_ratio = 0.99;
  EXPECT_THROW(tether.Validate(), InputError);
}

TEST(TetherConfig, FreeElementsLongerThanElementsAreRejected) {
  TetherConfig tether;
  tether.initial_free_element_length = 0.16;
  EXPECT_THROW(tether.Validate(), InputError);
}

}  // namespace
}  // namespace marsupial
