// plan.json and plan.yaml of a planning query.
#include "marsupial/eval/plan_file.hpp"

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "marsupial/mission/atomic_file.hpp"
#include "marsupial/mission/enum_names.hpp"
#include "marsupial/mission/mission_io.hpp"

#include "json_fields.hpp"

namespace marsupial::eval {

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
          {"min_slack_ratio", f.min_slack_ratio},
          {"violations", f.violations}};
}

}  // namespace

std::string FormatPlanJson(const Scenario& scenario,
                           const planner::PlanResult& r,
                           double world_build_s,
                           const BuildInfo& build) {
  const bool solved = r.status == planner::PlanStatus::kSolved;
  nlohmann::json j = {
      {"schema", kPlanSchema},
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
      {"lengths_repaired", r.lengths_repaired},
      {"robust_lengths", scenario.planner.robust_lengths},
      {"uav_tracking_tolerance_m",
       scenario.planner.robust_lengths ? scenario.planner.uav_tracking_tolerance : 0.0},
      {"length_tracking_tolerance_m",
       scenario.planner.robust_lengths ? scenario.planner.length_tracking_tolerance : 0.0},
      {"max_tension_n",
       scenario.tether.max_tension ? nlohmann::json(*scenario.tether.max_tension) : nullptr},
  };
  if (solved || r.status == planner::PlanStatus::kVerificationFailed) {
    j["before_optimization"] = FiguresJson(r.before);
    j["after_optimization"] = FiguresJson(r.after);
    const planner::PathFigures& out = planner::OutputFigures(r);
    j["ugv_path_length_m"] = out.ugv_length;
    j["uav_path_length_m"] = out.uav_length;
    j["tether_length_range_m"] = {out.min_tether_length, out.max_tether_length};
    j["min_clearance_uav_m"] = out.clearance.uav;
    j["min_clearance_ugv_m"] = out.clearance.ugv;
    j["min_clearance_tether_m"] = out.clearance.tether;
    j["min_slack_ratio"] = out.min_slack_ratio;
    nlohmann::json per_waypoint = nlohmann::json::array();
    for (const planner::PlannedWaypoint& w : r.waypoints) {
      per_waypoint.push_back({{"time_s", w.time_s},
                              {"tether_length_m", w.tether_length},
                              {"predicted_tension_uav_n", w.predicted_tension_uav_n},
                              {"predicted_tension_outlet_n", w.predicted_tension_outlet_n}});
    }
    j["per_waypoint"] = per_waypoint;
  }
  j["build"] = internal::BuildJson(build);
  return j.dump(2) + "\n";
}

std::vector<std::filesystem::path> WritePlanFiles(const std::filesystem::path& dir,
                                                  const Scenario& scenario,
                                                  const planner::PlanResult& result,
                                                  double world_build_s) {
  std::vector<std::filesystem::path> written;
  if (result.status == planner::PlanStatus::kSolved) {
    SaveMission(dir / "plan.yaml", ToMission(result));
    written.push_back(dir / "plan.yaml");
  }
  WriteFileAtomically(dir / "plan.json",
                      FormatPlanJson(scenario, result, world_build_s, CurrentBuild()));
  written.push_back(dir / "plan.json");
  return written;
}

}  // namespace marsupial::eval
