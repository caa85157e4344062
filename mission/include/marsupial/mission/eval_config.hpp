// EvalConfig: how a run is judged against its plan (the validation verdict's margins and limits).
#pragma once

namespace marsupial {

/// The `eval` block of a scenario: what a run must keep to be validated.
struct EvalConfig {
  /// A simulated clearance may fall this far below its required one [m], >= 0.
  double clearance_slack = 0.05;
  /// Largest UAV distance from the plan's time law at equal times [m], > 0.
  double uav_tracking_limit = 0.1;
  /// Largest horizontal UGV distance from the time law at equal times [m], > 0.
  double ugv_tracking_limit = 0.1;
  /// Largest |deployed - planned| tether length at equal times [m], > 0.
  double length_tracking_limit = 0.05;

  /// Throws InputError naming the first field that breaks its rule.
  void Validate() const;
  bool operator==(const EvalConfig&) const = default;
};

template <class V>
void VisitFields(EvalConfig& c, V&& v) {
  v("clearance_slack", c.clearance_slack);
  v("uav_tracking_limit", c.uav_tracking_limit);
  v("ugv_tracking_limit", c.ugv_tracking_limit);
  v("length_tracking_limit", c.length_tracking_limit);
}

}  // namespace marsupial
