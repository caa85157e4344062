// The planned state at a time of a run (the plan's time law) and the planned catenary of a state.
#include "marsupial/eval/plan_reference.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "marsupial/catenary/solver.hpp"
#include "marsupial/mission/robot_config.hpp"

namespace marsupial::eval {

double LawClock::Elapsed(double t_s) const {
  double elapsed = std::max(0.0, t_s - start_s);
  for (const auto& [begin, end] : pauses) {
    if (t_s > begin) elapsed -= std::min(t_s, end) - begin;
  }
  return elapsed;
}

bool LawClock::Running(double t_s) const {
  if (t_s < start_s) return false;
  return std::none_of(pauses.begin(), pauses.end(), [&](const auto& p) {
    return t_s >= p.first && t_s < p.second;
  });
}

LawClock ReadLawClock(const Recording& recording) {
  constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
  LawClock clock;
  double airborne = kNone, law_start = kNone, paused = kNone;
  for (const Event& event : recording.events) {
    if (event.kind == sim::SimEvent::kAirborne && std::isnan(airborne)) airborne = event.t;
    if (event.kind == sim::SimEvent::kLawStart && std::isnan(law_start)) law_start = event.t;
    if (event.kind == sim::SimEvent::kLawPaused && std::isnan(paused)) paused = event.t;
    if (event.kind == sim::SimEvent::kLawResumed && !std::isnan(paused)) {
      clock.pauses.emplace_back(paused, event.t);
      paused = kNone;
    }
  }
  if (!std::isnan(paused))
    clock.pauses.emplace_back(paused, std::numeric_limits<double>::infinity());
  clock.start_s = !std::isnan(law_start) ? law_start : !std::isnan(airborne) ? airborne : 0.0;
  return clock;
}

PlanReference::PlanReference(const std::vector<Waypoint>& waypoints, LawClock clock)
    : clock_(std::move(clock)) {
  const bool timed =
      !waypoints.empty() &&
      std::all_of(waypoints.begin(), waypoints.end(), [](const Waypoint& w) { return w.time_s; });
  if (!timed) return;
  Mission mission;
  for (const Waypoint& w : waypoints) {
    mission.waypoints.push_back({.p_WG = w.p_WG,
                                 .yaw_WG = w.yaw_WG,
                                 .p_WA = w.p_WA,
                                 .tether_length = w.tether_length,
                                 .time_s = w.time_s});
  }
  law_.emplace(mission);
}

Waypoint PlanReference::At(double t_s) const {
  const double t_law = law_->start_s() + clock_.Elapsed(t_s);
  const MissionState s = law_->At(t_law);
  return {.p_WG = s.p_WG,
          .yaw_WG = s.yaw_WG,
          .p_WA = s.p_WA,
          .tether_length = s.tether_length,
          .time_s = t_law};
}

catenary::Catenary PlannedCatenary(const Waypoint& w, const EvaluationSetup& setup) {
  const Eigen::Vector3d p_WO = UgvPointInWorld(w.p_WG, w.yaw_WG, setup.p_GO);
  return catenary::SolveCatenary({.p_WO = p_WO,
                                  .p_WA = w.p_WA,
                                  .length = std::max(w.tether_length, 1e-6),
                                  .weight_per_length = setup.weight_per_length,
                                  .ground_z = w.p_WG.z()});
}

}  // namespace marsupial::eval
