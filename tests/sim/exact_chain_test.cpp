// Tests of ExactChain: static equilibria, ODE dWorldStep agreement, energy, variable length.
#include "marsupial/sim/exact_chain.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>
#include <ode/ode.h>

namespace marsupial::sim {
namespace {

using Eigen::Vector3d;

constexpr double kPi = 3.14159265358979323846;

// Exact equilibrium of a planar chain of rigid links with bending springs, solved by Newton.
struct DiscreteEquilibrium {
  std::vector<Vector3d> joints;       // N + 1 points.
  Vector3d f_end = Vector3d::Zero();  // Force of the support at the last joint on the chain [N].
  bool converged = false;
};

// The continuous (inextensible, perfectly flexible) catenary through two points.
struct Catenary {
  double a = 0.0;   // Catenary parameter [m].
  double x0 = 0.0;  // Horizontal position of the vertex from the first point [m].
  double s0 = 0.0;  // Arc length from the first point to the vertex [m].
  Vector3d p0, horizontal;
  double z0 = 0.0;  // Height of the vertex's curve offset: z(x) = p0.z + a (cosh((x-x0)/a) - c0).

  Vector3d At(double x) const {
    return p0 + x * horizontal +
           Vector3d::UnitZ() * (a * (std::cosh((x - x0) / a) - std::cosh(x0 / a)));
  }
  double Slope(double x) const { return std::sinh((x - x0) / a); }
};

Catenary SolveContinuous(const Vector3d& p0, const Vector3d& p1, double length) {
  Catenary c;
  c.p0 = p0;
  Vector3d d = p1 - p0;
  const double v = d.z();
  d.z() = 0.0;
  const double h = d.norm();
  c.horizontal = d / h;
  const double r = std::sqrt(length * length - v * v) / h;
  // sinh(A) / A = r by Newton on ln.
  double big_a = std::sqrt(6.0 * (r - 1.0));
  for (int it = 0; it < 100; ++it) {
    const double f = std::log(std::sinh(big_a) / big_a) - std::log(r);
    const double df = 1.0 / std::tanh(big_a) - 1.0 / big_a;
    big_a -= f / df;
  }
  c.a = h / (2.0 * big_a);
  c.x0 = 0.5 * h - c.a * std::atanh(v / length);
  c.s0 = c.a * std::sinh(c.x0 / c.a);
  return c;
}

// Distance from p to the catenary curve, by Newton on the horizontal parameter.
double DistanceToCurve(const Catenary& c, const Vector3d& p) {
  const Vector3d rel = p - c.p0;
  double x = rel.dot(c.horizontal);
  for (int it = 0; it < 50; ++it) {
    const Vector3d q = c.At(x);
    const Vector3d t = c.horizontal + Vector3d::UnitZ() * c.Slope(x);
    const Vector3d dt = Vector3d::UnitZ() * std::cosh((x - c.x0) / c.a) / c.a;
    const double g = (q - p).dot(t);
    const double dg = t.dot(t) + (q - p).dot(dt);
    const double step = g / dg;
    x -= step;
    if (std::abs(step) < 1e-15) break;
  }
  // Remove the out-of-plane offset too: the distance is 3D.
  return (c.At(x) - p).norm();
}

DiscreteEquilibrium SolveDiscrete(const Vector3d& p0,
                                  const Vector3d& p1,
                                  int n,
                                  double element,
                                  double density,
                                  double stiffness,
                                  double gravity) {
  DiscreteEquilibrium eq;
  Vector3d d = p1 - p0;
  const double big_v = d.z();
  d.z() = 0.0;
  const double big_h = d.norm();
  const Vector3d horizontal = d / big_h;
  const Catenary c = SolveContinuous(p0, p1, n * element);
  const int size = n + 2;
  Eigen::VectorXd x(size);
  for (int i = 0; i < n; ++i) {
    x[i] = std::atan(((i + 0.5) * element - c.s0) / c.a);
  }
  const double mass = density * element;
  x[n] = density * gravity * c.a;
  x[n + 1] = density * gravity * (n * element - c.s0);
  std::vector<double> weight(n);
  for (int k = 0; k < n; ++k) {
    weight[k] = gravity * mass * element * (0.5 + (n - 1 - k));
  }
  auto residual = [&](const Eigen::VectorXd& y, Eigen::VectorXd* r, Eigen::MatrixXd* jac) {
    r->setZero(size);
    if (jac) jac->setZero(size, size);
    for (int k = 0; k < n; ++k) {
      const double cs = std::cos(y[k]);
      const double sn = std::sin(y[k]);
      double spring = 0.0;
      if (k > 0) spring += stiffness * (y[k] - y[k - 1]);
      if (k < n - 1) spring += stiffness * (y[k] - y[k + 1]);
      (*r)[k] = weight[k] * cs + spring + y[n] * element * sn - y[n + 1] * element * cs;
      (*r)[n] -= element * cs;
      (*r)[n + 1] -= element * sn;
      if (jac) {
        (*jac)(k, k) = -weight[k] * sn + y[n] * element * cs + y[n + 1] * element * sn;
        if (k > 0) {
          (*jac)(k, k) += stiffness;
          (*jac)(k, k - 1) -= stiffness;
        }
        if (k < n - 1) {
          (*jac)(k, k) += stiffness;
          (*jac)(k, k + 1) -= stiffness;
        }
        (*jac)(k, n) = element * sn;
        (*jac)(k, n + 1) = -element * cs;
        (*jac)(n, k) = element * sn;
        (*jac)(n + 1, k) = -element * cs;
      }
    }
    (*r)[n] += big_h;
    (*r)[n + 1] += big_v;
  };
  Eigen::VectorXd r;
  Eigen::MatrixXd jac;
  for (int it = 0; it < 100; ++it) {
    residual(x, &r, &jac);
    const double norm = r.norm();
    if (norm < 1e-13) {
      eq.converged = true;
      break;
    }
    const Eigen::VectorXd step = jac.partialPivLu().solve(-r);
    double t = 1.0;
    for (int ls = 0; ls < 30; ++ls) {
      Eigen::VectorXd trial = x + t * step;
      Eigen::VectorXd rt;
      residual(trial, &rt, nullptr);
      if (rt.norm() < norm) {
        x = trial;
        break;
      }
      t *= 0.5;
    }
  }
  eq.joints.push_back(p0);
  for (int k = 0; k < n; ++k) {
    eq.joints.push_back(eq.joints.back() + element * (std::cos(x[k]) * horizontal +
                                                      std::sin(x[k]) * Vector3d::UnitZ()));
  }
  // The multipliers are the support's force at the last joint, in (horizontal, up).
  eq.f_end = x[n] * horizontal + x[n + 1] * Vector3d::UnitZ();
  return eq;
}

// Rotates the joints about the line through the end points by `angle` [rad].
std::vector<Vector3d> Swung(const std::vector<Vector3d>& joints, double angle) {
  const Vector3d axis = (joints.back() - joints.front()).normalized();
  const Eigen::AngleAxisd rotation(angle, axis);
  std::vector<Vector3d> out;
  for (const Vector3d& p : joints) {
    out.push_back(joints.front() + rotation * (p - joints.front()));
  }
  return out;
}

ChainEnd Held(const Vector3d& p) {
  ChainEnd end;
  end.p_W = p;
  return end;
}

double MeanJointError(const ExactChain& chain, const std::vector<Vector3d>& reference) {
  double sum = 0.0;
  for (int j = 0; j <= chain.size(); ++j) {
    sum += (chain.JointPosition(j) - reference[j]).norm();
  }
  return sum / (chain.size() + 1);
}

struct SettleCase {
  double span;
  double elevation_deg;
  double element;
};

std::vector<SettleCase> Table3Cases() {
  std::vector<SettleCase> cases;
  for (double span : {5.0, 10.0, 15.0}) {
    for (double elevation : {0.0, 40.0}) {
      for (double element : {0.05, 0.10, 0.15, 0.20}) {
        cases.push_back({span, elevation, element});
      }
    }
  }
  return cases;
}

// Settles a chain from a swung start of the other stiffness's equilibrium; returns the chain.
ExactChain Settle(const SettleCase& sc,
                  double stiffness,
                  const std::vector<Vector3d>& start,
                  double seconds) {
  ExactChainParams params;
  params.joint_stiffness = stiffness;
  params.element_length = sc.element;
  params.drag = 0.15;
  ExactChain chain(params, Swung(start, 0.05));
  const ChainEnd a = Held(start.front());
  const ChainEnd b = Held(start.back());
  const double dt = 0.01;
  for (double t = 0.0; t < seconds; t += dt) {
    const ChainStepResult r = chain.Step(dt, a, b);
    EXPECT_EQ(r.status, ChainStepStatus::kOk);
    if (r.status != ChainStepStatus::kOk) break;
  }
  return chain;
}

Vector3d EndPoint(const SettleCase& sc) {
  const double e = sc.elevation_deg * kPi / 180.0;
  return Vector3d(sc.span * std::cos(e), 0.0, sc.span * std::sin(e));
}

TEST(ExactChain, SettlesOntoTheDiscreteEquilibriumOfTable3) {
  const ExactChainParams defaults;
  double worst = 0.0;
  double worst_tension = 0.0;
  for (const SettleCase& sc : Table3Cases()) {
    const Vector3d p0 = Vector3d::Zero();
    const Vector3d p1 = EndPoint(sc);
    const double length = 1.2 * sc.span;
    const int n = static_cast<int>(std::lround(length / sc.element));
    const double g = -defaults.gravity.z();
    const DiscreteEquilibrium target =
        SolveDiscrete(p0, p1, n, sc.element, defaults.linear_density, 0.01, g);
    const DiscreteEquilibrium other =
        SolveDiscrete(p0, p1, n, sc.element, defaults.linear_density, 0.0, g);
    ASSERT_TRUE(target.converged && other.converged);
    const ExactChain chain = Settle(sc, 0.01, other.joints, 10.0);
    const double error = MeanJointError(chain, target.joints) / length;
    const double tension = std::abs(chain.Tension(n) / target.f_end.norm() - 1.0);
    std::printf(
        "span %4.1f elev %2.0f element %.2f: mean error %.2e %% of L, end tension %.2e %%\n",
        sc.span,
        sc.elevation_deg,
        sc.element,
        100.0 * error,
        100.0 * tension);
    EXPECT_LT(error, 1e-6) << sc.span << " " << sc.elevation_deg << " " << sc.element;
    EXPECT_LT(tension, 1e-3) << sc.span << " " << sc.elevation_deg << " " << sc.element;
    worst = std::max(worst, error);
    worst_tension = std::max(worst_tension, tension);
  }
  std::printf("worst mean error %.2e %% of L, worst end tension error %.2e %%\n",
              100.0 * worst,
              100.0 * worst_tension);
}

// Catenary points at 100 equal arc-length steps (the paper's sampling).
std::vector<Vector3d> Samples(const Catenary& c, double length) {
  std::vector<Vector3d> out;
  for (int i = 0; i < 100; ++i) {
    const double s = length * i / 99.0;
    out.push_back(c.At(c.x0 + c.a * std::asinh((s - c.s0) / c.a)));
  }
  return out;
}

TEST(ExactChain, WithoutStiffnessSettlesOntoTheContinuousCatenary) {
  const ExactChainParams defaults;
  double worst = 0.0;
  double worst_nearest = 0.0;
  for (const SettleCase& sc : Table3Cases()) {
    const Vector3d p0 = Vector3d::Zero();
    const Vector3d p1 = EndPoint(sc);
    const double length = 1.2 * sc.span;
    const int n = static_cast<int>(std::lround(length / sc.element));
    const double g = -defaults.gravity.z();
    const DiscreteEquilibrium other =
        SolveDiscrete(p0, p1, n, sc.element, defaults.linear_density, 0.01, g);
    ASSERT_TRUE(other.converged);
    const ExactChain chain = Settle(sc, 0.0, other.joints, 10.0);
    const Catenary c = SolveContinuous(p0, p1, length);
    const std::vector<Vector3d> samples = Samples(c, length);
    double perpendicular = 0.0;
    double nearest = 0.0;
    int counted = 0;
    for (int j = 0; j <= n; ++j) {
      const Vector3d p = chain.JointPosition(j);
      perpendicular += DistanceToCurve(c, p);
      if ((p - p0).norm() < 0.25) continue;
      double best = 1e300;
      for (const Vector3d& q : samples) best = std::min(best, (q - p).norm());
      nearest += best;
      ++counted;
    }
    perpendicular /= (n + 1) * length;
    nearest /= counted * length;
    std::printf(
        "span %4.1f elev %2.0f element %.2f: catenary error %.2e %%, nearest-sample %.3f %%\n",
        sc.span,
        sc.elevation_deg,
        sc.element,
        100.0 * perpendicular,
        100.0 * nearest);
    EXPECT_LT(perpendicular, 2e-4) << sc.span << " " << sc.elevation_deg << " " << sc.element;
    // The metric's own floor is about L / 396; the paper reports 0.26 % to 0.88 % on average.
    EXPECT_LT(nearest, 0.0035) << sc.span << " " << sc.elevation_deg << " " << sc.element;
    worst = std::max(worst, perpendicular);
    worst_nearest = std::max(worst_nearest, nearest);
  }
  std::printf("worst catenary error %.2e %% of L, worst nearest-sample %.3f %%\n",
              100.0 * worst,
              100.0 * worst_nearest);
}

// The same chain built of ODE bodies: capsule masses, ball joints, angular motors whose CFM is
// 1 / damping (implicit damping), explicit spring torques, stepped by dWorldStep.
class OdeChain {
 public:
  OdeChain(const ExactChain& chain, const Vector3d& p_a, const Vector3d& p_b) : chain_(chain) {
    dInitODE2(0);
    world_ = dWorldCreate();
    const Vector3d g = chain.params().gravity;
    dWorldSetGravity(world_, g.x(), g.y(), g.z());
    dWorldSetCFM(world_, 0.0);
    const int n = chain.size();
    for (int i = 0; i < n; ++i) {
      dBodyID body = dBodyCreate(world_);
      dMass mass;
      dMassSetCapsuleTotal(&mass, chain.mass(i), 3, chain.params().radius, chain.element_length(i));
      dBodySetMass(body, &mass);
      const Vector3d c = chain.center(i);
      dBodySetPosition(body, c.x(), c.y(), c.z());
      const Eigen::Quaterniond& q = chain.orientation(i);
      const dQuaternion dq = {q.w(), q.x(), q.y(), q.z()};
      dBodySetQuaternion(body, dq);
      dBodySetGyroscopicMode(body, 0);
      bodies_.push_back(body);
    }
    for (int j = 0; j <= n; ++j) {
      dJointID ball = dJointCreateBall(world_, nullptr);
      dJointAttach(ball, j > 0 ? bodies_[j - 1] : nullptr, j < n ? bodies_[j] : nullptr);
      const Vector3d p = j == 0 ? p_a : (j == n ? p_b : chain.JointPosition(j));
      dJointSetBallAnchor(ball, p.x(), p.y(), p.z());
    }
    const double c = chain.params().joint_damping;
    for (int j = 1; j < n && c > 0.0; ++j) {
      dJointID motor = dJointCreateAMotor(world_, nullptr);
      dJointAttach(motor, bodies_[j - 1], bodies_[j]);
      dJointSetAMotorMode(motor, dAMotorUser);
      dJointSetAMotorNumAxes(motor, 3);
      dJointSetAMotorAxis(motor, 0, 0, 1, 0, 0);
      dJointSetAMotorAxis(motor, 1, 0, 0, 1, 0);
      dJointSetAMotorAxis(motor, 2, 0, 0, 0, 1);
      for (int param : {dParamFMax, dParamFMax2, dParamFMax3}) {
        dJointSetAMotorParam(motor, param, dInfinity);
      }
      for (int param : {dParamCFM, dParamCFM2, dParamCFM3}) {
        dJointSetAMotorParam(motor, param, 1.0 / c);
      }
    }
  }
  ~OdeChain() {
    dWorldDestroy(world_);
    dCloseODE();
  }
  OdeChain(const OdeChain&) = delete;
  OdeChain& operator=(const OdeChain&) = delete;

  void SetVelocity(int i, const Vector3d& v, const Vector3d& w) {
    dBodySetLinearVel(bodies_[i], v.x(), v.y(), v.z());
    dBodySetAngularVel(bodies_[i], w.x(), w.y(), w.z());
  }
  Vector3d Axis(int i) const {
    const dReal* r = dBodyGetRotation(bodies_[i]);
    return {r[2], r[6], r[10]};
  }
  void Step(double h) {
    const double k = chain_.params().joint_stiffness;
    for (int j = 1; j < static_cast<int>(bodies_.size()); ++j) {
      const Vector3d a0 = Axis(j - 1);
      const Vector3d a1 = Axis(j);
      const Vector3d normal = a0.cross(a1);
      const double s = normal.norm();
      if (s > 1e-300 && k > 0.0) {
        const Vector3d tau = (k * std::atan2(s, a0.dot(a1)) / s) * normal;
        dBodyAddTorque(bodies_[j - 1], tau.x(), tau.y(), tau.z());
        dBodyAddTorque(bodies_[j], -tau.x(), -tau.y(), -tau.z());
      }
    }
    dWorldStep(world_, h);
  }
  Vector3d Joint(int j) const {
    const int n = static_cast<int>(bodies_.size());
    dVector3 p;
    if (j < n) {
      dBodyGetRelPointPos(bodies_[j], 0, 0, -0.5 * chain_.element_length(j), p);
    } else {
      dBodyGetRelPointPos(bodies_[n - 1], 0, 0, 0.5 * chain_.element_length(n - 1), p);
    }
    return {p[0], p[1], p[2]};
  }

 private:
  const ExactChain& chain_;
  dWorldID world_ = nullptr;
  std::vector<dBodyID> bodies_;
};

// Swings the chain about the line through its ends: a rigid rotation the joints allow.
void Kick(ExactChain& chain, OdeChain* ode, const Vector3d& p_a, const Vector3d& p_b, double rate) {
  const Vector3d w = rate * (p_b - p_a).normalized();
  for (int i = 0; i < chain.size(); ++i) {
    const Vector3d v = w.cross(chain.center(i) - p_a);
    chain.SetVelocity(i, v, w);
    if (ode) ode->SetVelocity(i, v, w);
  }
}

// Largest joint distance between ExactChain and ODE over `seconds` after a sideways kick.
double DistanceToOde(const ExactChainParams& params, double h, double seconds, double* worst_gap) {
  const int n = 30;
  const double element = 0.15;
  const Vector3d p_a = Vector3d::Zero();
  const Vector3d p_b(n * element / 1.2, 0.0, 0.0);
  const DiscreteEquilibrium eq =
      SolveDiscrete(p_a, p_b, n, element, params.linear_density, 0.01, -params.gravity.z());
  EXPECT_TRUE(eq.converged);
  ExactChain chain(params, eq.joints);
  OdeChain ode(chain, p_a, p_b);
  Kick(chain, &ode, p_a, p_b, 1.0);
  double worst = 0.0;
  *worst_gap = 0.0;
  const int steps = static_cast<int>(std::lround(seconds / h));
  for (int step = 0; step < steps; ++step) {
    const ChainStepResult r = chain.Step(h, Held(p_a), Held(p_b));
    EXPECT_EQ(r.status, ChainStepStatus::kOk);
    EXPECT_EQ(r.substeps, 1);
    ode.Step(h);
    *worst_gap = std::max(*worst_gap, r.max_gap);
    for (int j = 0; j <= n; ++j) {
      worst = std::max(worst, (chain.JointPosition(j) - ode.Joint(j)).norm());
    }
  }
  return worst;
}

TEST(ExactChain, SolvesTheSameEquationsAsOdeWorldStep) {
  // With ODE's own stabilisation (ERP 0.2) the two step the same discrete equations.
  ExactChainParams params;
  params.stabilisation = JointStabilisation::kBaumgarte;
  double gap = 0.0;
  const double distance = DistanceToOde(params, 0.001, 3.0, &gap);
  std::printf("Baumgarte: largest joint distance to dWorldStep over 3 s %.2e m, gap %.2e m\n",
              distance,
              gap);
  EXPECT_LT(distance, 1e-9);
}

TEST(ExactChain, ProjectedChainAgreesWithOdeWorldStepAfterASidewaysKick) {
  double gap = 0.0;
  const double distance = DistanceToOde(ExactChainParams{}, 0.0005, 3.0, &gap);
  std::printf("projection: largest joint distance to dWorldStep over 3 s %.2e m, gap %.2e m\n",
              distance,
              gap);
  EXPECT_LT(distance, 1e-4);
  EXPECT_LT(gap, 1e-12);
}

TEST(ExactChain, GainsNoEnergyWithoutDamping) {
  const int n = 40;
  const double element = 0.15;
  const Vector3d p_a = Vector3d::Zero();
  const Vector3d p_b(n * element / 1.2, 0.0, 1.0);
  ExactChainParams params;
  params.joint_damping = 0.0;
  const DiscreteEquilibrium eq =
      SolveDiscrete(p_a, p_b, n, element, params.linear_density, 0.01, -params.gravity.z());
  ASSERT_TRUE(eq.converged);
  ExactChain chain(params, eq.joints);
  const double rest = chain.PotentialEnergy();
  Kick(chain, nullptr, p_a, p_b, 1.0);
  const double given = chain.KineticEnergy();
  // Energy at the positions of each step, with the velocity there the mean of the velocities
  // that arrive and leave (the step's velocities live between its positions).
  std::vector<Vector3d> v_before(n), w_before(n);
  for (int i = 0; i < n; ++i) {
    v_before[i] = chain.velocity(i);
    w_before[i] = chain.angular_velocity(i);
  }
  const double dt = 0.01;
  double gain = -1e300;
  int substeps = 0;
  for (double t = 0.0; t < 10.0; t += dt) {
    const double potential = chain.PotentialEnergy();
    const ChainStepResult r = chain.Step(dt, Held(p_a), Held(p_b));
    ASSERT_EQ(r.status, ChainStepStatus::kOk);
    substeps = r.substeps;
    double kinetic = 0.0;
    for (int i = 0; i < n; ++i) {
      const Vector3d v = 0.5 * (v_before[i] + chain.velocity(i));
      const Vector3d w = 0.5 * (w_before[i] + chain.angular_velocity(i));
      const Vector3d a = chain.axis(i);
      kinetic += 0.5 * chain.mass(i) * v.squaredNorm() +
                 0.5 * chain.transverse_inertia(i) * (w - a.dot(w) * a).squaredNorm() +
                 0.5 * chain.axial_inertia(i) * a.dot(w) * a.dot(w);
      v_before[i] = chain.velocity(i);
      w_before[i] = chain.angular_velocity(i);
    }
    if (t > 0.0) gain = std::max(gain, kinetic + potential - rest - given);
  }
  std::printf("energy given %.4e J, largest gain %.2e of it (%d substeps of 10 ms)\n",
              given,
              gain / given,
              substeps);
  EXPECT_LT(gain, 1e-3 * given);
}

TEST(ExactChain, PaysOutAndReelsInWithoutJumps) {
  const int n = 30;
  const double element = 0.15;
  const Vector3d p_a = Vector3d::Zero();
  const Vector3d p_b(3.0, 0.0, 1.0);
  const ExactChainParams params;
  const DiscreteEquilibrium eq =
      SolveDiscrete(p_a, p_b, n, element, params.linear_density, 0.01, -params.gravity.z());
  ASSERT_TRUE(eq.converged);
  ExactChain chain(params, eq.joints);
  const double start_length = chain.length();
  const double dt = 0.005;
  const double rate = 0.3;
  double expected = start_length;
  double worst_jump = 0.0;
  double worst_tension_jump = 0.0;
  double worst_gap = 0.0;
  int most_elements = chain.size();
  std::vector<Vector3d> previous;
  double previous_tension = 0.0;
  for (int step = 0; step < 1200; ++step) {
    // A smooth winch: out for 3 s, back in for 3 s.
    const double payout = rate * std::sin(kPi * (step + 0.5) * dt / 3.0);
    const ChainStepResult r = chain.Step(dt, Held(p_a), Held(p_b), payout);
    ASSERT_EQ(r.status, ChainStepStatus::kOk);
    expected += payout * dt;
    worst_gap = std::max(worst_gap, r.max_gap);
    most_elements = std::max(most_elements, chain.size());
    // Joints counted from the fixed end B keep their identity through splits and merges.
    std::vector<Vector3d> joints;
    for (int k = 0; k < 20; ++k) joints.push_back(chain.JointPosition(chain.size() - k));
    const double tension = chain.Tension(chain.size());
    if (step > 0) {
      for (int k = 0; k < 20; ++k) {
        worst_jump = std::max(worst_jump, (joints[k] - previous[k]).norm());
      }
      const double change = std::abs(tension - previous_tension) / previous_tension;
      worst_tension_jump = std::max(worst_tension_jump, change);
    }
    previous = joints;
    previous_tension = tension;
  }
  std::printf(
      "length %.6f m (expected %.6f), up to %d elements, largest joint move per step %.2e m, "
      "largest end tension change per step %.2e, largest gap %.2e m\n",
      chain.length(),
      expected,
      most_elements,
      worst_jump,
      worst_tension_jump,
      worst_gap);
  EXPECT_GE(most_elements, n + 3);
  EXPECT_NEAR(chain.length(), expected, 1e-3);
  EXPECT_LT(worst_gap, 1e-12);
  EXPECT_LT(worst_jump, 2.0 * rate * dt);
  EXPECT_LT(worst_tension_jump, 0.005);
}

// Ground contacts at both ends of every element within `margin` of the plane z = 0.
std::vector<ChainContact> GroundContacts(const ExactChain& chain, double margin) {
  // As FindChainContacts lists them: by element from end B, each at its joint towards end B
  // (so each joint once; end A's is held).
  std::vector<ChainContact> contacts;
  const int n = chain.size();
  for (int i = n - 1; i >= 0; --i) {
    const double s = 0.5 * chain.element_length(i);
    const double z = (chain.center(i) + s * chain.axis(i)).z() - chain.params().radius;
    if (z < margin) contacts.push_back({n - 1 - i, s, Vector3d::UnitZ(), z});
  }
  return contacts;
}

TEST(ExactChain, LiesOnTheGroundWithoutSinking) {
  // 4.9 m of tether in a U between two points 0.5 m up and 4 m apart, its bottom 5 cm above
  // the ground: it drops, and about 3 m of it comes to rest on the ground.
  const int n = 40;
  const Vector3d p_a(0.0, 0.0, 0.5);
  const Vector3d p_b(4.0, 0.0, 0.5);
  std::vector<Vector3d> joints;
  for (int j = 0; j <= n; ++j) {
    const double s = 4.9 * j / n;
    if (s < 0.45) {
      joints.emplace_back(0.0, 0.0, 0.5 - s);
    } else if (s < 4.45) {
      joints.emplace_back(s - 0.45, 0.0, 0.05);
    } else {
      joints.emplace_back(4.0, 0.0, 0.05 + (s - 4.45));
    }
  }
  ExactChain chain(ExactChainParams{}, joints);
  double deepest = 0.0;
  double worst_gap = 0.0;
  int touching = 0;
  int solves_at_rest = 0;  // Contact re-solves in the last second.
  int steps_at_rest = 0;
  for (double t = 0.0; t < 4.0; t += 0.005) {
    const ChainStepResult r =
        chain.Step(0.005, Held(p_a), Held(p_b), 0.0, GroundContacts(chain, 0.05), 0.5);
    ASSERT_EQ(r.status, ChainStepStatus::kOk);
    worst_gap = std::max(worst_gap, r.max_gap);
    touching = r.contacts;
    if (t >= 3.0) {
      solves_at_rest += r.contact_solves;
      ++steps_at_rest;
    }
    for (int j = 0; j <= n; ++j) {
      deepest = std::min(deepest, chain.JointPosition(j).z() - chain.params().radius);
    }
  }
  std::printf(
      "deepest penetration %.2e m, %d contacts at rest, kinetic energy %.2e J, gap %.2e m, "
      "%.2f contact re-solves per step at rest\n",
      -deepest,
      touching,
      chain.KineticEnergy(),
      worst_gap,
      static_cast<double>(solves_at_rest) / steps_at_rest);
  EXPECT_LT(worst_gap, 1e-12);
  // Resting on the ground, the contacts start from the last step's forces and hold at once.
  EXPECT_LE(solves_at_rest, 2 * steps_at_rest);
  EXPECT_GT(deepest, -0.002);
  EXPECT_GT(touching, 5);
  EXPECT_LT(chain.KineticEnergy(), 1e-4);
}

TEST(ExactChain, LongTetherFallingOntoTheGroundKeepsItsJointsClosed) {
  // 45 m of tether from an outlet 1.25 m up: down to the ground, 24 m straight along it, then
  // a straight rise of 20 m back to a UAV held 5 m up and 5 m away (the benchmark's lying
  // scene). The rise falls and whips onto the ground; the projection must keep the joints
  // closed through it (chord iterations alone let the gaps grow until the chain diverged).
  const int n = 300;
  const double element = 0.15;
  const ExactChainParams params;
  const Vector3d p_a(0.0, 0.0, 1.25);
  const Vector3d p_b(5.0, 0.0, 5.0);
  const double rest = params.radius;
  auto polyline = [&](double touch_x) {
    return std::vector<Vector3d>{p_a, Vector3d(0.0, 0.0, rest), Vector3d(touch_x, 0.0, rest), p_b};
  };
  auto polyline_length = [](const std::vector<Vector3d>& p) {
    double sum = 0.0;
    for (std::size_t k = 1; k < p.size(); ++k) sum += (p[k] - p[k - 1]).norm();
    return sum;
  };
  double lo = 0.0;
  double hi = n * element;
  for (int it = 0; it < 100; ++it) {
    const double mid = 0.5 * (lo + hi);
    (polyline_length(polyline(mid)) < n * element ? lo : hi) = mid;
  }
  const std::vector<Vector3d> path = polyline(0.5 * (lo + hi));
  std::vector<Vector3d> joints;
  std::size_t segment = 0;
  double start = 0.0;
  for (int j = 0; j <= n; ++j) {
    const double s = j * element;
    while (segment + 2 < path.size() && start + (path[segment + 1] - path[segment]).norm() < s) {
      start += (path[segment + 1] - path[segment]).norm();
      ++segment;
    }
    const Vector3d d = path[segment + 1] - path[segment];
    joints.push_back(path[segment] + std::min(1.0, (s - start) / d.norm()) * d);
  }
  ExactChain chain(params, joints);
  double worst_gap = 0.0;
  double deepest = 0.0;
  for (int step = 0; step < 150; ++step) {
    // Contacts within 2 cm of the ground, as the exact backend finds them.
    const ChainStepResult r =
        chain.Step(chain.StableStep(), Held(p_a), Held(p_b), 0.0, GroundContacts(chain, 0.02), 0.3);
    ASSERT_EQ(r.status, ChainStepStatus::kOk) << "step " << step;
    worst_gap = std::max(worst_gap, r.max_gap);
    for (int j = 0; j <= n; ++j) {
      deepest = std::min(deepest, chain.JointPosition(j).z() - params.radius);
    }
  }
  std::printf("falling onto the ground: largest gap %.2e m, deepest %.2e m\n", worst_gap, -deepest);
  // Joints fall faster than 2 cm per step here, so a joint can pass the margin unseen and sink a
  // few millimetres before its contact holds it.
  EXPECT_LT(worst_gap, 1e-12);
  EXPECT_GT(deepest, -0.005);
}

}  // namespace
}  // namespace marsupial::sim
