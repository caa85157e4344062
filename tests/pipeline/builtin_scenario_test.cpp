// BuiltinScenario: a built-in world's query as a scenario, and the error for an unknown name.
#include "marsupial/pipeline/builtin_scenario.hpp"

#include <gtest/gtest.h>

#include "marsupial/maps/builtin_worlds.hpp"
#include "marsupial/mission/input_error.hpp"

namespace marsupial::pipeline {
namespace {

TEST(BuiltinScenario, CarriesTheWorldsMapWorkspaceStartAndGoal) {
  for (const std::string& name : maps::BuiltinWorldNames()) {
    const Scenario s = BuiltinScenario(name);
    const maps::BuiltinWorld world = maps::MakeBuiltinWorld(name, maps::DefaultBuiltinWorldDir());
    EXPECT_EQ(s.map.path, "builtin:" + name);
    EXPECT_EQ(s.workspace, world.workspace);
    EXPECT_EQ(s.start.p_WG_xy, world.ugv_start.head<2>());
    EXPECT_EQ(s.goal.p_WA, world.uav_goal);
    EXPECT_NO_THROW(s.Validate());
  }
}

TEST(BuiltinScenario, UnknownNameNamesTheFieldAndTheChoices) {
  try {
    BuiltinScenario("moon", "--world");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "--world");
    EXPECT_EQ(e.value(), "moon");
    EXPECT_NE(std::string(e.what()).find("open_field"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace marsupial::pipeline
