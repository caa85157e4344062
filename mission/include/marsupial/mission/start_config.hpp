// StartConfig: where the UGV and the UAV are when a scenario begins.
#pragma once

#include <optional>

#include <Eigen/Core>

#include "marsupial/mission/robot_config.hpp"

namespace marsupial {

/// Start of a scenario. The UGV's height comes from the ground under it.
struct StartConfig {
  Eigen::Vector2d p_WG_xy = Eigen::Vector2d::Zero();  ///< UGV position x, y in W [m].
  double yaw_WG = 0.0;                                ///< UGV heading about z [rad].
  /// UAV position in W [m]; absent, or within the winch's platform_radius of the platform rest
  /// position: the UAV starts on the platform.
  std::optional<Eigen::Vector3d> p_WA{};

  /// Throws InputError when a coordinate or the yaw is not finite.
  void Validate() const;
  bool operator==(const StartConfig&) const = default;
};

template <class V>
void VisitFields(StartConfig& c, V&& v) {
  v("ugv_position", c.p_WG_xy);
  v("ugv_yaw", c.yaw_WG);
  v("uav_position", c.p_WA);
}

/// The UGV's start pose point in W, at height `ugv_z` (from the ground under it) [m].
inline Eigen::Vector3d StartUgvPosition(const StartConfig& start, double ugv_z) {
  return {start.p_WG_xy.x(), start.p_WG_xy.y(), ugv_z};
}

/// The UAV's rest position on the platform of the UGV at its start, at height `ugv_z` [m].
inline Eigen::Vector3d StartPlatformPosition(const StartConfig& start,
                                             const WinchConfig& winch,
                                             double ugv_z) {
  return UgvPointInWorld(StartUgvPosition(start, ugv_z), start.yaw_WG, winch.p_GP);
}

/// True when the UAV starts on the platform: no UAV start is given, or it lies within
/// winch.platform_radius of the platform rest position (UGV at height `ugv_z`).
inline bool UavStartsOnPlatform(const StartConfig& start, const WinchConfig& winch, double ugv_z) {
  if (!start.p_WA) return true;
  return (*start.p_WA - StartPlatformPosition(start, winch, ugv_z)).norm() <= winch.platform_radius;
}

}  // namespace marsupial
