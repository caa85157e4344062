// plan.json and summary.json, shared by plan, simulate and run.
#include "run_files.hpp"

#include <string>

#include "marsupial/mission/enum_names.hpp"

namespace marsupial::cli {

Mission ToMission(const planner::PlanResult& result) {
  Mission mission;
  for (const planner::PlannedWaypoint& w : result.waypoints) {
    mission.waypoints.push_back({.p_WG = w.p_WG,
                                 .yaw_WG = w.yaw_WG,
                                 .p_WA = w.p_WA,
                                 .tether_length = w.tether_length,
                                 .time_s = w.time_s});
  }
  return mission;
}

namespace {

nlohmann::json FiguresJson(const planner::PathFigures& f) {
  return {{"ugv_path_length_m", f.ugv_length},
          {"uav_path_length_m", f.uav_length},
          {"duration_s", f.duration_s},
          {"turning_angle_rad", f.turning_angle},
          {"tether_length_min_m", f.min_tether_length},
          {"tether_length_max_m", f.max_tether_length},
          {"min_clearance_uav_m", f.clearance.uav},
          {"min_clearance_ugv_m", f.clearance.ugv},
          {"min_clearance_tether_m", f.clearance.tether},
          {"violations", f.violations}};
}

}  // namespace

nlohmann::json PlanJson(const Scenario& scenario,
                        const planner::PlanResult& r,
                        double world_build_s) {
  const bool solved = r.status == planner::PlanStatus::kSolved;
  nlohmann::json j = {
      {"status", planner::ToString(r.status)},
      {"reason", r.reason},
      {"planner", std::string(EnumName(scenario.planner.planner))},
      {"seed", scenario.seed},
      {"time_to_first_solution_s", r.time_to_first_solution_s},
      {"planning_time_s", r.planning_time_s},
      {"optimization_time_s", r.optimization_time_s},
      {"world_build_time_s", world_build_s},
      {"iterations", r.iterations},
      {"waypoints", r.waypoints.size()},
      {"unknown_fraction", r.unknown_fraction},
      {"optimized", r.optimized},
      {"optimized_kept", r.optimized_kept},
      {"optimization_note", r.optimization_note},
  };
  if (solved || r.status == planner::PlanStatus::kVerificationFailed) {
    j["before_optimization"] = FiguresJson(r.before);
    j["after_optimization"] = FiguresJson(r.after);
    const planner::PathFigures& out = r.optimized_kept ? r.after : r.before;
    j["ugv_path_length_m"] = out.ugv_length;
    j["uav_path_length_m"] = out.uav_length;
    j["tether_length_range_m"] = {out.min_tether_length, out.max_tether_length};
    j["min_clearance_uav_m"] = out.clearance.uav;
    j["min_clearance_ugv_m"] = out.clearance.ugv;
    j["min_clearance_tether_m"] = out.clearance.tether;
  }
  return j;
}

nlohmann::ordered_json SummaryJson(const sim::SimSummary& summary, WinchMode winch_mode) {
  return {
      {"status", std::string(sim::SimStatusName(summary.status))},
      {"message", summary.message},
      {"sim_time", summary.sim_time_s},
      {"wall_time", summary.wall_time_s},
      {"real_time_factor", summary.real_time_factor},
      {"targets_reached", summary.targets_reached},
      {"targets_missed", summary.targets_missed},
      {"targets_total", summary.targets_total},
      {"backend", std::string(EnumName(summary.backend))},
      {"step", summary.step_s},
      {"steps", summary.steps},
      {"tether_step_min", summary.tether_step_min_s},
      {"winch_mode", std::string(EnumName(winch_mode))},
      {"tracking", std::string(EnumName(summary.tracking))},
  };
}

}  // namespace marsupial::cli
