// LoadWorld: the one place a scenario's world is built, for every command and caller.
#pragma once

#include "marsupial/maps/world.hpp"
#include "marsupial/mission/scenario.hpp"

namespace marsupial::pipeline {

/// The world of `scenario`: its map (an octree file, "builtin:<name>", or flat ground at z = 0
/// without obstacles when map.path is empty), its explicit map.obstacles and map.traversability
/// maps where given (else the companions beside the map, else derived), unknown space as
/// map.unknown_space says, and the distance field over scenario.workspace. Throws InputError for
/// a bad file or option, and for a map without drivable ground inside the workspace.
maps::World LoadWorld(const Scenario& scenario);

/// What the simulator and the evaluator see of `world`: null for a scenario without a map (they
/// use the ground plane z = 0, as the reference simulator does), else `world`.
const maps::World* SimulatedWorld(const Scenario& scenario, const maps::World& world);

}  // namespace marsupial::pipeline
