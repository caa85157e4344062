// The exact tether backend: ExactChain between the drum outlet and the UAV, coupled to the ODE
// bodies through their mobility at the anchors.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>
#include <vector>

#include <ode/ode.h>

#include "marsupial/sim/exact_chain.hpp"

#include "../contact_geometry.hpp"
#include "../tether_physics.hpp"
#include "chain_contacts.hpp"

namespace marsupial::sim {
namespace {

// Elements within this of an obstacle, plus twice what the fastest element moves in the step,
// get a (speculative) contact [m].
constexpr double kContactMargin = 0.02;
constexpr double kMaxSpeed = 200.0;  // [m/s] faster is divergence.
// The chain's length drifts back to the winch's with this time constant [s], at most this fast
// [m/s].
constexpr double kLengthTimeConstant = 0.5;
constexpr double kMaxLengthCorrection = 0.05;
constexpr double kProjectionTolerance = 1e-6;  // [m]

Eigen::Vector3d ToEigen(const dReal* v) { return {v[0], v[1], v[2]}; }

Eigen::Matrix3d RotationOf(dBodyID body) {
  const dReal* r = dBodyGetRotation(body);
  Eigen::Matrix3d m;
  m << r[0], r[1], r[2], r[4], r[5], r[6], r[8], r[9], r[10];
  return m;
}

Eigen::Matrix3d Skew(const Eigen::Vector3d& x) {
  Eigen::Matrix3d s;
  s << 0.0, -x.z(), x.y(), x.z(), 0.0, -x.x(), -x.y(), x.x(), 0.0;
  return s;
}

class ExactTether final : public TetherPhysics {
 public:
  explicit ExactTether(const TetherInit& init);

  void SetDeployedLength(double length) override { target_length_ = length; }
  double deployed_length() const override { return chain_->length(); }
  void Step(double dt) override;
  void HangingJoints(std::vector<TetherJointState>* joints) const override;
  Eigen::Vector3d UavEndForce() const override { return uav_force_; }
  Eigen::Vector3d DrumEndForce() const override { return drum_force_; }
  int contact_count() const override { return contact_count_; }
  int element_count() const override { return chain_->size(); }
  std::string Divergence() const override { return divergence_; }
  double min_step_s() const override { return min_step_s_; }
  double max_step_s() const override { return chain_step_max_s_; }

 private:
  ChainEnd EndOf(const TetherAnchor& anchor, bool free) const;
  // World steps of dt [s] the chain's next step spans.
  int ChainSpan(double dt) const;
  // One chain step of h [s] from the bodies' present state, paying out at `payout_rate` [m/s].
  void AdvanceChain(double h, double payout_rate, bool uav_free);
  // The chain and the world together over dt [s], in sub-steps below the chain's limit.
  void LockStep(double dt, double payout_rate, bool uav_free);
  // One world step of h [s] with the tether's end force on the UAV.
  void WorldStep(double h, bool uav_free);

  const Model* model_ = nullptr;
  dWorldID world_ = nullptr;
  TetherAnchor uav_;
  TetherAnchor drum_;
  const ContactGeometry* contacts_ = nullptr;
  std::unique_ptr<ExactChain> chain_;
  double target_length_ = 0.0;
  double winch_length_ = 0.0;            // The length the winch has paid out [m].
  std::array<long long, 2> sync_steps_;  // The chain's steps end at multiples of these.
  long long steps_ = 0;                  // World steps taken.
  int ahead_steps_ = 0;                  // World steps the chain is ahead of the world.
  std::vector<ChainContact> chain_contacts_;
  mutable std::vector<Eigen::Vector3d> joint_positions_;  // HangingJoints' scratch space.
  std::vector<ElementContactCache> caches_;               // By element index from the UAV.
  Eigen::Vector3d uav_force_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d drum_force_ = Eigen::Vector3d::Zero();
  int contact_count_ = 0;
  double min_step_s_ = std::numeric_limits<double>::infinity();
  double chain_step_max_s_ = 0.0;
  std::string divergence_;
};

ExactTether::ExactTether(const TetherInit& init)
    : model_(init.model),
      world_(init.world),
      uav_(init.uav),
      drum_(init.drum),
      contacts_(init.contacts),
      target_length_(init.deployed_length),
      winch_length_(init.deployed_length),
      sync_steps_(init.sync_steps) {
  // The chain runs from the outlet (end A, where it pays out) to the UAV (end B).
  std::vector<Eigen::Vector3d> joints(init.p_W_joints.rbegin(), init.p_W_joints.rend());
  ExactChainParams params = ExactChainParamsFrom(model_->tether);
  // The chain splits and merges at the tether's own joints (counted from the UAV, end B).
  params.rest_lengths_from_b = model_->layout.element_lengths;
  // The drum holds the tether's twist at the outlet.
  params.end_a_twist_damping = model_->tether.joint_damping;
  params.max_step_s = model_->sim.tether_max_step_s;
  // Gaps below this are closed through the next step's velocity: inside the 1e-5 m the recorded
  // joints keep their rest lengths to, without a projection's cost.
  params.projection_tolerance = kProjectionTolerance;
  chain_ = std::make_unique<ExactChain>(params, joints);
  dWorldSetQuickStepNumIterations(world_, model_->sim.ode_iterations);
}

ChainEnd ExactTether::EndOf(const TetherAnchor& anchor, bool free) const {
  const dBodyID body = anchor.body;
  const Eigen::Matrix3d R = RotationOf(body);
  const Eigen::Vector3d r = R * anchor.p_BA;
  const Eigen::Vector3d w = ToEigen(dBodyGetAngularVel(body));
  ChainEnd end;
  end.p_W = ToEigen(dBodyGetPosition(body)) + r;
  end.v_W = ToEigen(dBodyGetLinearVel(body)) + w.cross(r);
  if (!free) return end;
  // A free rigid body: its anchor accelerates with the forces already on it and moves by
  // (1/m) I - [r]x I_W^-1 [r]x per unit impulse at the anchor.
  dMass mass;
  dBodyGetMass(body, &mass);
  Eigen::Matrix3d inertia_B;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) inertia_B(i, j) = mass.I[i * 4 + j];
  }
  const Eigen::Matrix3d inertia_inv = R * inertia_B.inverse() * R.transpose();
  Eigen::Vector3d a = ToEigen(dBodyGetForce(body)) / mass.mass;
  if (dBodyGetGravityMode(body)) {
    dVector3 g;
    dWorldGetGravity(world_, g);
    a += ToEigen(g);
  }
  const Eigen::Vector3d alpha = inertia_inv * ToEigen(dBodyGetTorque(body));
  end.a_W = a + alpha.cross(r) + w.cross(w.cross(r));
  end.mobility = Eigen::Matrix3d::Identity() / mass.mass - Skew(r) * inertia_inv * Skew(r);
  return end;
}

int ExactTether::ChainSpan(double dt) const {
  // As many world steps as the chain's stable step holds, ending at the next sync point.
  const double stable = chain_->StableStep();
  if (stable < 2.0 * dt) return 1;
  long long to_sync = std::numeric_limits<long long>::max();
  for (const long long every : sync_steps_) {
    if (every > 0) to_sync = std::min(to_sync, every - steps_ % every);
  }
  const long long span = std::min(static_cast<long long>(std::floor(stable / dt + 1e-9)), to_sync);
  return static_cast<int>(std::max(1LL, span));
}

void ExactTether::Step(double dt) {
  const bool uav_free = dBodyGetNumJoints(uav_.body) == 0 && !dBodyIsKinematic(uav_.body);
  double target = std::clamp(target_length_, 0.0, model_->layout.total_length());
  // A winch cannot reel in past taut against an end that cannot move.
  if (!uav_free) {
    const double taut = (EndOf(uav_, false).p_W - EndOf(drum_, false).p_W).norm() + 1e-3;
    target = std::max(target, taut);
  }
  const double payout_rate = (target - winch_length_) / dt;
  if (ahead_steps_ == 0) {
    const int span = ChainSpan(dt);
    if (span > 1) {
      AdvanceChain(span * dt, payout_rate, uav_free);
      ahead_steps_ = span;
    }
  }
  if (ahead_steps_ > 0) {
    // The chain is ahead: the world catches up under the chain's mean end force of its step.
    --ahead_steps_;
    WorldStep(dt, uav_free);
  } else {
    LockStep(dt, payout_rate, uav_free);
  }
  winch_length_ = target;
  ++steps_;
}

void ExactTether::LockStep(double dt, double payout_rate, bool uav_free) {
  // The chain's stability limit is shorter than two steps: the world moves in as many equal
  // sub-steps as the limit needs, the UAV under the controllers' force and torque of the step
  // and the tether's end force of each sub-step, so the UAV and the chain's end move together.
  const int substeps = std::max(1, static_cast<int>(std::ceil(dt / chain_->StableStep() - 1e-9)));
  const double h = dt / substeps;
  const Eigen::Vector3d uav_force = ToEigen(dBodyGetForce(uav_.body));
  const Eigen::Vector3d uav_torque = ToEigen(dBodyGetTorque(uav_.body));
  Eigen::Vector3d impulse_uav = Eigen::Vector3d::Zero();
  Eigen::Vector3d impulse_drum = Eigen::Vector3d::Zero();
  for (int s = 0; s < substeps; ++s) {
    if (s > 0) {
      dBodyAddForce(uav_.body, uav_force.x(), uav_force.y(), uav_force.z());
      dBodyAddTorque(uav_.body, uav_torque.x(), uav_torque.y(), uav_torque.z());
    }
    AdvanceChain(h, payout_rate, uav_free);
    winch_length_ += h * payout_rate;
    WorldStep(h, uav_free);
    impulse_uav += h * uav_force_;
    impulse_drum += h * drum_force_;
    if (!divergence_.empty()) break;
  }
  uav_force_ = impulse_uav / dt;
  drum_force_ = impulse_drum / dt;
}

void ExactTether::AdvanceChain(double h, double payout_rate, bool uav_free) {
  // Ends: the outlet moves with the (kinematic) UGV; the UAV is free unless joined to something.
  // Over the step both move with their velocity and acceleration of its start, the UAV also by
  // its mobility under the tether's impulse.
  const ChainEnd drum = EndOf(drum_, false);
  const ChainEnd uav = EndOf(uav_, uav_free);
  // The winch's length along the step, linear in time, plus a slow, bounded correction of what
  // the chain has drifted from it (the outlet element held at its shortest length): the chain's
  // length follows the winch's without a jump.
  const double drift = winch_length_ - chain_->length();
  const double correction =
      std::clamp(drift / kLengthTimeConstant, -kMaxLengthCorrection, kMaxLengthCorrection);
  chain_contacts_.clear();
  if (contacts_ != nullptr && (contacts_->plane_z() || contacts_->has_map())) {
    double speed = 0.0;
    for (int i = 0; i < chain_->size(); ++i) speed = std::max(speed, chain_->velocity(i).norm());
    FindChainContacts(*chain_,
                      *contacts_,
                      model_->tether.radius,
                      kContactMargin + 2.0 * speed * h,
                      &caches_,
                      &chain_contacts_);
  }
  const ChainStepResult r = chain_->Step(
      h, drum, uav, payout_rate + correction, chain_contacts_, model_->tether.friction);
  contact_count_ = r.contacts;
  chain_step_max_s_ = std::max(chain_step_max_s_, h);
  uav_force_ = r.f_W_b;
  drum_force_ = r.f_W_a;
  if (r.status != ChainStepStatus::kOk && divergence_.empty()) {
    std::ostringstream why;
    why << "exact tether: a joint opened by " << r.max_gap << " m or the state became non-finite";
    divergence_ = why.str();
  }
  for (int i = 0; i < chain_->size() && divergence_.empty(); ++i) {
    if (chain_->velocity(i).norm() > kMaxSpeed) {
      std::ostringstream why;
      why << "tether element " << chain_->size() - 1 - i << " moves at "
          << chain_->velocity(i).norm() << " m/s";
      divergence_ = why.str();
    }
  }
}

void ExactTether::WorldStep(double h, bool uav_free) {
  // The UAV feels the tether's mean force over the chain's step at its anchor; the kinematic
  // UGV does not move from it.
  if (uav_free) {
    dVector3 p_W;
    dBodyGetRelPointPos(uav_.body, uav_.p_BA.x(), uav_.p_BA.y(), uav_.p_BA.z(), p_W);
    const Eigen::Vector3d p = ToEigen(p_W);
    dBodyAddForceAtPos(
        uav_.body, uav_force_.x(), uav_force_.y(), uav_force_.z(), p.x(), p.y(), p.z());
  }
  dWorldQuickStep(world_, h);
  min_step_s_ = std::min(min_step_s_, h);
}

void ExactTether::HangingJoints(std::vector<TetherJointState>* joints) const {
  // Physical joints at their arc lengths from the UAV, placed on the chain's elements (the
  // element at the drum may span a physical joint: it lies on its straight axis there).
  joints->clear();
  const TetherLayout& layout = model_->layout;
  const ExactChain& chain = *chain_;
  const int n = chain.size();
  // The chain's elements end at the tether's joints (it splits and merges there) and its length
  // follows the winch's.
  const double length = chain.length();
  std::vector<Eigen::Vector3d>& p_W = joint_positions_;  // Of the chain's joints.
  p_W.resize(n + 1);
  for (int k = 0; k <= n; ++k) p_W[k] = chain.JointPosition(k);
  int j = n;           // Chain joint at the UAV side of the current element.
  double arc_j = 0.0;  // Its arc length from the UAV.
  for (std::size_t k = 0; k < layout.joint_arc.size(); ++k) {
    const double s = layout.joint_arc[k];
    if (s > length + 1e-9) break;
    const double rest =
        (k + 1 < layout.joint_arc.size() ? std::min(layout.joint_arc[k + 1], length) : length) - s;
    while (j > 0 && arc_j + chain.element_length(j - 1) < s - 1e-12) {
      arc_j += chain.element_length(j - 1);
      --j;
    }
    if (j == 0) {
      joints->push_back({p_W[0], chain.Tension(0), std::max(0.0, rest)});
      continue;
    }
    const double l = chain.element_length(j - 1);
    const double f = std::clamp((s - arc_j) / l, 0.0, 1.0);
    const Eigen::Vector3d p = (1.0 - f) * p_W[j] + f * p_W[j - 1];
    const double t = (1.0 - f) * chain.Tension(j) + f * chain.Tension(j - 1);
    joints->push_back({p, t, std::max(0.0, rest)});
  }
}

}  // namespace

std::unique_ptr<TetherPhysics> MakeExactTether(const TetherInit& init) {
  return std::make_unique<ExactTether>(init);
}

}  // namespace marsupial::sim
