// HangingStart: a tether at rest in its static shape between the outlet and an airborne UAV.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "marsupial/sim/model.hpp"

namespace marsupial::sim {

/// The static catenary of a hanging tether, as the simulator starts it.
struct HangingStart {
  /// Physical joints k <= layout.LastHangingJoint(length) on the catenary (joint 0 at the UAV),
  /// then the outlet: the shape VShapeJoints gives, but at rest.
  std::vector<Eigen::Vector3d> p_W_joints;
  Eigen::Vector3d f_W_uav = Eigen::Vector3d::Zero();  ///< The tether's pull on the UAV [N].
};

/// The catenary of `length` [m] from the outlet p_WO to the UAV p_WA, lying on flat ground at
/// `ground_z` [m] where it reaches it; nullopt when it is taut (length within 1e-9 of the
/// distance), has no solution, or lies folded back on itself on the ground.
std::optional<HangingStart> CatenaryStart(const TetherLayout& layout,
                                          double linear_density,
                                          const Eigen::Vector3d& p_WA,
                                          const Eigen::Vector3d& p_WO,
                                          double length,
                                          std::optional<double> ground_z);

}  // namespace marsupial::sim
