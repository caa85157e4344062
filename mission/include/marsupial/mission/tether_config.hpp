// TetherConfig: the tether's physical and planning parameters.
#pragma once

#include <optional>

namespace marsupial {

/// Standard gravity [m/s^2].
inline constexpr double kGravity = 9.80665;

/// The tether: a chain of rigid elements; defaults from the reference simulator's table.
struct TetherConfig {
  double max_length = 18.95;            ///< Longest usable length [m], > 0, <= winch capacity.
  double min_slack_ratio = 1.005;       ///< Planned length >= ratio x straight distance, >= 1.
  double linear_density = 0.01 / 0.15;  ///< [kg/m], > 0: 0.01 kg per 0.15 m element.
  double element_length = 0.15;         ///< Simulated element length [m], in (0, 0.2].
  double radius = 0.004;                ///< Element radius [m], > 0.
  double joint_radius = 0.009;          ///< Radius of the spheres at the joints [m], > 0.
  double joint_damping = 0.05;          ///< Angular joint damping [N m s/rad], >= 0.
  double joint_stiffness = 0.01;   ///< Angular stiffness about a straight rest [N m/rad], >= 0.
  int initial_free_elements = 10;  ///< Elements hanging between drum and UAV at start, >= 1.
  double initial_free_element_length = 0.05;  ///< Their length [m], in (0, element_length].
  int coiled_elements = 123;   ///< Elements of `element_length` on the drum at start, >= 0.
  double helix_radius = 0.14;  ///< Radius of the initial coil's helix [m], > 0.
  double clearance = 0.2;      ///< Required distance from the tether to obstacles [m], >= 0.
  double friction = 0.5;       ///< Coulomb friction against ground and obstacles, >= 0.
  /// Largest tension the tether may carry at the UAV [N], > 0: the planner bounds its predicted
  /// tension over the tracking tolerances, the verdict the simulated one; none: neither.
  std::optional<double> max_tension = 50.0;

  /// Weight per length [N/m].
  double WeightPerLength() const { return linear_density * kGravity; }
  /// The shortest length the winch can hang: the initial free elements, which never reel in [m].
  double MinHangingLength() const { return initial_free_elements * initial_free_element_length; }
  /// Tether length at start: free plus coiled elements [m].
  double InitialLength() const {
    return initial_free_elements * initial_free_element_length + coiled_elements * element_length;
  }
  /// Throws InputError naming the first field that breaks its rule.
  void Validate() const;
  bool operator==(const TetherConfig&) const = default;
};

template <class V>
void VisitFields(TetherConfig& c, V&& v) {
  v("max_length", c.max_length);
  v("min_slack_ratio", c.min_slack_ratio);
  v("linear_density", c.linear_density);
  v("element_length", c.element_length);
  v("radius", c.radius);
  v("joint_radius", c.joint_radius);
  v("joint_damping", c.joint_damping);
  v("joint_stiffness", c.joint_stiffness);
  v("initial_free_elements", c.initial_free_elements);
  v("initial_free_element_length", c.initial_free_element_length);
  v("coiled_elements", c.coiled_elements);
  v("helix_radius", c.helix_radius);
  v("clearance", c.clearance);
  v("friction", c.friction);
  v("max_tension", c.max_tension);
}

}  // namespace marsupial
