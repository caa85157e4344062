// TetherPhysics: the interface every tether backend (ode, exact) implements inside the simulator.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <ode/ode.h>

#include "marsupial/mission/sim_config.hpp"
#include "marsupial/sim/model.hpp"

namespace marsupial::sim {

class ContactGeometry;

/// A body the tether is attached to, and the attachment point in that body's frame B.
struct TetherAnchor {
  dBodyID body = nullptr;
  Eigen::Vector3d p_BA = Eigen::Vector3d::Zero();  ///< [m], in the body frame.
};

/// What a backend is built from. The world holds the UAV (dynamic) and UGV (kinematic) bodies.
struct TetherInit {
  const Model* model = nullptr;  ///< Layout (physical element lengths), tether and sim params.
  dWorldID world = nullptr;
  TetherAnchor uav;              ///< Joint 0 of the tether sits here.
  TetherAnchor drum;             ///< The outlet: the tether leaves the drum here (on the UGV body).
  double deployed_length = 0.0;  ///< Hanging length at start [m], the arc length outlet-UAV.
  /// Hanging physical joints k = 0..K (K = model->layout.LastHangingJoint(deployed_length)), UAV
  /// first, followed by the outlet: consecutive distances equal the element lengths, the last one
  /// deployed_length - joint_arc[K] (> 0).
  std::vector<Eigen::Vector3d> p_W_joints;
  const ContactGeometry* contacts = nullptr;  ///< Ground and map; nullptr for none.
  /// The simulator records the tether's forces and shape every sync_steps[0] and sync_steps[1]
  /// steps: a backend whose chain runs ahead of the world lets both meet at each of them.
  std::array<long long, 2> sync_steps = {1, 1};
};

/// One hanging physical joint as recorded.
struct TetherJointState {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  ///< [m].
  double tension = 0.0;                           ///< Force carried through the joint [N].
  /// Rest length of the tether from this joint to the next hanging one, or to the outlet for the
  /// last [m].
  double rest_length = 0.0;
};

/// The hanging tether between the UAV and the drum outlet. The simulator, each step: adds the
/// controllers' forces and torques to the UAV body, sets the UGV's kinematic velocity, calls
/// SetDeployedLength with the winch's new payout, then Step(dt), which advances the WHOLE ODE
/// world (UAV, UGV and chain) by dt, applying the tether's end forces to the UAV and drum bodies.
class TetherPhysics {
 public:
  virtual ~TetherPhysics() = default;

  /// The hanging length [m] to reach by the end of the next Step (changes are small and
  /// continuous: at most the winch's payout rate times dt per step).
  virtual void SetDeployedLength(double length) = 0;
  /// The hanging length [m] the chain has now.
  virtual double deployed_length() const = 0;
  /// Advances the world and the chain by dt [s].
  virtual void Step(double dt) = 0;
  /// Hanging physical joints k = 0..K (arc length joint_arc[k] <= deployed_length), the UAV's
  /// first; index k in the vector is the physical joint index.
  virtual void HangingJoints(std::vector<TetherJointState>* joints) const = 0;
  /// Force the tether applied on the UAV in the last Step [N], world frame.
  virtual Eigen::Vector3d UavEndForce() const = 0;
  /// Force the tether applied on the drum (UGV) in the last Step [N], world frame.
  virtual Eigen::Vector3d DrumEndForce() const = 0;
  /// Elements touching the ground or the map after the last Step.
  virtual int contact_count() const = 0;
  /// Number of simulated elements (bodies or solver elements) hanging now.
  virtual int element_count() const = 0;
  /// Empty while the chain is sound; else why it diverged (NaN, speed, joint gap).
  virtual std::string Divergence() const = 0;
  /// Shortest step the backend has taken so far [s]: the physics step, or a shorter sub-step
  /// its stability limit asked for.
  virtual double min_step_s() const = 0;
  /// Longest step the tether itself has taken so far [s]: the physics step, or a longer one for
  /// a chain that runs ahead of the world between the simulator's reads of its shape.
  virtual double max_step_s() const = 0;
};

/// The ODE backend: capsule bodies, ball joints, implicit damping motors, QuickStep.
std::unique_ptr<TetherPhysics> MakeOdeTether(const TetherInit& init);

/// The exact backend: a linear-time direct solve of the chain (sim/src/exact/exact_tether.cpp).
std::unique_ptr<TetherPhysics> MakeExactTether(const TetherInit& init);

/// The backend `kind` names; nullptr when this build has no such backend.
std::unique_ptr<TetherPhysics> MakeTetherPhysics(TetherBackend kind, const TetherInit& init);

}  // namespace marsupial::sim
