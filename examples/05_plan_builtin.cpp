// Example 05: plan the built-in open_field world and print what the planner did.
#include <iostream>

#include "marsupial/maps/builtin_worlds.hpp"
#include "marsupial/maps/world.hpp"
#include "marsupial/planner/plan.hpp"

int main() {
  using namespace marsupial;  // NOLINT(google-build-using-namespace): a short example
  const maps::BuiltinWorld builtin =
      maps::MakeBuiltinWorld("open_field", maps::DefaultBuiltinWorldDir());
  const maps::World world = maps::LoadWorld(builtin.map_path, builtin.workspace);

  Scenario scenario;
  scenario.workspace = builtin.workspace;
  scenario.start.p_WG_xy = builtin.ugv_start.head<2>();
  scenario.start.yaw_WG = builtin.ugv_start_yaw;
  scenario.goal.p_WA = builtin.uav_goal;
  scenario.seed = 5;

  const planner::PlanResult result = planner::Plan(scenario, world);
  std::cout << planner::ToString(result.status) << ": " << result.reason << "\n";
  if (result.status != planner::PlanStatus::kSolved) return 1;
  const planner::PathFigures& out = planner::OutputFigures(result);
  std::cout << result.waypoints.size() << " waypoints; UGV " << out.ugv_length << " m, UAV "
            << out.uav_length << " m, " << out.duration_s << " s; tether " << out.min_tether_length
            << " .. " << out.max_tether_length << " m\n"
            << "first solution after " << result.time_to_first_solution_s << " s, planning "
            << result.planning_time_s << " s, optimisation " << result.optimization_time_s
            << " s\nminimum clearances (exact): UAV " << out.clearance.uav << " m, UGV "
            << out.clearance.ugv << " m, tether " << out.clearance.tether << " m\n"
            << result.optimization_note << "\n";
  return 0;
}
