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

}  // namespace
}  // namespace marsupial::sim
