// BuiltinScenario: the scenario of a world built in code, for runs without a scenario file.
#pragma once

#include <string>

#include "marsupial/mission/scenario.hpp"

namespace marsupial::pipeline {

/// The scenario of built-in world `name` (maps::BuiltinWorldNames()): its map, workspace, start
/// and goal, defaults elsewhere. Throws InputError (field `field`) for an unknown name.
Scenario BuiltinScenario(const std::string& name, const std::string& field = "--world");

}  // namespace marsupial::pipeline
