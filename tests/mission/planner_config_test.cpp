// Tests of PlannerConfig.
#include "marsupial/mission/planner_config.hpp"

#include <gtest/gtest.h>

#include "marsupial/mission/input_error.hpp"

namespace marsupial {
namespace {

TEST(PlannerConfig, DefaultsPassValidate) { EXPECT_NO_THROW(PlannerConfig{}.Validate()); }

TEST(PlannerConfig, EveryPlannerHasAName) {
  for (const auto& [kind, name] : EnumNames<PlannerKind>::kNames) {
    EXPECT_EQ(EnumFromName<PlannerKind>(name), kind);
  }
  EXPECT_EQ(EnumName(PlannerKind::kInformedRrtStar), "informedrrtstar");
  EXPECT_EQ(EnumName(StopRule::kTimeLimit), "time_limit");
}

TEST(PlannerConfig, ZeroWeightsAreRejected) {
  PlannerConfig planner;
  planner.ugv_cost_weight = 0.0;
  EXPECT_NO_THROW(planner.Validate());
  planner.uav_cost_weight = 0.0;
  EXPECT_THROW(planner.Validate(), InputError);
}

TEST(PlannerConfig, ZeroIterationsAreRejected) {
  PlannerConfig planner;
  planner.iterations = 0;
  try {
    planner.Validate();
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_STREQ(error.what(), "iterations = 0: must be >= 1");
  }
}

}  // namespace
}  // namespace marsupial
