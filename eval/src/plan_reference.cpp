// The planned state at a time of a run (the plan's time law) and the planned catenary of a state.
#include "marsupial/eval/plan_reference.hpp"

#include <algorithm>

#include "marsupial/catenary/solver.hpp"
#include "marsupial/mission/robot_config.hpp"

namespace marsupial::eval {

double LawStartTime(const Recording& recording) {
  for (const Event& event : recording.events) {
    if (event.kind == "airborne") return event.t;
  }
  return 0.0;
}

PlanReference::PlanReference(const std::vector<PlannedWaypoint>& waypoints, double law_start_s)
    : law_start_s_(law_start_s) {
  const bool timed = !waypoints.empty() &&
                     std::all_of(waypoints.begin(), waypoints.end(), [](const PlannedWaypoint& w) {
                       return w.time_s;
                     });
  if (!timed) return;
  Mission mission;
  for (const PlannedWaypoint& w : waypoints) {
    mission.waypoints.push_back({.p_WG = w.p_WG,
                                 .yaw_WG = w.yaw_WG,
                                 .p_WA = w.p_WA,
                                 .tether_length = w.tether_length,
                                 .time_s = w.time_s});
  }
  law_.emplace(mission);
}

PlannedWaypoint PlanReference::At(double t_s) const {
  const MissionState s = law_->At(t_s - law_start_s_ + law_->start_s());
  return {.p_WG = s.p_WG,
          .yaw_WG = s.yaw_WG,
          .p_WA = s.p_WA,
          .tether_length = s.tether_length,
          .time_s = t_s - law_start_s_ + law_->start_s()};
}

catenary::Catenary PlannedCatenary(const PlannedWaypoint& w, const EvaluationSetup& setup) {
  const Eigen::Vector3d p_WO = UgvPointInWorld(w.p_WG, w.yaw_WG, setup.p_GO);
  return catenary::SolveCatenary({.p_WO = p_WO,
                                  .p_WA = w.p_WA,
                                  .length = std::max(w.tether_length, 1e-6),
                                  .weight_per_length = setup.weight_per_length,
                                  .ground_z = w.p_WG.z()});
}

}  // namespace marsupial::eval
