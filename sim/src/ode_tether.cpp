// The ode tether backend: capsule bodies joined by ball or universal joints, damped implicitly,
// QuickStep.
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>
#include <utility>
#include <vector>

#include <Eigen/Geometry>
#include <ode/ode.h>

#include "contact_geometry.hpp"
#include "tether_physics.hpp"

namespace marsupial::sim {
namespace {

// Drum-element length bounds, as fractions of the physical elements it spans: the element
// nearest the drum grows until it would span joint k+1 plus half of element k+1 (then it splits
// at joint k+1) and shrinks to a quarter of element k (then it merges into its neighbour).
constexpr double kSplitFraction = 0.5;
constexpr double kMergeFraction = 0.25;
constexpr int kMaxContactsPerPair = 4;
constexpr double kContactMargin = 0.002;
constexpr double kMaxSpeed = 200.0;    // [m/s] faster is divergence.
constexpr double kMaxJointGap = 0.05;  // [m] a wider joint is broken.
constexpr double kDrumJointErp = 0.8;

Eigen::Vector3d ToEigen(const dReal* v) { return {v[0], v[1], v[2]}; }

Eigen::Matrix3d RotationOf(dBodyID body) {
  const dReal* r = dBodyGetRotation(body);
  Eigen::Matrix3d m;
  m << r[0], r[1], r[2], r[4], r[5], r[6], r[8], r[9], r[10];
  return m;
}

void SetRotation(dBodyID body, const Eigen::Matrix3d& m) {
  dMatrix3 r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r[i * 4 + j] = m(i, j);
    r[i * 4 + 3] = 0.0;
  }
  dBodySetRotation(body, r);
}

Eigen::Vector3d WorldPoint(dBodyID body, const Eigen::Vector3d& p_B) {
  dVector3 out;
  dBodyGetRelPointPos(body, p_B.x(), p_B.y(), p_B.z(), out);
  return ToEigen(out);
}

// The two ends of a ball or universal joint in world coordinates.
std::pair<Eigen::Vector3d, Eigen::Vector3d> JointAnchors(dJointID joint) {
  dVector3 a1;
  dVector3 a2;
  if (dJointGetType(joint) == dJointTypeUniversal) {
    dJointGetUniversalAnchor(joint, a1);
    dJointGetUniversalAnchor2(joint, a2);
  } else {
    dJointGetBallAnchor(joint, a1);
    dJointGetBallAnchor2(joint, a2);
  }
  return {ToEigen(a1), ToEigen(a2)};
}

// A rotation taking the z axis to u (any twist).
Eigen::Matrix3d RotationFromZ(const Eigen::Vector3d& u) {
  return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), u).toRotationMatrix();
}

class OdeTether final : public TetherPhysics {
 public:
  explicit OdeTether(const TetherInit& init);
  ~OdeTether() override;
  OdeTether(const OdeTether&) = delete;
  OdeTether& operator=(const OdeTether&) = delete;

  void SetDeployedLength(double length) override { target_length_ = length; }
  double deployed_length() const override { return length_; }
  void Step(double dt) override;
  void HangingJoints(std::vector<TetherJointState>* joints) const override;
  Eigen::Vector3d UavEndForce() const override { return uav_force_; }
  Eigen::Vector3d DrumEndForce() const override { return drum_force_; }
  int contact_count() const override { return contact_count_; }
  int element_count() const override { return static_cast<int>(elements_.size()); }
  std::string Divergence() const override;
  double min_step_s() const override { return min_step_s_; }
  double max_step_s() const override { return max_step_s_; }

 private:
  struct Element {
    dBodyID body = nullptr;
    dGeomID geom = nullptr;
    double length = 0.0;
    int joint = 0;                 // Physical index of the joint at its UAV end.
    dJointID near_ball = nullptr;  // To the previous element, or the UAV for element 0.
    dJointID motor = nullptr;      // Damping and stiffness against the previous element.
    std::unique_ptr<dJointFeedback> feedback;
    ContactCache cache;
  };

  Eigen::Vector3d NearEnd(const Element& e) const {
    return WorldPoint(e.body, {0.0, 0.0, -0.5 * e.length});
  }
  Eigen::Vector3d FarEnd(const Element& e) const {
    return WorldPoint(e.body, {0.0, 0.0, 0.5 * e.length});
  }
  Eigen::Vector3d Axis(const Element& e) const { return RotationOf(e.body).col(2); }

  void CreateElement(int joint, double length, const Eigen::Vector3d& a, const Eigen::Matrix3d& R);
  void SetLength(Element& e, double length);
  void ResetNearAnchor(std::size_t i);
  static void SetUniversalAxes(dJointID joint,
                               const Eigen::Vector3d& u,
                               const Eigen::Vector3d& u_prev);
  void ResetDrumAnchor();
  void AttachDrum();
  void ApplyLength();
  void Split();
  void Merge();
  void AddContacts();
  void ApplyStiffness();

  const Model* model_ = nullptr;
  dWorldID world_ = nullptr;
  TetherAnchor uav_;
  TetherAnchor drum_;
  const ContactGeometry* contacts_ = nullptr;
  double radius_ = 0.0;
  double density_ = 0.0;
  double damping_ = 0.0;
  double stiffness_ = 0.0;
  bool universal_ = false;
  std::vector<Element> elements_;
  dJointID drum_ball_ = nullptr;
  dJointFeedback drum_feedback_{};
  dJointGroupID contact_group_ = nullptr;
  dGeomID plane_ = nullptr;
  dGeomID probe_box_ = nullptr;
  std::vector<ContactBox> boxes_;
  double length_ = 0.0;
  double target_length_ = 0.0;
  Eigen::Vector3d uav_force_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d drum_force_ = Eigen::Vector3d::Zero();
  int contact_count_ = 0;
  double min_step_s_ = std::numeric_limits<double>::infinity();
  double max_step_s_ = 0.0;
};

OdeTether::OdeTether(const TetherInit& init)
    : model_(init.model),
      world_(init.world),
      uav_(init.uav),
      drum_(init.drum),
      contacts_(init.contacts),
      radius_(init.model->tether.radius),
      density_(init.model->tether.linear_density),
      damping_(init.model->tether.joint_damping),
      stiffness_(init.model->tether.joint_stiffness),
      universal_(init.model->sim.ode_joint == OdeJoint::kUniversal),
      length_(init.deployed_length),
      target_length_(init.deployed_length) {
  const TetherLayout& layout = model_->layout;
  contact_group_ = dJointGroupCreate(0);
  if (contacts_ != nullptr && contacts_->plane_z()) {
    plane_ = dCreatePlane(nullptr, 0.0, 0.0, 1.0, *contacts_->plane_z());
  }
  probe_box_ = dCreateBox(nullptr, 1.0, 1.0, 1.0);
  dWorldSetQuickStepNumIterations(world_, model_->sim.ode_iterations);

  // Elements between consecutive given joints; the last ends at the outlet. Each orientation is
  // the previous one turned by the smallest rotation, so the chain starts without twist.
  const auto& p = init.p_W_joints;
  const int hanging = static_cast<int>(p.size()) - 1;
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d u_prev = Eigen::Vector3d::UnitZ();
  for (int k = 0; k < hanging; ++k) {
    const double length =
        k + 1 < hanging ? layout.element_lengths[k] : init.deployed_length - layout.joint_arc[k];
    Eigen::Vector3d u = p[k + 1] - p[k];
    u = u.norm() > 1e-12 ? Eigen::Vector3d(u.normalized()) : u_prev;
    R = (k == 0 ? RotationFromZ(u) : Eigen::Quaterniond::FromTwoVectors(u_prev, u) * R);
    u_prev = u;
    CreateElement(k, length, p[k], R);
  }
  drum_ball_ = dJointCreateBall(world_, nullptr);
  dJointSetFeedback(drum_ball_, &drum_feedback_);
  // The drum joint absorbs the payout each step: a stiffer error reduction keeps it closed.
  dJointSetBallParam(drum_ball_, dParamERP, kDrumJointErp);
  AttachDrum();
  ApplyLength();
}

OdeTether::~OdeTether() {
  dJointGroupDestroy(contact_group_);
  for (Element& e : elements_) {
    if (e.motor) dJointDestroy(e.motor);
    dJointDestroy(e.near_ball);
    dGeomDestroy(e.geom);
    dBodyDestroy(e.body);
  }
  dJointDestroy(drum_ball_);
  if (plane_) dGeomDestroy(plane_);
  dGeomDestroy(probe_box_);
}

void OdeTether::CreateElement(int joint,
                              double length,
                              const Eigen::Vector3d& a,
                              const Eigen::Matrix3d& R) {
  Element e;
  e.joint = joint;
  e.length = length;
  e.body = dBodyCreate(world_);
  SetRotation(e.body, R);
  const Eigen::Vector3d c = a + 0.5 * length * R.col(2);
  dBodySetPosition(e.body, c.x(), c.y(), c.z());
  e.geom = dCreateCapsule(nullptr, radius_, length);
  dGeomSetBody(e.geom, e.body);
  SetLength(e, length);
  e.feedback = std::make_unique<dJointFeedback>();
  // Neighbouring elements: ball or universal joints; the UAV end is always a ball joint, so the
  // tether does not hold the UAV's heading.
  const bool universal = universal_ && !elements_.empty();
  e.near_ball =
      universal ? dJointCreateUniversal(world_, nullptr) : dJointCreateBall(world_, nullptr);
  dJointSetFeedback(e.near_ball, e.feedback.get());
  const dBodyID previous = elements_.empty() ? uav_.body : elements_.back().body;
  // A universal joint's axes go in before it is attached: attaching relates them to the bodies.
  if (universal) SetUniversalAxes(e.near_ball, R.col(2), Axis(elements_.back()));
  dJointAttach(e.near_ball, e.body, previous);
  if (!elements_.empty() && damping_ > 0.0) {
    e.motor = dJointCreateAMotor(world_, nullptr);
    dJointAttach(e.motor, previous, e.body);
    dJointSetAMotorMode(e.motor, dAMotorUser);
    dJointSetAMotorNumAxes(e.motor, 3);
    dJointSetAMotorAxis(e.motor, 0, 1, 1.0, 0.0, 0.0);
    dJointSetAMotorAxis(e.motor, 1, 1, 0.0, 1.0, 0.0);
    dJointSetAMotorAxis(e.motor, 2, 1, 0.0, 0.0, 1.0);
    // A velocity motor whose constraint force mixing is 1/c is a damper of coefficient c,
    // solved implicitly with the joints (explicit damping on thin capsules is unstable).
    for (const int axis : {0, 1, 2}) {
      const int offset = axis * dParamGroup;
      dJointSetAMotorParam(e.motor, dParamFMax + offset, 1e6);
      dJointSetAMotorParam(e.motor, dParamCFM + offset, 1.0 / damping_);
      dJointSetAMotorParam(e.motor, dParamVel + offset, 0.0);
    }
  }
  elements_.push_back(std::move(e));
  ResetNearAnchor(elements_.size() - 1);
}

void OdeTether::SetLength(Element& e, double length) {
  e.length = length;
  dMass mass;
  dMassSetCapsuleTotal(&mass, density_ * length, 3, radius_, length);
  dBodySetMass(e.body, &mass);
  dGeomCapsuleSetParams(e.geom, radius_, length);
}

void OdeTether::ResetNearAnchor(std::size_t i) {
  const Element& e = elements_[i];
  const Eigen::Vector3d a = NearEnd(e);
  if (dJointGetType(e.near_ball) == dJointTypeUniversal) {
    // ODE sets both anchors of a universal joint from one world point and the bodies' current
    // poses: move the previous element for a moment so its far end lies at this element's near
    // end, and both anchors land exactly on the element ends.
    const dBodyID previous = elements_[i - 1].body;
    const Eigen::Vector3d c = ToEigen(dBodyGetPosition(previous));
    const Eigen::Vector3d shifted = c + (a - FarEnd(elements_[i - 1]));
    dBodySetPosition(previous, shifted.x(), shifted.y(), shifted.z());
    dJointSetUniversalAnchor(e.near_ball, a.x(), a.y(), a.z());
    dBodySetPosition(previous, c.x(), c.y(), c.z());
    return;
  }
  dJointSetBallAnchor(e.near_ball, a.x(), a.y(), a.z());
  // ODE takes the second anchor in the second body's frame.
  const Eigen::Vector3d b_B =
      i == 0 ? uav_.p_BA : Eigen::Vector3d(0.0, 0.0, 0.5 * elements_[i - 1].length);
  dJointSetBallAnchor2(e.near_ball, b_B.x(), b_B.y(), b_B.z());
}

void OdeTether::SetUniversalAxes(dJointID joint,
                                 const Eigen::Vector3d& u,
                                 const Eigen::Vector3d& u_prev) {
  // Axis 1 in the element of axis u, axis 2 in the previous one (axis u_prev), both across the
  // tether: the bending axis n = u x u_prev (any normal when straight) and u_prev x n.
  Eigen::Vector3d n = u.cross(u_prev);
  if (n.norm() < 1e-6) n = u.unitOrthogonal();
  n.normalize();
  const Eigen::Vector3d m = u_prev.cross(n).normalized();
  // ODE pairs each new axis with the other's old one: set first the axis whose pair is further
  // from parallel.
  dVector3 old1;
  dVector3 old2;
  dJointGetUniversalAxis1(joint, old1);
  dJointGetUniversalAxis2(joint, old2);
  if (std::abs(ToEigen(old1).dot(m)) < std::abs(ToEigen(old2).dot(n))) {
    dJointSetUniversalAxis2(joint, m.x(), m.y(), m.z());
    dJointSetUniversalAxis1(joint, n.x(), n.y(), n.z());
  } else {
    dJointSetUniversalAxis1(joint, n.x(), n.y(), n.z());
    dJointSetUniversalAxis2(joint, m.x(), m.y(), m.z());
  }
}

void OdeTether::ResetDrumAnchor() {
  const Eigen::Vector3d b = FarEnd(elements_.back());
  dJointSetBallAnchor(drum_ball_, b.x(), b.y(), b.z());
  dJointSetBallAnchor2(drum_ball_, drum_.p_BA.x(), drum_.p_BA.y(), drum_.p_BA.z());
}

void OdeTether::AttachDrum() {
  dJointAttach(drum_ball_, elements_.back().body, drum_.body);
  ResetDrumAnchor();
}

void OdeTether::ApplyLength() {
  const TetherLayout& layout = model_->layout;
  const double min_length = kMergeFraction * layout.element_lengths[0];
  length_ = std::clamp(target_length_, min_length, layout.total_length());
  for (;;) {
    Element& last = elements_.back();
    const int k = last.joint;
    const double wanted = length_ - layout.joint_arc[k];
    const std::size_t elements = layout.element_lengths.size();
    if (k + 1 < static_cast<int>(elements) &&
        wanted >= layout.element_lengths[k] + kSplitFraction * layout.element_lengths[k + 1]) {
      Split();
    } else if (elements_.size() > 1 && wanted < kMergeFraction * layout.element_lengths[k]) {
      Merge();
    } else {
      break;
    }
  }
  Element& last = elements_.back();
  const double wanted = length_ - layout.joint_arc[last.joint];
  if (wanted == last.length) return;
  // Grow or shrink at the drum end, keeping the UAV end and the motion of the element.
  const Eigen::Vector3d a = NearEnd(last);
  const Eigen::Vector3d u = Axis(last);
  const Eigen::Vector3d w = ToEigen(dBodyGetAngularVel(last.body));
  const Eigen::Vector3d c = ToEigen(dBodyGetPosition(last.body));
  const Eigen::Vector3d v_a = ToEigen(dBodyGetLinearVel(last.body)) + w.cross(a - c);
  const Eigen::Vector3d c_new = a + 0.5 * wanted * u;
  dBodySetPosition(last.body, c_new.x(), c_new.y(), c_new.z());
  const Eigen::Vector3d v_new = v_a + w.cross(c_new - a);
  dBodySetLinearVel(last.body, v_new.x(), v_new.y(), v_new.z());
  SetLength(last, wanted);
  ResetNearAnchor(elements_.size() - 1);
  ResetDrumAnchor();
}

void OdeTether::Split() {
  const TetherLayout& layout = model_->layout;
  Element& last = elements_.back();
  const int k = last.joint;
  const double total = last.length;
  const double first_length = layout.element_lengths[k];
  const Eigen::Vector3d a = NearEnd(last);
  const Eigen::Matrix3d R = RotationOf(last.body);
  const Eigen::Vector3d u = R.col(2);
  const Eigen::Vector3d w = ToEigen(dBodyGetAngularVel(last.body));
  const Eigen::Vector3d c = ToEigen(dBodyGetPosition(last.body));
  const Eigen::Vector3d v_a = ToEigen(dBodyGetLinearVel(last.body)) + w.cross(a - c);
  // The first part stays the element k, the rest becomes element k+1 along the same line.
  const Eigen::Vector3d c1 = a + 0.5 * first_length * u;
  dBodySetPosition(last.body, c1.x(), c1.y(), c1.z());
  const Eigen::Vector3d v1 = v_a + w.cross(c1 - a);
  dBodySetLinearVel(last.body, v1.x(), v1.y(), v1.z());
  SetLength(last, first_length);
  ResetNearAnchor(elements_.size() - 1);
  const Eigen::Vector3d m = a + first_length * u;
  const double rest = std::max(total - first_length, 1e-6);
  CreateElement(k + 1, rest, m, R);
  Element& added = elements_.back();
  const Eigen::Vector3d c2 = m + 0.5 * rest * u;
  const Eigen::Vector3d v2 = v_a + w.cross(c2 - a);
  dBodySetLinearVel(added.body, v2.x(), v2.y(), v2.z());
  dBodySetAngularVel(added.body, w.x(), w.y(), w.z());
  AttachDrum();
}

void OdeTether::Merge() {
  const TetherLayout& layout = model_->layout;
  Element& last = elements_.back();
  Element& prev = elements_[elements_.size() - 2];
  const Eigen::Vector3d a = NearEnd(prev);
  const Eigen::Vector3d b = FarEnd(last);
  const double m_prev = density_ * prev.length;
  const double m_last = density_ * last.length;
  const Eigen::Vector3d v = (m_prev * ToEigen(dBodyGetLinearVel(prev.body)) +
                             m_last * ToEigen(dBodyGetLinearVel(last.body))) /
                            (m_prev + m_last);
  const double merged = layout.element_lengths[prev.joint] + last.length;
  if (last.motor) dJointDestroy(last.motor);
  dJointDestroy(last.near_ball);
  dGeomDestroy(last.geom);
  dBodyDestroy(last.body);
  elements_.pop_back();
  Element& e = elements_.back();
  const Eigen::Vector3d u_old = Axis(e);
  Eigen::Vector3d u = b - a;
  u = u.norm() > 1e-12 ? Eigen::Vector3d(u.normalized()) : u_old;
  SetRotation(e.body, Eigen::Quaterniond::FromTwoVectors(u_old, u) * RotationOf(e.body));
  const Eigen::Vector3d c = a + 0.5 * merged * u;
  dBodySetPosition(e.body, c.x(), c.y(), c.z());
  dBodySetLinearVel(e.body, v.x(), v.y(), v.z());
  SetLength(e, merged);
  if (dJointGetType(e.near_ball) == dJointTypeUniversal) {
    SetUniversalAxes(e.near_ball, Axis(e), Axis(elements_[elements_.size() - 2]));
  }
  ResetNearAnchor(elements_.size() - 1);
  AttachDrum();
}

void OdeTether::ApplyStiffness() {
  if (stiffness_ <= 0.0) return;
  for (std::size_t i = 1; i < elements_.size(); ++i) {
    const Element& e = elements_[i];
    const Eigen::Matrix3d R1 = RotationOf(elements_[i - 1].body);
    const Eigen::AngleAxisd rel(R1.transpose() * RotationOf(e.body));
    const Eigen::Vector3d phi = rel.angle() * rel.axis();  // In the previous element's frame.
    if (e.motor) {
      // The motor's target relative rate -(k/c)phi adds the spring torque -k phi to the damper.
      for (const int axis : {0, 1, 2}) {
        dJointSetAMotorParam(
            e.motor, dParamVel + axis * dParamGroup, stiffness_ / damping_ * phi[axis]);
      }
    } else {
      const Eigen::Vector3d tau = R1 * (stiffness_ * phi);
      dBodyAddTorque(elements_[i - 1].body, tau.x(), tau.y(), tau.z());
      dBodyAddTorque(e.body, -tau.x(), -tau.y(), -tau.z());
    }
  }
}

void OdeTether::AddContacts() {
  contact_count_ = 0;
  if (contacts_ == nullptr) return;
  dContact contact[kMaxContactsPerPair];
  for (dContact& c : contact) {
    c = dContact{};
    c.surface.mode = dContactApprox1;
    c.surface.mu = contacts_->friction();
  }
  for (Element& e : elements_) {
    int touching = 0;
    auto emit = [&](dGeomID other) {
      const int n =
          dCollide(e.geom, other, kMaxContactsPerPair, &contact[0].geom, sizeof(dContact));
      for (int i = 0; i < n; ++i) {
        dJointID joint = dJointCreateContact(world_, contact_group_, &contact[i]);
        dJointAttach(joint, e.body, nullptr);
      }
      touching += n;
    };
    if (plane_) emit(plane_);
    if (contacts_->has_map()) {
      contacts_->BoxesNear(NearEnd(e), FarEnd(e), radius_, kContactMargin, &e.cache, &boxes_);
      for (const ContactBox& box : boxes_) {
        dGeomBoxSetLengths(probe_box_, box.size, box.size, box.size);
        dGeomSetPosition(probe_box_, box.centre.x(), box.centre.y(), box.centre.z());
        emit(probe_box_);
      }
    }
    if (touching > 0) ++contact_count_;
  }
}

void OdeTether::Step(double dt) {
  min_step_s_ = std::min(min_step_s_, dt);
  max_step_s_ = std::max(max_step_s_, dt);
  ApplyLength();
  ApplyStiffness();
  AddContacts();
  dWorldQuickStep(world_, dt);
  dJointGroupEmpty(contact_group_);
  // Joint feedback: force on body 2 (the UAV for element 0's near joint, the drum for the last).
  uav_force_ = ToEigen(elements_.front().feedback->f2);
  drum_force_ = ToEigen(drum_feedback_.f2);
}

void OdeTether::HangingJoints(std::vector<TetherJointState>* joints) const {
  const TetherLayout& layout = model_->layout;
  joints->clear();
  for (const Element& e : elements_) {
    joints->push_back({NearEnd(e), ToEigen(e.feedback->f1).norm(), e.length});
  }
  // The element at the drum may span the next physical joint: it sits on the element's axis.
  const Element& last = elements_.back();
  const int next = last.joint + 1;
  if (next < static_cast<int>(layout.joint_arc.size()) &&
      layout.joint_arc[next] <= length_ + 1e-9) {
    const double first = layout.element_lengths[last.joint];
    const Eigen::Vector3d p = NearEnd(last) + first * Axis(last);
    joints->back().rest_length = first;
    joints->push_back({p, ToEigen(drum_feedback_.f1).norm(), std::max(0.0, last.length - first)});
  }
}

std::string OdeTether::Divergence() const {
  std::ostringstream why;
  for (std::size_t i = 0; i < elements_.size(); ++i) {
    const Element& e = elements_[i];
    const Eigen::Vector3d p = ToEigen(dBodyGetPosition(e.body));
    const Eigen::Vector3d v = ToEigen(dBodyGetLinearVel(e.body));
    if (!p.allFinite() || !v.allFinite()) {
      why << "tether element " << i << " has a non-finite position or velocity";
      return why.str();
    }
    if (v.norm() > kMaxSpeed) {
      why << "tether element " << i << " moves at " << v.norm() << " m/s";
      return why.str();
    }
    const auto [a1, a2] = JointAnchors(e.near_ball);
    const double gap = (a1 - a2).norm();
    if (gap > kMaxJointGap) {
      why << "tether joint " << e.joint << " opened by " << gap << " m";
      return why.str();
    }
  }
  return {};
}

}  // namespace

std::unique_ptr<TetherPhysics> MakeOdeTether(const TetherInit& init) {
  return std::make_unique<OdeTether>(init);
}

}  // namespace marsupial::sim
