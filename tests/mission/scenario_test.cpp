// Tests of Scenario validation.
#include "marsupial/mission/scenario.hpp"

#include <gtest/gtest.h>

#include "marsupial/mission/input_error.hpp"

namespace marsupial {
namespace {

TEST(Scenario, DefaultsPassValidate) { EXPECT_NO_THROW(Scenario{}.Validate()); }

TEST(Scenario, ErrorsNameTheBlock) {
  Scenario scenario;
  scenario.sim.step_s = -1.0;
  try {
    scenario.Validate();
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_STREQ(error.what(), "sim.step = -1: must be > 0");
  }
}

TEST(Scenario, TetherLongerThanTheDrumIsRejected) {
  Scenario scenario;
  scenario.tether.max_length = 20.0;
  try {
    scenario.Validate();
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.field(), "tether.max_length");
  }
}

TEST(Scenario, InitialCoilLargerThanTheDrumIsRejected) {
  Scenario scenario;
  scenario.tether.coiled_elements = 124;
  try {
    scenario.Validate();
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.field(), "tether.coiled_elements");
  }
}

TEST(Scenario, VisitFieldsNamesEveryBlock) {
  Scenario scenario;
  std::vector<std::string> names;
  VisitFields(scenario, [&](const char* name, auto&) { names.emplace_back(name); });
  const std::vector<std::string> expected = {"map",
                                             "workspace",
                                             "start",
                                             "goal",
                                             "robot",
                                             "tether",
                                             "planner",
                                             "optimizer",
                                             "sim",
                                             "eval",
                                             "seed"};
  EXPECT_EQ(names, expected);
}

}  // namespace
}  // namespace marsupial
