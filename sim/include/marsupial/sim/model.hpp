// Model: what does not change during a simulation run (parameters, tether layout, world).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "marsupial/mission/robot_config.hpp"
#include "marsupial/mission/sim_config.hpp"
#include "marsupial/mission/tether_config.hpp"

namespace marsupial::maps {
struct World;
}

namespace marsupial::sim {

/// The tether's physical elements from the UAV to the drum core: the free ones first, then
/// the coiled ones. Joint k sits at arc length joint_arc[k] from the UAV (joint_arc[0] = 0).
struct TetherLayout {
  std::vector<double> element_lengths;  ///< [m], element k joins joints k and k+1.
  std::vector<double> joint_arc;        ///< [m], element_lengths.size() + 1 entries.

  /// Total length of the tether [m].
  double total_length() const { return joint_arc.empty() ? 0.0 : joint_arc.back(); }
  /// Index of the last joint with arc length <= s.
  int LastJointWithin(double s) const;
  /// The last physical joint hanging from the UAV when `length` [m] is out: arc length short of
  /// it by more than 1e-9 m (a joint closer to the outlet is the outlet).
  int LastHangingJoint(double length) const { return LastJointWithin(length - 1e-9); }
};

/// The layout of `tether`: initial_free_elements of initial_free_element_length, then
/// coiled_elements of element_length.
TetherLayout MakeTetherLayout(const TetherConfig& tether);

/// Everything fixed during a run. Build with MakeModel; `world` is borrowed and may be null
/// (flat ground at z = 0, or no ground at all when `ground_plane` is false).
struct Model {
  RobotConfig robot;
  TetherConfig tether;
  SimConfig sim;
  TetherLayout layout;
  const maps::World* world = nullptr;  ///< Map contacts and UGV ground; null for flat ground.
  bool ground_plane = true;            ///< Without a world: a ground plane at z = 0.
};

/// A model from validated configuration blocks; throws InputError when a block is invalid.
Model MakeModel(const RobotConfig& robot,
                const TetherConfig& tether,
                const SimConfig& sim,
                const maps::World* world = nullptr);

/// Joint positions for a tether of `length` hanging from p_WA (joint 0) to the outlet p_WO in a
/// V in the vertical plane through both ends: the physical joints k <= LastHangingJoint(length),
/// then the outlet. Precondition: length >= |p_WA - p_WO|.
std::vector<Eigen::Vector3d> VShapeJoints(const TetherLayout& layout,
                                          const Eigen::Vector3d& p_WA,
                                          const Eigen::Vector3d& p_WO,
                                          double length);

}  // namespace marsupial::sim
