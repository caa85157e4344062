#include "coulomb_block.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include <Eigen/Geometry>
#include <Eigen/LU>

namespace marsupial::sim {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

constexpr int kNewtonIterations = 24;
constexpr int kNewtonPerState = 3;
// A sliding contact's tangential impulse within this fraction of its cone's radius is settled.
constexpr double kSlideTolerance = 1e-9;
// A tangential impulse within this fraction of its cone's radius of the boundary is on it.
constexpr double kConeMargin = 1e-9;

using State = CoulombState;

// The part of `v` across the unit normal `n`.
Vector3d Across(const Vector3d& v, const Vector3d& n) { return v - n.dot(v) * n; }

// Two unit vectors across `n`.
void Tangents(const Vector3d& n, Vector3d* t1, Vector3d* t2) {
  const Vector3d helper = std::abs(n.x()) < 0.9 ? Vector3d::UnitX() : Vector3d::UnitY();
  *t1 = n.cross(helper).normalized();
  *t2 = n.cross(*t1);
}

// The direction a tangential impulse keeps on its cone: its own, or any across `n` if none.
Vector3d ConeDirection(const Vector3d& tangent, const Vector3d& n) {
  if (tangent.norm() > 0.0) return tangent.normalized();
  Vector3d t1;
  Vector3d t2;
  Tangents(n, &t1, &t2);
  return t1;
}

// A sliding contact's tangential impulse less the one it should have: friction times its normal
// impulse against the slip or, with no slip beyond `tolerance`, along its own direction.
Vector3d SlideError(const Vector3d& lambda,
                    const Vector3d& error,
                    const Vector3d& n,
                    double friction,
                    double tolerance) {
  const Vector3d tangent = Across(lambda, n);
  const Vector3d slip = Across(error, n);
  const double speed = slip.norm();
  const double radius = friction * n.dot(lambda);
  if (speed > tolerance) return tangent + radius * slip / speed;
  return tangent - radius * ConeDirection(tangent, n);
}

State StateOf(const Vector3d& impulse, const Vector3d& normal, double friction) {
  const double pressing = normal.dot(impulse);
  if (pressing <= 0.0) return State::kApart;
  const double tangent = Across(impulse, normal).norm();
  if (friction > 0.0 && tangent < friction * pressing * (1.0 - kConeMargin)) return State::kStick;
  return State::kSlide;
}

// The block's data as SolveCoulombBlock takes it.
struct Problem {
  const BlockMatrix& w;
  const BlockVector& e;
  const std::vector<Vector3d>& normals;
  double friction;
  double tolerance;  // [m/s]
};

// Newton's matrix, row by row.
using NewtonMatrix = Eigen::Matrix<double,
                                   Eigen::Dynamic,
                                   Eigen::Dynamic,
                                   Eigen::RowMajor,
                                   3 * kBlockContactsMax,
                                   3 * kBlockContactsMax>;

// Solves a x = b into b by Gaussian elimination with partial pivoting (a is overwritten); false
// when a pivot is zero or the solution not finite.
bool SolveInPlace(NewtonMatrix* a_in, BlockVector* b_in) {
  NewtonMatrix& a = *a_in;
  BlockVector& b = *b_in;
  const int n = static_cast<int>(a.rows());
  for (int k = 0; k < n; ++k) {
    int pivot = k;
    for (int i = k + 1; i < n; ++i) {
      if (std::abs(a(i, k)) > std::abs(a(pivot, k))) pivot = i;
    }
    if (!(std::abs(a(pivot, k)) > 0.0)) return false;
    if (pivot != k) {
      a.row(pivot).tail(n - k).swap(a.row(k).tail(n - k));
      std::swap(b(pivot), b(k));
    }
    const int rest = n - k - 1;
    for (int i = k + 1; i < n; ++i) {
      const double factor = a(i, k) / a(k, k);
      if (factor == 0.0) continue;
      a.row(i).tail(rest) -= factor * a.row(k).tail(rest);
      b(i) -= factor * b(k);
    }
  }
  for (int k = n - 1; k >= 0; --k) {
    const int rest = n - k - 1;
    b(k) = (b(k) - a.row(k).tail(rest).dot(b.tail(rest))) / a(k, k);
  }
  return b.allFinite();
}

// One contact's equations in a Newton step: `count` rows coupled to the other contacts, each
// W's rows mixed by a row of `mix` plus a row of `own` on the contact's impulse, of values `f`;
// its other equations involve its impulse only and are met by any step of it of the form
// basis * (`count` unknowns) + offset.
struct ContactRows {
  int count = 0;
  Matrix3d mix = Matrix3d::Zero();
  Matrix3d own = Matrix3d::Zero();
  Vector3d f = Vector3d::Zero();
  Matrix3d basis = Matrix3d::Zero();
  Vector3d offset = Vector3d::Zero();
};

// The equations of a contact in `state` with impulse `lambda` and velocity error `error`:
// impulse zero when apart, no velocity error when sticking, and when sliding no normal error and
// a tangential impulse of friction times the normal one against the slip.
ContactRows RowsOf(const Problem& problem,
                   State state,
                   const Vector3d& n,
                   const Vector3d& lambda,
                   const Vector3d& error) {
  const double friction = problem.friction;
  ContactRows rows;
  if (state == State::kApart) {
    rows.offset = lambda;
    return rows;
  }
  if (state == State::kStick) {
    rows.count = 3;
    rows.mix.setIdentity();
    rows.f = error;
    rows.basis.setIdentity();
    return rows;
  }
  // Sliding: the normal row is coupled.
  rows.mix.row(0) = n.transpose();
  rows.f(0) = n.dot(error);
  rows.basis.col(0) = n;
  rows.count = 1;
  if (friction == 0.0) {
    rows.offset = Across(lambda, n);
    return rows;
  }
  const Vector3d residual = SlideError(lambda, error, n, friction, problem.tolerance);
  const Vector3d slip = Across(error, n);
  const double speed = slip.norm();
  if (speed <= problem.tolerance) {
    // No slip to turn against: the tangential impulse keeps its direction d on the cone, its
    // rows P - friction d n^T.
    rows.basis.col(0) += friction * ConeDirection(Across(lambda, n), n);
    rows.offset = residual;
    return rows;
  }
  // F_t = P lambda + friction * pressing * s, s = slip / |slip|: along s its row is
  // s^T + friction n^T (the contact's own), across it (q = n x s) q^T plus
  // friction * pressing / |slip| q^T W's rows.
  const Vector3d s = slip / speed;
  const Vector3d q = n.cross(s);
  rows.mix.row(1) = friction * n.dot(lambda) / speed * q.transpose();
  rows.own.row(1) = q.transpose();
  rows.f(1) = q.dot(residual);
  rows.basis.col(0) = n - friction * s;
  rows.basis.col(1) = q;
  rows.offset = s.dot(residual) * s;
  rows.count = 2;
  return rows;
}

// One Newton step on the contacts' equations for their states, solved for the unknowns their
// coupled rows leave. False when the system is singular.
bool NewtonStep(const Problem& problem, const CoulombStates& states, BlockVector* impulse) {
  const BlockMatrix& w = problem.w;
  const std::vector<Vector3d>& normals = problem.normals;
  const auto m = static_cast<Eigen::Index>(normals.size());
  const BlockVector u = problem.e + w * *impulse;
  std::array<ContactRows, kBlockContactsMax> equations;
  std::array<Eigen::Index, kBlockContactsMax + 1> start{};
  BlockVector offset(3 * m);
  for (Eigen::Index c = 0; c < m; ++c) {
    const Eigen::Index r = 3 * c;
    equations[c] =
        RowsOf(problem, states[c], normals[c], impulse->segment<3>(r), Vector3d(u.segment<3>(r)));
    start[c + 1] = start[c] + equations[c].count;
    offset.segment<3>(r) = equations[c].offset;
  }
  const Eigen::Index size = start[m];
  NewtonMatrix reduced(size, size);
  BlockVector rhs(size);
  Eigen::Matrix<double, 1, Eigen::Dynamic, Eigen::RowMajor, 1, 3 * kBlockContactsMax> row;
  for (Eigen::Index c = 0; c < m; ++c) {
    const ContactRows& rows = equations[c];
    for (int k = 0; k < rows.count; ++k) {
      const Eigen::Index i = start[c] + k;
      row.noalias() = rows.mix.row(k) * w.middleCols(3 * c, 3).transpose();
      row.segment<3>(3 * c) += rows.own.row(k);
      rhs(i) = rows.f(k) - row.dot(offset);
      for (Eigen::Index j = 0; j < m; ++j) {
        const Eigen::Index count = equations[j].count;
        reduced.row(i).segment(start[j], count).noalias() =
            row.segment<3>(3 * j) * equations[j].basis.leftCols(count);
      }
    }
  }
  if (!SolveInPlace(&reduced, &rhs)) return false;
  for (Eigen::Index c = 0; c < m; ++c) {
    const ContactRows& rows = equations[c];
    impulse->segment<3>(3 * c) -=
        rows.basis.leftCols(rows.count) * rhs.segment(start[c], rows.count) + rows.offset;
  }
  return impulse->allFinite();
}

// Largest tangential impulse error of the sliding contacts, over their cones' radii.
double SlideResidual(const Problem& problem,
                     const BlockVector& impulse,
                     const BlockVector& u,
                     const CoulombStates& states) {
  const std::vector<Vector3d>& normals = problem.normals;
  const double friction = problem.friction;
  double largest = 0.0;
  for (std::size_t c = 0; c < normals.size(); ++c) {
    if (states[c] != State::kSlide || friction == 0.0) continue;
    const int r = 3 * static_cast<int>(c);
    const Vector3d& n = normals[c];
    const Vector3d lambda = impulse.segment<3>(r);
    const Vector3d error = u.segment<3>(r);
    const double pressing = n.dot(lambda);
    if (pressing <= 0.0) continue;
    const Vector3d residual = SlideError(lambda, error, n, friction, problem.tolerance);
    largest = std::max(largest, residual.norm() / (friction * pressing));
  }
  return largest;
}

// Moves each contact to the state its impulse and velocity error call for; true if any moved.
bool UpdateStates(const Problem& problem,
                  const BlockVector& impulse,
                  const BlockVector& u,
                  CoulombStates* states) {
  const std::vector<Vector3d>& normals = problem.normals;
  const double friction = problem.friction;
  const double tolerance = problem.tolerance;
  // Of the pressed contacts that pull, only the one pulling hardest is let go at a time.
  bool changed = false;
  int release = -1;
  double pull = 0.0;
  for (std::size_t c = 0; c < normals.size(); ++c) {
    State& state = (*states)[c];
    const int r = 3 * static_cast<int>(c);
    const Vector3d& n = normals[c];
    const Vector3d lambda = impulse.segment<3>(r);
    const Vector3d error = u.segment<3>(r);
    const double pressing = n.dot(lambda);
    const Vector3d tangent = Across(lambda, n);
    const Vector3d slip = Across(error, n);
    State next = state;
    if (state == State::kApart) {
      if (n.dot(error) < -tolerance) {
        next = friction == 0.0 || slip.norm() > tolerance ? State::kSlide : State::kStick;
      }
    } else if (pressing < 0.0) {
      if (pressing < pull) {
        pull = pressing;
        release = static_cast<int>(c);
      }
    } else if (state == State::kStick) {
      if (tangent.norm() > friction * pressing * (1.0 + kConeMargin)) next = State::kSlide;
    } else if (friction > 0.0 && slip.norm() > tolerance && slip.dot(tangent) > 0.0) {
      next = State::kStick;
    }
    changed = changed || next != state;
    state = next;
  }
  if (release >= 0) (*states)[release] = State::kApart;
  return changed || release >= 0;
}

}  // namespace

bool SolveCoulombBlock(const BlockMatrix& w,
                       const BlockVector& e,
                       const std::vector<Vector3d>& normals,
                       double friction,
                       double tolerance,
                       BlockVector* impulse,
                       CoulombStates* states_in_out) {
  const auto m = static_cast<Eigen::Index>(normals.size());
  if (m > kBlockContactsMax) return false;
  if (m == 0) return true;
  CoulombStates& states = *states_in_out;
  const Problem problem{w, e, normals, friction, tolerance};
  // A contact of unknown state starts in that of the impulse that would clear its own error
  // alone.
  const BlockVector u0 = e + w * *impulse;
  for (Eigen::Index c = 0; c < m; ++c) {
    if (states[c] != State::kUnknown) continue;
    const Eigen::Matrix3d own = w.block<3, 3>(3 * c, 3 * c);
    const Vector3d alone =
        impulse->segment<3>(3 * c) - own.partialPivLu().solve(Vector3d(u0.segment<3>(3 * c)));
    states[c] = StateOf(alone, normals[c], friction);
  }
  // States converged on before lead where they led then: the updates cycle.
  std::array<CoulombStates, kNewtonIterations> converged_states{};
  int converged_count = 0;
  int same_states = 0;
  for (int iteration = 0; iteration < kNewtonIterations; ++iteration) {
    if (!NewtonStep(problem, states, impulse)) return false;
    const BlockVector u = e + w * *impulse;
    // The states are judged once the Newton iterations for them have converged, or have had
    // kNewtonPerState.
    const bool converged = SlideResidual(problem, *impulse, u, states) <= kSlideTolerance;
    if (!converged && ++same_states < kNewtonPerState) continue;
    same_states = 0;
    if (converged) {
      const auto end = converged_states.begin() + converged_count;
      if (std::find(converged_states.begin(), end, states) != end) return false;
      converged_states[converged_count++] = states;
    }
    if (!UpdateStates(problem, *impulse, u, &states) && converged) {
      return true;
    }
  }
  return false;
}

}  // namespace marsupial::sim
