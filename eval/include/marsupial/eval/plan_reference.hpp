// PlanReference: the planned state at a time of a run, and the planned catenary of a state.
#pragma once

#include <optional>
#include <vector>

#include "marsupial/catenary/catenary.hpp"
#include "marsupial/eval/metrics.hpp"
#include "marsupial/eval/recording.hpp"
#include "marsupial/mission/time_law.hpp"

namespace marsupial::eval {

/// The recorded time [s] at which the plan's time law starts: the moment the UAV is airborne at
/// its first waypoint (the `airborne` event), or 0 for a UAV that starts airborne.
double LawStartTime(const Recording& recording);

/// The plan's time law read at the run's times: time 0 of the law is LawStartTime.
class PlanReference {
 public:
  /// A reference for `waypoints`; none (`timed()` false) unless every waypoint has a time.
  /// Throws InputError when the times do not make a TimeLaw.
  PlanReference(const std::vector<PlannedWaypoint>& waypoints, double law_start_s);

  /// True when the plan has times.
  bool timed() const { return law_.has_value(); }
  /// Recorded time of the law's time 0 [s].
  double law_start_s() const { return law_start_s_; }
  /// The planned state at recorded time `t_s` [s] (the law's first state before its start and
  /// its last after its end). Precondition: timed().
  PlannedWaypoint At(double t_s) const;

 private:
  std::optional<TimeLaw> law_;
  double law_start_s_ = 0.0;
};

/// The planned tether of state `w`: the catenary from the winch outlet to the UAV with the
/// planned length, resting on the ground at the UGV's height as the planner and verify assume.
catenary::Catenary PlannedCatenary(const PlannedWaypoint& w, const EvaluationSetup& setup);

}  // namespace marsupial::eval
