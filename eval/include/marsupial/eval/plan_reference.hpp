// PlanReference: the planned state at a time of a run, and the planned catenary of a state.
#pragma once

#include <optional>
#include <utility>
#include <vector>

#include "marsupial/catenary/catenary.hpp"
#include "marsupial/eval/metrics.hpp"
#include "marsupial/eval/recording.hpp"
#include "marsupial/mission/time_law.hpp"

namespace marsupial::eval {

/// How the recorded time maps onto the time law's: the law starts at `start_s` (the `law_start`
/// event, else the `airborne` event: the UAV airborne at its first waypoint, else 0 for a UAV
/// that starts airborne) and stands still between each `law_paused` and `law_resumed` event.
struct LawClock {
  double start_s = 0.0;                             ///< Recorded time of the law's start [s].
  std::vector<std::pair<double, double>> pauses{};  ///< Recorded [begin, end) of each pause [s].

  /// Law time elapsed since the start at recorded time `t_s` [s] (0 before the start).
  double Elapsed(double t_s) const;
  /// True when the law runs at `t_s`: after its start and outside every pause.
  bool Running(double t_s) const;
};

/// The clock of a recorded run, read from its events.
LawClock ReadLawClock(const Recording& recording);

/// The plan's time law read at the run's recorded times.
class PlanReference {
 public:
  /// A reference for `waypoints`; none (`timed()` false) unless every waypoint has a time.
  /// Throws InputError when the times do not make a TimeLaw.
  PlanReference(const std::vector<Waypoint>& waypoints, LawClock clock);

  /// True when the plan has times.
  bool timed() const { return law_.has_value(); }
  const LawClock& clock() const { return clock_; }
  /// The planned state at recorded time `t_s` [s] (the law's first state before its start and
  /// its last after its end). Precondition: timed().
  Waypoint At(double t_s) const;

 private:
  std::optional<TimeLaw> law_;
  LawClock clock_;
};

/// The planned tether of state `w`: the catenary from the winch outlet to the UAV with the
/// planned length, resting on the ground at the UGV's height as the planner and verify assume.
catenary::Catenary PlannedCatenary(const Waypoint& w, const EvaluationSetup& setup);

}  // namespace marsupial::eval
