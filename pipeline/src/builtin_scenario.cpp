// BuiltinScenario: a built-in world's map, workspace, start and goal as a scenario.
#include "marsupial/pipeline/builtin_scenario.hpp"

#include "marsupial/maps/builtin_worlds.hpp"
#include "marsupial/mission/input_error.hpp"

namespace marsupial::pipeline {

Scenario BuiltinScenario(const std::string& name, const std::string& field) {
  if (!maps::IsBuiltinWorld(name)) {
    std::string names;
    for (const std::string& n : maps::BuiltinWorldNames()) names += (names.empty() ? "" : "|") + n;
    throw InputError(field, name, "must be one of " + names);
  }
  const maps::BuiltinWorld world = maps::MakeBuiltinWorld(name, maps::DefaultBuiltinWorldDir());
  Scenario s;
  s.map.path = "builtin:" + name;
  s.workspace = world.workspace;
  s.start.p_WG_xy = world.ugv_start.head<2>();
  s.start.yaw_WG = world.ugv_start_yaw;
  s.goal.p_WA = world.uav_goal;
  return s;
}

}  // namespace marsupial::pipeline
