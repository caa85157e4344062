// WatchdogConfig: the checks that end a simulation as diverged when it runs on where no run should.
#pragma once

namespace marsupial {

/// Each watchdog ends a run as `diverged` with its reason; each can be switched off.
struct WatchdogConfig {
  /// The UAV is not airborne sim.takeoff_timeout after take-off began.
  bool takeoff = true;
  /// A tether joint, the UAV or the UGV lies deeper than below_ground_depth under the ground for
  /// below_ground_hold.
  bool below_ground = true;
  double below_ground_depth_m = 0.05;  ///< [m], > 0.
  double below_ground_hold_s = 0.5;    ///< [s], > 0.
  /// The UAV leaves the workspace grown by workspace_margin.
  bool workspace = true;
  double workspace_margin_m = 2.0;  ///< [m], >= 0.
  /// A robot's distance to a target that has not changed grows for stall_time.
  bool stall = true;
  double stall_time_s = 30.0;  ///< [s], > 0.

  /// Throws InputError naming the first field that breaks its rule.
  void Validate() const;
  bool operator==(const WatchdogConfig&) const = default;
};

template <class V>
void VisitFields(WatchdogConfig& c, V&& v) {
  v("takeoff", c.takeoff);
  v("below_ground", c.below_ground);
  v("below_ground_depth", c.below_ground_depth_m);
  v("below_ground_hold", c.below_ground_hold_s);
  v("workspace", c.workspace);
  v("workspace_margin", c.workspace_margin_m);
  v("stall", c.stall);
  v("stall_time", c.stall_time_s);
}

}  // namespace marsupial
