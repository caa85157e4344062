// OptimizerConfig: the trajectory optimiser's switches and the weight of every residual.
#pragma once

namespace marsupial {

/// Weight of each residual block of the trajectory optimisation; 0 switches a residual off.
struct OptimizerWeights {
  double ugv_equal_spacing = 1.0;    ///< Equal distance between successive UGV waypoints.
  double uav_equal_spacing = 1.0;    ///< Equal distance between successive UAV waypoints.
  double ugv_clearance = 10.0;       ///< UGV body clearance from the obstacles.
  double uav_clearance = 10.0;       ///< UAV clearance from the obstacles.
  double ugv_traversability = 20.0;  ///< UGV on the drivable ground.
  double ugv_smoothness = 1.0;       ///< Turning angle along the UGV path.
  double uav_smoothness = 1.0;       ///< Turning angle along the UAV path.
  double time = 0.5;                 ///< Total duration.
  double ugv_velocity = 1.0;         ///< UGV speed within its limit.
  double uav_velocity = 1.0;         ///< UAV speed within its limit.
  double ugv_acceleration = 1.0;     ///< UGV acceleration within its limit.
  double uav_acceleration = 1.0;     ///< UAV acceleration within its limit.
  double winch_rate = 1.0;           ///< Payout rate within the winch's limit.
  double tether_clearance = 10.0;    ///< Catenary points clear of the obstacles.
  double tether_length = 10.0;       ///< Length between min slack and the maximum.

  /// Throws InputError naming the first weight that is negative or not finite.
  void Validate() const;
  bool operator==(const OptimizerWeights&) const = default;
};

template <class V>
void VisitFields(OptimizerWeights& c, V&& v) {
  v("ugv_equal_spacing", c.ugv_equal_spacing);
  v("uav_equal_spacing", c.uav_equal_spacing);
  v("ugv_clearance", c.ugv_clearance);
  v("uav_clearance", c.uav_clearance);
  v("ugv_traversability", c.ugv_traversability);
  v("ugv_smoothness", c.ugv_smoothness);
  v("uav_smoothness", c.uav_smoothness);
  v("time", c.time);
  v("ugv_velocity", c.ugv_velocity);
  v("uav_velocity", c.uav_velocity);
  v("ugv_acceleration", c.ugv_acceleration);
  v("uav_acceleration", c.uav_acceleration);
  v("winch_rate", c.winch_rate);
  v("tether_clearance", c.tether_clearance);
  v("tether_length", c.tether_length);
}

/// The trajectory optimiser's settings: the `optimizer` block of a scenario.
struct OptimizerConfig {
  bool enabled = true;         ///< Optimise the planned path (otherwise only time it).
  bool shortcut = true;        ///< Straighten the path by partial shortcuts before the solve.
  int max_iterations = 100;    ///< Solver iterations, >= 1.
  OptimizerWeights weights{};  ///< Residual weights.

  /// Throws InputError naming the first field that breaks its rule.
  void Validate() const;
  bool operator==(const OptimizerConfig&) const = default;
};

template <class V>
void VisitFields(OptimizerConfig& c, V&& v) {
  v("enabled", c.enabled);
  v("shortcut", c.shortcut);
  v("max_iterations", c.max_iterations);
  v("weights", c.weights);
}

}  // namespace marsupial
