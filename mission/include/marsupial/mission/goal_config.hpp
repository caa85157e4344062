// GoalConfig: where the UAV must arrive; the UGV goes wherever the plan takes it.
#pragma once

#include <Eigen/Core>

namespace marsupial {

/// Goal of a scenario: the UAV's position.
struct GoalConfig {
  Eigen::Vector3d p_WA = Eigen::Vector3d(2.0, 0.0, 2.0);  ///< UAV goal position in W [m].
  double tolerance = 0.15;  ///< The goal is reached within this 3D distance [m], > 0.

  /// Throws InputError when a coordinate is not finite or the tolerance is not positive.
  void Validate() const;
  bool operator==(const GoalConfig&) const = default;
};

template <class V>
void VisitFields(GoalConfig& c, V&& v) {
  v("uav_position", c.p_WA);
  v("tolerance", c.tolerance);
}

}  // namespace marsupial
