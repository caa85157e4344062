// Tests of the ode tether backend on chains hung between bodies held in place.
#include <cmath>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>
#include <ode/ode.h>

#include "marsupial/sim/model.hpp"

#include "contact_geometry.hpp"
#include "tether_physics.hpp"

namespace marsupial::sim {
namespace {

// An ODE world with two kinematic bodies (the UAV end A and the drum end O) and a tether.
class Rig {
 public:
  Rig(const Model& model,
      const Eigen::Vector3d& p_A,
      const Eigen::Vector3d& p_O,
      double length,
      double gravity = -kGravity)
      : model_(model), contacts_(model_) {
    dInitODE2(0);
    world_ = dWorldCreate();
    dWorldSetGravity(world_, 0.0, 0.0, gravity);
    uav_ = MakeBody(p_A);
    drum_ = MakeBody(p_O);
    TetherInit init;
    init.model = &model_;
    init.world = world_;
    init.uav.body = uav_;
    init.drum.body = drum_;
    init.deployed_length = length;
    init.p_W_joints = VShapeJoints(model_.layout, p_A, p_O, length);
    init.contacts = &contacts_;
    tether_ = MakeOdeTether(init);
  }
  ~Rig() {
    tether_.reset();
    dWorldDestroy(world_);
    dCloseODE();
  }
  dBodyID MakeBody(const Eigen::Vector3d& p) {
    dBodyID body = dBodyCreate(world_);
    dBodySetPosition(body, p.x(), p.y(), p.z());
    dBodySetKinematic(body);
    return body;
  }
  TetherPhysics& tether() { return *tether_; }
  // The element bodies from the UAV end to the drum end, walking the chain's joints.
  std::vector<dBodyID> Elements() const {
    std::vector<dBodyID> elements;
    dBodyID previous = uav_;
    dBodyID current = dJointGetBody(dBodyGetJoint(uav_, 0), 0);
    while (current != drum_ && current != nullptr) {
      elements.push_back(current);
      dBodyID next = nullptr;
      for (int i = 0; i < dBodyGetNumJoints(current); ++i) {
        const dJointID joint = dBodyGetJoint(current, i);
        const int type = dJointGetType(joint);
        if (type != dJointTypeBall && type != dJointTypeUniversal) continue;
        const dBodyID other = dJointGetBody(joint, dJointGetBody(joint, 0) == current ? 1 : 0);
        if (other != previous) next = other;
      }
      previous = current;
      current = next;
    }
    return elements;
  }
  // The joint that holds element i to element i-1 (or the UAV for i = 0).
  dJointID NearJoint(const std::vector<dBodyID>& elements, std::size_t i) const {
    const dBodyID previous = i == 0 ? uav_ : elements[i - 1];
    for (int j = 0; j < dBodyGetNumJoints(elements[i]); ++j) {
      const dJointID joint = dBodyGetJoint(elements[i], j);
      const int type = dJointGetType(joint);
      if ((type == dJointTypeBall || type == dJointTypeUniversal) &&
          (dJointGetBody(joint, 0) == previous || dJointGetBody(joint, 1) == previous)) {
        return joint;
      }
    }
    return nullptr;
  }
  void Run(double seconds) {
    const int steps = static_cast<int>(std::lround(seconds / model_.sim.step_s));
    for (int i = 0; i < steps; ++i) tether_->Step(model_.sim.step_s);
  }
  double MaxGap() {
    std::vector<TetherJointState> joints;
    tether_->HangingJoints(&joints);
    double gap = 0.0;
    for (std::size_t k = 1; k < joints.size(); ++k) {
      const double expected = model_.layout.element_lengths[k - 1];
      gap = std::max(gap, std::abs((joints[k].p_W - joints[k - 1].p_W).norm() - expected));
    }
    return gap;
  }

 private:
  Model model_;
  ContactGeometry contacts_;
  dWorldID world_ = nullptr;
  dBodyID uav_ = nullptr;
  dBodyID drum_ = nullptr;
  std::unique_ptr<TetherPhysics> tether_;
};

Model ChainModel(int elements, double element_length) {
  TetherConfig tether;
  tether.initial_free_elements = elements;
  tether.initial_free_element_length = element_length;
  tether.element_length = element_length;
  tether.coiled_elements = 0;
  tether.max_length = elements * element_length;
  Model model;
  model.tether = tether;
  model.layout = MakeTetherLayout(tether);
  model.ground_plane = false;
  return model;
}

// Sag of a catenary of length L between level points a span h apart: solve sinh(A)/A = L/h.
double CatenarySag(double h, double L) {
  double lo = 1e-9;
  double hi = 50.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (std::sinh(mid) / mid < L / h ? lo : hi) = mid;
  }
  const double a = h / (2.0 * lo);
  return a * (std::cosh(h / (2.0 * a)) - 1.0);
}

TEST(OdeTether, LevelChainSettlesToTheCatenarySagAndCarriesItsWeight) {
  const Model model = ChainModel(20, 0.15);
  Rig rig(model, {0.0, 0.0, 5.0}, {2.5, 0.0, 5.0}, 3.0);
  rig.Run(20.0);
  std::vector<TetherJointState> joints;
  rig.tether().HangingJoints(&joints);
  ASSERT_EQ(joints.size(), 21u);  // joints 0..20: the last one is the outlet itself
  double lowest = 5.0;
  for (const auto& j : joints) lowest = std::min(lowest, j.p_W.z());
  EXPECT_NEAR(5.0 - lowest, CatenarySag(2.5, 3.0), 0.01);
  const double weight = 3.0 * model.tether.linear_density * kGravity;
  const double vertical = rig.tether().UavEndForce().z() + rig.tether().DrumEndForce().z();
  EXPECT_NEAR(-vertical, weight, 0.02 * weight);
  EXPECT_LT(rig.MaxGap(), 1e-3);
  EXPECT_EQ(rig.tether().Divergence(), "");
}

TEST(OdeTether, PaysOutAndReelsInContinuously) {
  Model model = ChainModel(60, 0.15);
  Rig rig(model, {0.0, 0.0, 5.0}, {2.0, 0.0, 4.0}, 2.5);
  rig.Run(2.0);
  const int before = rig.tether().element_count();
  double length = 2.5;
  // Pay out 2 m at 0.2 m/s, then reel in 2 m at 0.3 m/s (the span is 2.24 m).
  for (int i = 0; i < 10000; ++i) {
    length += 0.2 * model.sim.step_s;
    rig.tether().SetDeployedLength(length);
    rig.tether().Step(model.sim.step_s);
    ASSERT_LT(rig.MaxGap(), 3e-3) << "step " << i;
  }
  EXPECT_NEAR(rig.tether().deployed_length(), 4.5, 1e-9);
  EXPECT_GT(rig.tether().element_count(), before + 10);
  for (int i = 0; i < 6667; ++i) {
    length -= 0.3 * model.sim.step_s;
    rig.tether().SetDeployedLength(length);
    rig.tether().Step(model.sim.step_s);
    ASSERT_LT(rig.MaxGap(), 3e-3) << "step " << i;
  }
  EXPECT_NEAR(rig.tether().deployed_length(), 2.5, 1e-3);
  EXPECT_EQ(rig.tether().element_count(), 17);  // 16 of 0.15 m and 0.1 m at the drum
  EXPECT_EQ(rig.tether().Divergence(), "");
}

TEST(OdeTether, JointStiffnessStraightensABentChainWithoutGravity) {
  Model model = ChainModel(2, 0.15);
  model.tether.joint_stiffness = 0.01;
  // Ends 0.2 m apart with 0.3 m of tether: a V; without gravity stiffness pushes the ends apart,
  // but they are held, so the V must keep its shape and the ends feel an outward push.
  Rig rig(model, {0.0, 0.0, 1.0}, {0.2, 0.0, 1.0}, 0.3, 0.0);
  rig.Run(2.0);
  EXPECT_LT(rig.tether().UavEndForce().x(), -1e-3);
  EXPECT_GT(rig.tether().DrumEndForce().x(), 1e-3);
}

// Twist of body b relative to body a about a's z axis (the element axis) [rad].
double Twist(dBodyID a, dBodyID b) {
  auto rotation = [](dBodyID body) {
    const dReal* r = dBodyGetRotation(body);
    Eigen::Matrix3d m;
    m << r[0], r[1], r[2], r[4], r[5], r[6], r[8], r[9], r[10];
    return m;
  };
  const Eigen::Matrix3d rel = rotation(a).transpose() * rotation(b);
  return std::atan2(rel(1, 0) - rel(0, 1), rel(0, 0) + rel(1, 1));
}

// Spins the UAV-end element about its own axis on a straight chain without gravity: ball joints
// let it turn alone, universal joints pass the twist on to its neighbour.
double TwistAfterSpin(OdeJoint joint_kind) {
  Model model = ChainModel(4, 0.15);
  model.tether.joint_damping = 0.0;
  model.tether.joint_stiffness = 0.0;
  model.sim.ode_joint = joint_kind;
  Rig rig(model, {0.0, 0.0, 1.0}, {0.6, 0.0, 1.0}, 0.6, 0.0);
  const std::vector<dBodyID> elements = rig.Elements();
  EXPECT_EQ(elements.size(), 4u);
  const int expected = joint_kind == OdeJoint::kUniversal ? dJointTypeUniversal : dJointTypeBall;
  EXPECT_EQ(dJointGetType(rig.NearJoint(elements, 0)), dJointTypeBall);  // the UAV end
  for (std::size_t i = 1; i < elements.size(); ++i) {
    EXPECT_EQ(dJointGetType(rig.NearJoint(elements, i)), expected) << "joint " << i;
  }
  dBodySetAngularVel(elements[1], 2.0, 0.0, 0.0);  // about the chain's axis (world x)
  rig.Run(0.2);
  EXPECT_EQ(rig.tether().Divergence(), "");
  EXPECT_LT(rig.MaxGap(), 1e-3);
  return std::abs(Twist(elements[1], elements[2]));
}

TEST(OdeTether, BallJointsLetAnElementTwistAlone) {
  EXPECT_GT(TwistAfterSpin(OdeJoint::kBall), 0.2);
}

TEST(OdeTether, UniversalJointsCarryTwistToTheNeighbour) {
  EXPECT_LT(TwistAfterSpin(OdeJoint::kUniversal), 0.01);
}

TEST(OdeTether, UniversalJointsPayOutAndReelInWithClosedJoints) {
  Model model = ChainModel(60, 0.15);
  model.sim.ode_joint = OdeJoint::kUniversal;
  Rig rig(model, {0.0, 0.0, 5.0}, {2.0, 0.0, 4.0}, 2.5);
  rig.Run(2.0);
  double length = 2.5;
  for (int i = 0; i < 5000; ++i) {
    length += 0.3 * model.sim.step_s;
    rig.tether().SetDeployedLength(length);
    rig.tether().Step(model.sim.step_s);
    ASSERT_LT(rig.MaxGap(), 3e-3) << "step " << i;
  }
  for (int i = 0; i < 5000; ++i) {
    length -= 0.3 * model.sim.step_s;
    rig.tether().SetDeployedLength(length);
    rig.tether().Step(model.sim.step_s);
    ASSERT_LT(rig.MaxGap(), 3e-3) << "step " << i;
  }
  EXPECT_NEAR(rig.tether().deployed_length(), 2.5, 1e-3);
  EXPECT_EQ(rig.tether().Divergence(), "");
}

TEST(OdeTether, RestsOnTheGroundPlane) {
  Model model = ChainModel(40, 0.15);
  model.ground_plane = true;
  Rig rig(model, {0.0, 0.0, 1.0}, {3.0, 0.0, 1.0}, 6.0);
  rig.Run(10.0);
  std::vector<TetherJointState> joints;
  rig.tether().HangingJoints(&joints);
  double lowest = 1.0;
  for (const auto& j : joints) lowest = std::min(lowest, j.p_W.z());
  EXPECT_GT(lowest, -0.002);
  EXPECT_LT(lowest, 0.01);
  EXPECT_GT(rig.tether().contact_count(), 5);
}

}  // namespace
}  // namespace marsupial::sim
