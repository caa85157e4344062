// ExactChain: the linear-time chain step (Baraff 1996, linear-time dynamics using Lagrange
// multipliers, specialised to a chain of rods joined by ball joints).
#include "marsupial/sim/exact_chain.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <string>

#include "marsupial/mission/input_error.hpp"

namespace marsupial::sim {
namespace {

using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;

constexpr double kPi = 3.14159265358979323846;
// Projection stops once every joint gap is below this [m].
constexpr double kGapTolerance = 1e-13;
constexpr int kMaxProjections = 8;
// A short element at end A merges when its axis is within 2.6 degrees of its neighbour's, or
// whatever the angle once it is shorter than this fraction of the merge length.
constexpr double kMergeAlignment = 0.999;
constexpr double kMergeFraction = 0.2;

Matrix3d Skew(const Vector3d& x) {
  Matrix3d s;
  s << 0.0, -x.z(), x.y(), x.z(), 0.0, -x.x(), -x.y(), x.x(), 0.0;
  return s;
}

// Transverse and axial inertia of a capsule of the given mass with a cylinder of `length`
// (ODE's dMassSetCapsule scaled to the mass).
void CapsuleInertia(double mass, double length, double radius, double* transverse, double* axial) {
  const double r2 = radius * radius;
  const double m_cylinder = kPi * r2 * length;
  const double m_caps = 4.0 / 3.0 * kPi * r2 * radius;
  const double scale = mass / (m_cylinder + m_caps);
  *transverse = scale * (m_cylinder * (0.25 * r2 + length * length / 12.0) +
                         m_caps * (0.4 * r2 + 0.375 * radius * length + 0.25 * length * length));
  *axial = scale * (0.5 * m_cylinder + 0.4 * m_caps) * r2;
}

Vector3d AxisOf(const Quaterniond& q) {
  return {2.0 * (q.x() * q.z() + q.w() * q.y()),
          2.0 * (q.y() * q.z() - q.w() * q.x()),
          1.0 - 2.0 * (q.x() * q.x() + q.y() * q.y())};
}

// ODE's orientation update: q += 1/2 [0, dtheta] q, then normalised.
void Rotate(const Vector3d& dtheta, Quaterniond& q) {
  const Quaterniond dq = Quaterniond(0.0, dtheta.x(), dtheta.y(), dtheta.z()) * q;
  q.coeffs() += 0.5 * dq.coeffs();
  q.normalize();
}

void Require(bool ok, const std::string& field, double value, const std::string& rule) {
  if (!ok) {
    throw InputError("exact_chain", 0, field, std::to_string(value), rule);
  }
}

}  // namespace

// Solves the factored banded system for `rhs` into `sol`.
void ExactChain::SolveBanded(int blocks,
                             const std::vector<Vector3d>& rhs,
                             std::vector<Vector3d>& sol) const {
  for (int kk = 0; kk < blocks; ++kk) {
    Vector3d z = rhs[kk];
    if (kk >= 1) z -= lower_[kk] * sol[kk - 1];
    if (kk >= 2) z -= band2_[kk] * (dinv_[kk - 2] * sol[kk - 2]);
    sol[kk] = z;
  }
  for (int kk = blocks - 1; kk >= 0; --kk) {
    Vector3d z = sol[kk];
    if (kk + 2 < blocks) z -= band2_[kk + 2] * sol[kk + 2];
    Vector3d x = dinv_[kk] * z;
    if (kk + 1 < blocks) x -= lower_[kk + 1].transpose() * sol[kk + 1];
    sol[kk] = x;
  }
}

void ExactChain::SolveContacts(double h, double friction) {
  // Projected iterations on the contact impulses, each followed by an exact re-solve of the
  // chain with the same factorisation: the joints hold exactly whatever the contacts do.
  active_contacts_ = 0;
  const int n = size();
  const int blocks = 2 * n + 1;
  contact_impulse_.assign(contacts_.size(), Vector3d::Zero());
  element_impulse_.assign(n, Vector3d::Zero());
  std::vector<int>& per_element = contacts_per_element_;
  per_element.assign(n, 0);
  int live = 0;
  for (const ChainContact& contact : contacts_) {
    const int i = n - 1 - contact.element_from_b;
    if (i >= 0 && i < n) {
      ++per_element[i];
      ++live;
    }
  }
  if (live == 0) return;
  rhs_base_ = rhs_;
  auto arm_of = [&](const ChainContact& contact, int i) -> Vector3d {
    return std::clamp(contact.s, -0.5 * l_[i], 0.5 * l_[i]) * a_axis_[i];
  };
  auto point_velocity = [&](const ChainContact& contact, int i) -> Vector3d {
    const Vector3d v_center = minv_[i] * m_[i] * (v_[i] + h * params_.gravity) +
                              minv_[i] * (sol_[2 * i] - sol_[2 * i + 2] + element_impulse_[i]);
    return v_center + sol_[2 * i + 1].cross(arm_of(contact, i));
  };
  constexpr int kIterations = 30;
  for (int iteration = 0; iteration <= kIterations; ++iteration) {
    bool changed = false;
    for (std::size_t c = 0; c < contacts_.size(); ++c) {
      const ChainContact& contact = contacts_[c];
      const int i = n - 1 - contact.element_from_b;
      if (i < 0 || i >= n) continue;
      const Vector3d u = point_velocity(contact, i);
      // Free mobility of the element at the point, times its number of contacts: an upper
      // bound on the chain's, so the iterations undershoot and converge.
      const Vector3d arm = arm_of(contact, i);
      const double inertia = inertia_t_[i] + h * 2.0 * params_.joint_damping;
      const double mobility = (minv_[i] + arm.squaredNorm() / inertia) * per_element[i];
      const Vector3d& normal = contact.n_W;
      const double gap = contact_gap_[c];
      const double target = gap >= 0.0 ? -gap / h : -0.2 * gap / h;
      const Vector3d impulse = contact_impulse_[c];
      const double lambda_n =
          std::max(0.0, impulse.dot(normal) - (u.dot(normal) - target) / mobility);
      Vector3d tangent = impulse - impulse.dot(normal) * normal;
      tangent -= (u - u.dot(normal) * normal) / mobility;
      const double limit = friction * lambda_n;
      const double norm = tangent.norm();
      if (norm > limit) tangent *= norm > 0.0 ? limit / norm : 0.0;
      const Vector3d updated = lambda_n * normal + tangent;
      if ((updated - impulse).norm() > 1e-12 * (1.0 + updated.norm())) changed = true;
      contact_impulse_[c] = updated;
    }
    if (iteration > 0 && !changed) break;
    // Re-solve the chain with the contact impulses on the right-hand side.
    rhs_ = rhs_base_;
    element_impulse_.assign(n, Vector3d::Zero());
    for (std::size_t c = 0; c < contacts_.size(); ++c) {
      const int i = n - 1 - contacts_[c].element_from_b;
      if (i < 0 || i >= n) continue;
      const Vector3d dv = minv_[i] * contact_impulse_[c];
      element_impulse_[i] += contact_impulse_[c];
      rhs_[2 * i] += dv;
      rhs_[2 * i + 2] -= dv;
      rhs_[2 * i + 1] += arm_of(contacts_[c], i).cross(contact_impulse_[c]);
    }
    SolveBanded(blocks, rhs_, sol_);
  }
  // Gaps left for the next solve of this Step.
  for (std::size_t c = 0; c < contacts_.size(); ++c) {
    const int i = n - 1 - contacts_[c].element_from_b;
    if (i < 0 || i >= n) continue;
    contact_gap_[c] += h * contacts_[c].n_W.dot(point_velocity(contacts_[c], i));
    if (contact_impulse_[c].squaredNorm() > 0.0) ++active_contacts_;
  }
}

void ExactChainParams::Validate() const {
  auto finite = [](double x) { return std::isfinite(x); };
  Require(finite(linear_density) && linear_density > 0, "linear_density", linear_density, "> 0");
  Require(finite(radius) && radius > 0, "radius", radius, "must be > 0");
  Require(finite(joint_damping) && joint_damping >= 0, "joint_damping", joint_damping, ">= 0");
  Require(finite(joint_stiffness) && joint_stiffness >= 0,
          "joint_stiffness",
          joint_stiffness,
          "must be >= 0");
  Require(finite(end_a_twist_damping) && end_a_twist_damping >= 0,
          "end_a_twist_damping",
          end_a_twist_damping,
          "must be >= 0");
  Require(finite(drag) && drag >= 0, "drag", drag, "must be >= 0");
  Require(finite(element_length) && element_length > 0, "element_length", element_length, "> 0");
  Require(min_element_ratio > 0 && min_element_ratio < 1,
          "min_element_ratio",
          min_element_ratio,
          "must be in (0, 1)");
  Require(finite(max_element_ratio) && max_element_ratio >= 1 + min_element_ratio,
          "max_element_ratio",
          max_element_ratio,
          "must be >= 1 + min_element_ratio");
  Require(erp > 0 && erp <= 1, "erp", erp, "must be in (0, 1]");
  Require(step_safety > 0 && step_safety <= 1, "step_safety", step_safety, "must be in (0, 1]");
  Require(finite(max_step_s) && max_step_s > 0, "max_step_s", max_step_s, "must be > 0");
  Require(gravity.allFinite(), "gravity", gravity.norm(), "must be finite");
}

ExactChainParams ExactChainParamsFrom(const TetherConfig& tether) {
  ExactChainParams p;
  p.linear_density = tether.linear_density;
  p.radius = tether.radius;
  p.joint_damping = tether.joint_damping;
  p.joint_stiffness = tether.joint_stiffness;
  p.element_length = tether.element_length;
  return p;
}

ExactChain::ExactChain(const ExactChainParams& params, const std::vector<Vector3d>& p_W_joints)
    : params_(params) {
  params_.Validate();
  if (p_W_joints.size() < 2) {
    throw InputError("exact_chain",
                     0,
                     "joints",
                     std::to_string(p_W_joints.size()),
                     "a chain needs at least two joints");
  }
  const int n = static_cast<int>(p_W_joints.size()) - 1;
  for (int i = 0; i < n; ++i) {
    const Vector3d d = p_W_joints[i + 1] - p_W_joints[i];
    const double len = d.norm();
    if (!(len > 0.0) || !std::isfinite(len)) {
      throw InputError("exact_chain",
                       0,
                       "joints[" + std::to_string(i + 1) + "]",
                       std::to_string(len),
                       "element length must be finite and > 0");
    }
    c_.push_back(0.5 * (p_W_joints[i] + p_W_joints[i + 1]));
    v_.push_back(Vector3d::Zero());
    w_.push_back(Vector3d::Zero());
    q_.push_back(Quaterniond::FromTwoVectors(Vector3d::UnitZ(), d / len));
    l_.push_back(len);
    m_.push_back(params_.linear_density * len);
    inertia_t_.push_back(0.0);
    inertia_a_.push_back(0.0);
    UpdateInertia(i);
  }
  force_.assign(n + 1, Vector3d::Zero());
  // Bring the element at end A within its length bounds.
  while (SplitOrMerge()) {
  }
  end_a_ = {p_W_joints.front(), Vector3d::Zero(), Vector3d::Zero(), Matrix3d::Zero()};
  end_b_ = {p_W_joints.back(), Vector3d::Zero(), Vector3d::Zero(), Matrix3d::Zero()};
}

void ExactChain::UpdateInertia(int i) {
  CapsuleInertia(m_[i], l_[i], params_.radius, &inertia_t_[i], &inertia_a_[i]);
}

double ExactChain::length() const {
  double sum = 0.0;
  for (double l : l_) {
    sum += l;
  }
  return sum;
}

Vector3d ExactChain::axis(int i) const { return AxisOf(q_[i]); }

Vector3d ExactChain::JointPosition(int j) const {
  const int n = size();
  if (j < n) {
    return c_[j] - 0.5 * l_[j] * AxisOf(q_[j]);
  }
  return c_[n - 1] + 0.5 * l_[n - 1] * AxisOf(q_[n - 1]);
}

void ExactChain::SetVelocity(int i, const Vector3d& v_W, const Vector3d& w_W) {
  v_[i] = v_W;
  w_[i] = w_W;
}

double ExactChain::KineticEnergy() const {
  double e = 0.0;
  for (int i = 0; i < size(); ++i) {
    const double w_axial = AxisOf(q_[i]).dot(w_[i]);
    e += 0.5 * m_[i] * v_[i].squaredNorm() +
         0.5 * (inertia_t_[i] * w_[i].squaredNorm() +
                (inertia_a_[i] - inertia_t_[i]) * w_axial * w_axial);
  }
  return e;
}

double ExactChain::PotentialEnergy() const {
  double e = 0.0;
  for (int i = 0; i < size(); ++i) {
    e -= m_[i] * params_.gravity.dot(c_[i]);
  }
  for (int j = 1; j < size(); ++j) {
    const Vector3d a0 = AxisOf(q_[j - 1]);
    const Vector3d a1 = AxisOf(q_[j]);
    const double theta = std::atan2(a0.cross(a1).norm(), a0.dot(a1));
    e += 0.5 * params_.joint_stiffness * theta * theta;
  }
  return e;
}

double ExactChain::StableStep() const {
  // An element turning by theta against tension T feels the explicit geometric torque K theta,
  // K = T l, on its transverse inertia I, with the joint damping C (implicit) on its relative
  // rotation. Symplectic Euler with implicit damping is stable while h^2 K < 4 I + 2 h C, i.e.
  // h < (C + sqrt(C^2 + 4 K I)) / K; without damping that is 2 sqrt(I / K), the zig-zag limit
  // h < l sqrt(rho / (3 T)) of a rod chain (omega^2 = 12 T / (m l)).
  double max_force = 0.0;
  double total_mass = 0.0;
  for (const Vector3d& f : force_) {
    max_force = std::max(max_force, f.norm());
  }
  for (double m : m_) {
    total_mass += m;
  }
  const double fallback = std::max(total_mass * params_.gravity.norm(), 1e-6);
  const double c = size() > 1 ? params_.joint_damping : 0.0;
  double limit = std::numeric_limits<double>::infinity();
  for (int i = 0; i < size(); ++i) {
    double t = std::max(force_[i].norm(), force_[i + 1].norm());
    if (max_force <= 0.0) {
      t = fallback;
    }
    const double k = std::max(t, 1e-9) * l_[i];
    limit = std::min(limit, (c + std::sqrt(c * c + 4.0 * k * inertia_t_[i])) / k);
  }
  return std::min(params_.step_safety * limit, params_.max_step_s);
}

ChainStepResult ExactChain::Step(double dt,
                                 const ChainEnd& a,
                                 const ChainEnd& b,
                                 double payout_rate,
                                 const std::vector<ChainContact>& contacts,
                                 double friction) {
  assert(dt > 0.0 && std::isfinite(dt));
  end_a_ = {a.p_W, a.v_W, a.a_W, a.mobility};
  end_b_ = {b.p_W, b.v_W, b.a_W, b.mobility};
  ChainStepResult result;
  const double limit = StableStep();
  result.substeps = std::max(1, static_cast<int>(std::ceil(dt / limit - 1e-9)));
  result.step_s = dt / result.substeps;
  Vector3d impulse_a = Vector3d::Zero();
  Vector3d impulse_b = Vector3d::Zero();
  contacts_ = contacts;
  contact_gap_.resize(contacts_.size());
  for (std::size_t c = 0; c < contacts_.size(); ++c) {
    contact_gap_[c] = contacts_[c].distance;
  }
  for (int s = 0; s < result.substeps; ++s) {
    SubStep(result.step_s, payout_rate, friction);
    impulse_a -= result.step_s * force_.front();
    impulse_b += result.step_s * force_.back();
  }
  result.contacts = active_contacts_;
  result.f_W_a = impulse_a / dt;
  result.f_W_b = impulse_b / dt;
  ComputeGaps();
  bool finite = impulse_a.allFinite() && impulse_b.allFinite();
  for (int j = 0; j <= size(); ++j) {
    result.max_gap = std::max(result.max_gap, gap_[j].norm());
    finite = finite && gap_[j].allFinite();
  }
  if (!finite || result.max_gap > 0.05 * params_.element_length) {
    result.status = ChainStepStatus::kDiverged;
  }
  return result;
}

void ExactChain::ComputeGaps() {
  const int n = size();
  gap_.resize(n + 1);
  a_axis_.resize(n);
  for (int i = 0; i < n; ++i) {
    a_axis_[i] = AxisOf(q_[i]);
  }
  for (int j = 0; j <= n; ++j) {
    const Vector3d p_after = j < n ? Vector3d(c_[j] - 0.5 * l_[j] * a_axis_[j]) : end_b_.p;
    const Vector3d p_before =
        j > 0 ? Vector3d(c_[j - 1] + 0.5 * l_[j - 1] * a_axis_[j - 1]) : end_a_.p;
    gap_[j] = p_after - p_before;
  }
}

void ExactChain::SubStep(double h, double payout_rate, double friction) {
  const int n = size();
  const int blocks = 2 * n + 1;
  const double c = params_.joint_damping;
  const double k = params_.joint_stiffness;
  diag_.resize(blocks);
  dinv_.resize(blocks);
  lower_.resize(blocks);
  rhs_.resize(blocks);
  sol_.resize(blocks);
  band2_.resize(blocks);
  minv_.resize(n);
  torque_.assign(n, Vector3d::Zero());
  ComputeGaps();

  // Joint springs about straight, explicit.
  for (int j = 1; j < n; ++j) {
    const Vector3d normal = a_axis_[j - 1].cross(a_axis_[j]);
    const double s = normal.norm();
    if (s > 1e-300 && k > 0.0) {
      const Vector3d tau = (k * std::atan2(s, a_axis_[j - 1].dot(a_axis_[j])) / s) * normal;
      torque_[j - 1] += tau;
      torque_[j] -= tau;
    }
  }

  // Unknowns in order P_0, w_0, P_1, w_1, ..., w_{n-1}, P_n: joint impulses P_j (on the element
  // after the joint) and new angular velocities w_i; joint rows are the negated velocity
  // constraints, so the matrix is symmetric and block-pentadiagonal.
  for (int i = 0; i < n; ++i) {
    minv_[i] = 1.0 / (m_[i] + h * params_.drag * l_[i]);
  }
  auto free_velocity = [&](int i) -> Vector3d {
    return minv_[i] * m_[i] * (v_[i] + h * params_.gravity);
  };
  const Vector3d rheonomic = 0.5 * payout_rate * a_axis_[0];
  for (int j = 0; j <= n; ++j) {
    const int kk = 2 * j;
    double sum_minv = 0.0;
    if (j > 0) sum_minv += minv_[j - 1];
    if (j < n) sum_minv += minv_[j];
    diag_[kk] = -sum_minv * Matrix3d::Identity();
    if (j == 0) diag_[kk] -= end_a_.mobility;
    if (j == n) diag_[kk] -= end_b_.mobility;
    band2_[kk] = j > 0 ? minv_[j - 1] : 0.0;
    const Vector3d v_after = j < n ? free_velocity(j) : Vector3d(end_b_.v + h * end_b_.a);
    const Vector3d v_before = j > 0 ? free_velocity(j - 1) : Vector3d(end_a_.v + h * end_a_.a);
    const bool projected = params_.stabilisation == JointStabilisation::kProjection;
    // Projection closes inner gaps; the end gaps (anchors moved by their bodies) and, under
    // kBaumgarte, all gaps are removed through the velocity.
    const double erp = projected ? 1.0 : params_.erp;
    Vector3d target = -erp * gap_[j] / h;
    if (j <= 1) target += rheonomic;  // Element 0 grows about its centre.
    rhs_[kk] = v_after - v_before - target;
  }
  for (int i = 0; i < n; ++i) {
    const int kk = 2 * i + 1;
    const Vector3d& a = a_axis_[i];
    const double damping = (i > 0 ? c : 0.0) + (i < n - 1 ? c : 0.0);
    const Matrix3d inertia = inertia_t_[i] * Matrix3d::Identity() +
                             (inertia_a_[i] - inertia_t_[i]) * (a * a.transpose());
    diag_[kk] = inertia + h * damping * Matrix3d::Identity();
    if (i == 0) diag_[kk] += (h * params_.end_a_twist_damping) * (a * a.transpose());
    band2_[kk] = i > 0 ? -h * c : 0.0;
    const Matrix3d arm = (0.5 * l_[i]) * Skew(a);
    lower_[kk] = arm;       // Row w_i, column P_i: -[r-]x with r- = -l/2 a.
    lower_[kk + 1] = -arm;  // Row P_{i+1}, column w_i: -[r+]x with r+ = l/2 a.
    rhs_[kk] = inertia * w_[i] + h * torque_[i];
  }

  // Block LDL^T of the banded system, then the two substitutions.
  for (int kk = 0; kk < blocks; ++kk) {
    Matrix3d d = diag_[kk];
    if (kk >= 1) {
      Matrix3d y = lower_[kk];
      if (kk >= 2) y -= band2_[kk] * lower_[kk - 1].transpose();
      const Matrix3d l1 = y * dinv_[kk - 1];
      d -= y * l1.transpose();
      lower_[kk] = l1;
    }
    if (kk >= 2) d -= (band2_[kk] * band2_[kk]) * dinv_[kk - 2];
    dinv_[kk] = d.inverse();
  }
  SolveBanded(blocks, rhs_, sol_);
  element_impulse_.assign(n, Vector3d::Zero());
  SolveContacts(h, friction);

  // New velocities, then positions.
  for (int i = 0; i < n; ++i) {
    v_[i] = free_velocity(i) + minv_[i] * (sol_[2 * i] - sol_[2 * i + 2] + element_impulse_[i]);
    w_[i] = sol_[2 * i + 1];
    c_[i] += h * v_[i];
    Rotate(h * w_[i], q_[i]);
  }
  end_a_.v += h * end_a_.a - end_a_.mobility * sol_[0];
  end_b_.v += h * end_b_.a + end_b_.mobility * sol_[2 * n];
  end_a_.p += h * end_a_.v;
  end_b_.p += h * end_b_.v;
  for (int j = 0; j <= n; ++j) {
    force_[j] = sol_[2 * j] / h;
  }

  // Pay out or reel in at end A.
  if (payout_rate != 0.0) {
    const double min_length = params_.min_element_ratio * params_.element_length;
    const double new_length = std::max(l_[0] + h * payout_rate, n == 1 ? min_length : 1e-3);
    m_[0] = std::max(m_[0] + params_.linear_density * (new_length - l_[0]), 1e-9);
    l_[0] = new_length;
    UpdateInertia(0);
    SplitOrMerge();
  }
  if (params_.stabilisation == JointStabilisation::kProjection) Project();
}

bool ExactChain::SplitOrMerge() {
  const double el = params_.element_length;
  if (l_[0] > params_.max_element_ratio * el) {
    // Split a piece of the nominal length off the far side, moving rigidly with the element.
    const Vector3d a = AxisOf(q_[0]);
    const Vector3d c_far = c_[0] + 0.5 * (l_[0] - el) * a;
    const Vector3d c_near = c_[0] - 0.5 * el * a;
    const double near_length = l_[0] - el;
    const double mass_far = m_[0] * el / l_[0];
    const Vector3d v_far = v_[0] + w_[0].cross(c_far - c_[0]);
    const Vector3d v_near = v_[0] + w_[0].cross(c_near - c_[0]);
    const double mass_near = m_[0] - mass_far;
    c_[0] = c_far;
    v_[0] = v_far;
    l_[0] = el;
    m_[0] = mass_far;
    UpdateInertia(0);
    c_.insert(c_.begin(), c_near);
    v_.insert(v_.begin(), v_near);
    w_.insert(w_.begin(), w_[0]);
    q_.insert(q_.begin(), q_[0]);
    l_.insert(l_.begin(), near_length);
    m_.insert(m_.begin(), mass_near);
    inertia_t_.insert(inertia_t_.begin(), 0.0);
    inertia_a_.insert(inertia_a_.begin(), 0.0);
    UpdateInertia(0);
    force_.insert(force_.begin() + 1, force_[0]);
    return true;
  }
  // Merge once the element is short and nearly in line with its neighbour (the merge drops the
  // kink between them), or when it is very short whatever the kink.
  const bool in_line = size() > 1 && AxisOf(q_[0]).dot(AxisOf(q_[1])) > kMergeAlignment;
  if (size() > 1 && l_[0] < params_.min_element_ratio * el &&
      (in_line || l_[0] < kMergeFraction * params_.min_element_ratio * el)) {
    // Merge the short element into its neighbour, keeping mass, momentum and angular momentum.
    const Vector3d a0 = AxisOf(q_[0]);
    const Vector3d a1 = AxisOf(q_[1]);
    const Vector3d p_first = c_[0] - 0.5 * l_[0] * a0;
    const Vector3d p_last = c_[1] + 0.5 * l_[1] * a1;
    const Vector3d chord = p_last - p_first;
    const double len = chord.norm();
    const Vector3d a = chord / len;
    const double mass = m_[0] + m_[1];
    const Vector3d center = 0.5 * (p_first + p_last);
    const Vector3d velocity = (m_[0] * v_[0] + m_[1] * v_[1]) / mass;
    Vector3d momentum = Vector3d::Zero();
    for (int i = 0; i < 2; ++i) {
      const Vector3d ai = i == 0 ? a0 : a1;
      const Matrix3d inertia = inertia_t_[i] * Matrix3d::Identity() +
                               (inertia_a_[i] - inertia_t_[i]) * (ai * ai.transpose());
      momentum += inertia * w_[i] + m_[i] * (c_[i] - center).cross(v_[i] - velocity);
    }
    // About the new axis, the two elements' mean spin: the orbital momentum of a kinked pair has
    // a part along the chord that a thin rod's tiny axial inertia would turn into a fast spin.
    const double spin =
        (inertia_a_[0] * a0.dot(w_[0]) * a0.dot(a) + inertia_a_[1] * a1.dot(w_[1]) * a1.dot(a)) /
        (inertia_a_[0] + inertia_a_[1]);
    q_[1] = Quaterniond::FromTwoVectors(a1, a) * q_[1];
    q_[1].normalize();
    c_[1] = center;
    v_[1] = velocity;
    l_[1] = len;
    m_[1] = mass;
    UpdateInertia(1);
    // Across the new axis from the angular momentum.
    const double it = inertia_t_[1];
    w_[1] = (momentum - a.dot(momentum) * a) / it + spin * a;
    c_.erase(c_.begin());
    v_.erase(v_.begin());
    w_.erase(w_.begin());
    q_.erase(q_.begin());
    l_.erase(l_.begin());
    m_.erase(m_.begin());
    inertia_t_.erase(inertia_t_.begin());
    inertia_a_.erase(inertia_a_.begin());
    force_.erase(force_.begin() + 1);
    return true;
  }
  return false;
}

void ExactChain::Project() {
  // Mass-weighted projection onto the joint constraints: (J M^-1 J^T) mu = -gap, a block-
  // tridiagonal system factored once and reused (chord iterations converge quadratically fast
  // enough, since gaps after a step are O(h^2)).
  const int n = size();
  const int joints = n + 1;
  diag_.resize(std::max<int>(diag_.size(), joints));
  dinv_.resize(std::max<int>(dinv_.size(), joints));
  lower_.resize(std::max<int>(lower_.size(), joints));
  sol_.resize(std::max<int>(sol_.size(), joints));
  ComputeGaps();
  double max_gap = 0.0;
  for (int j = 0; j < joints; ++j) {
    max_gap = std::max(max_gap, gap_[j].lpNorm<Eigen::Infinity>());
  }
  if (max_gap < kGapTolerance) return;
  auto rotational = [&](int i) -> Matrix3d {
    const double s = l_[i] * l_[i] / (4.0 * inertia_t_[i]);
    return s * (Matrix3d::Identity() - a_axis_[i] * a_axis_[i].transpose());
  };
  for (int j = 0; j < joints; ++j) {
    Matrix3d d = Matrix3d::Zero();
    if (j > 0) d += rotational(j - 1) + Matrix3d::Identity() / m_[j - 1];
    if (j < n) d += rotational(j) + Matrix3d::Identity() / m_[j];
    d.diagonal().array() *= 1.0 + 1e-12;
    if (j > 0) {
      const Matrix3d off = rotational(j - 1) - Matrix3d::Identity() / m_[j - 1];
      const Matrix3d l1 = off * dinv_[j - 1];
      d -= l1 * off.transpose();
      lower_[j] = l1;
    }
    dinv_[j] = d.inverse();
  }
  for (int iteration = 0; iteration < kMaxProjections; ++iteration) {
    for (int j = 0; j < joints; ++j) {
      Vector3d z = -gap_[j];
      if (j > 0) z -= lower_[j] * sol_[j - 1];
      sol_[j] = z;
    }
    for (int j = joints - 1; j >= 0; --j) {
      Vector3d x = dinv_[j] * sol_[j];
      if (j + 1 < joints) x -= lower_[j + 1].transpose() * sol_[j + 1];
      sol_[j] = x;
    }
    for (int i = 0; i < n; ++i) {
      const Vector3d sum = sol_[i] + sol_[i + 1];
      c_[i] += (sol_[i] - sol_[i + 1]) / m_[i];
      Rotate((-0.5 * l_[i] / inertia_t_[i]) * a_axis_[i].cross(sum), q_[i]);
    }
    ComputeGaps();
    max_gap = 0.0;
    for (int j = 0; j < joints; ++j) {
      max_gap = std::max(max_gap, gap_[j].lpNorm<Eigen::Infinity>());
    }
    if (max_gap < kGapTolerance) break;
  }
}

}  // namespace marsupial::sim
