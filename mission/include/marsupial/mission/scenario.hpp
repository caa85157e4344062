// Scenario: everything one planning and simulation run needs, as plain data.
#pragma once

#include <cstdint>

#include "marsupial/mission/box.hpp"
#include "marsupial/mission/eval_config.hpp"
#include "marsupial/mission/goal_config.hpp"
#include "marsupial/mission/map_config.hpp"
#include "marsupial/mission/optimizer_config.hpp"
#include "marsupial/mission/planner_config.hpp"
#include "marsupial/mission/robot_config.hpp"
#include "marsupial/mission/sim_config.hpp"
#include "marsupial/mission/start_config.hpp"
#include "marsupial/mission/tether_config.hpp"

namespace marsupial {

/// A scenario: map, workspace, start, goal, robots, tether, planner, optimiser, simulator,
/// evaluation, seed.
struct Scenario {
  MapConfig map{};
  /// Where the UAV may fly and the planner samples [m].
  Box workspace{.min = Eigen::Vector3d(-10.0, -10.0, 0.0),
                .max = Eigen::Vector3d(10.0, 10.0, 10.0)};
  StartConfig start{};
  GoalConfig goal{};
  RobotConfig robot{};
  TetherConfig tether{};
  PlannerConfig planner{};
  OptimizerConfig optimizer{};
  SimConfig sim{};
  EvalConfig eval{};       ///< How the run is judged against its plan.
  std::uint64_t seed = 0;  ///< Seed of every random choice in the run.

  /// Validates every block (errors name it: "sim.step") and the rules that join blocks:
  /// tether.max_length and the initial tether fit on the drum.
  void Validate() const;
  bool operator==(const Scenario&) const = default;
};

template <class V>
void VisitFields(Scenario& c, V&& v) {
  v("map", c.map);
  v("workspace", c.workspace);
  v("start", c.start);
  v("goal", c.goal);
  v("robot", c.robot);
  v("tether", c.tether);
  v("planner", c.planner);
  v("optimizer", c.optimizer);
  v("sim", c.sim);
  v("eval", c.eval);
  v("seed", c.seed);
}

}  // namespace marsupial
