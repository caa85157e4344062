// Tests of the Coulomb contact block against closed forms and a non-smooth Gauss-Seidel solver.
#include "exact/coulomb_block.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <gtest/gtest.h>

namespace marsupial::sim {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using Mobility = Eigen::Matrix<double, 6, 6>;
using PointRows = Eigen::Matrix<double, 3, 6>;

constexpr double kPi = 3.14159265358979323846;
constexpr double kSolverTolerance = 1e-10;  // [m/s]
// Coulomb's conditions and agreements hold to this fraction of the problem's scale.
constexpr double kRelative = 1e-6;

struct Block {
  BlockMatrix w;
  BlockVector e;
  std::vector<Vector3d> normals;
};

Matrix3d Skew(const Vector3d& v) {
  Matrix3d s;
  s << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return s;
}

Mobility BodyMobility(double mass, const Vector3d& inertia) {
  Mobility mobility = Mobility::Zero();
  mobility.topLeftCorner<3, 3>() = Matrix3d::Identity() / mass;
  mobility.bottomRightCorner<3, 3>() = inertia.cwiseInverse().asDiagonal();
  return mobility;
}

// Maps a body's (v, w) to the velocity of its point at `arm` from the centre of mass.
PointRows RowsOfPoint(const Vector3d& arm) {
  PointRows rows;
  rows << Matrix3d::Identity(), -Skew(arm);
  return rows;
}

// A point off the centre of a 2 kg body, pressed along a tilted normal.
Block OneContact(const Vector3d& e) {
  const PointRows rows = RowsOfPoint(Vector3d(0.12, -0.1, 0.1));
  Block block;
  block.w = rows * BodyMobility(2.0, Vector3d(0.05, 0.08, 0.1)) * rows.transpose();
  block.e = e;
  block.normals = {Vector3d(0.2, 0.1, 1.0).normalized()};
  return block;
}

bool Solve(const Block& block, double friction, BlockVector* impulse) {
  *impulse = BlockVector::Zero(block.e.size());
  CoulombStates states;
  states.fill(CoulombState::kUnknown);
  return SolveCoulombBlock(
      block.w, block.e, block.normals, friction, kSolverTolerance, impulse, &states);
}

double Pressing(const Vector3d& impulse, const Vector3d& n) { return n.dot(impulse); }

Vector3d Tangential(const Vector3d& v, const Vector3d& n) { return v - n.dot(v) * n; }

bool InsideCone(const Vector3d& impulse, const Vector3d& n, double friction) {
  return Pressing(impulse, n) > 0.0 &&
         Tangential(impulse, n).norm() <= friction * Pressing(impulse, n);
}

::testing::AssertionResult ObeysCoulomb(const Block& block,
                                        double friction,
                                        const BlockVector& impulse) {
  const BlockVector u = block.e + block.w * impulse;
  const double speed_scale = block.e.cwiseAbs().maxCoeff();
  const double impulse_scale =
      std::max(impulse.cwiseAbs().maxCoeff(), speed_scale / block.w.diagonal().maxCoeff());
  const double du = kRelative * speed_scale;
  const double dl = kRelative * impulse_scale;
  for (std::size_t c = 0; c < block.normals.size(); ++c) {
    const Vector3d& n = block.normals[c];
    const Vector3d lambda = impulse.segment<3>(3 * static_cast<int>(c));
    const Vector3d error = u.segment<3>(3 * static_cast<int>(c));
    const double pressing = Pressing(lambda, n);
    const double tangent = Tangential(lambda, n).norm();
    const Vector3d slip = Tangential(error, n);
    auto failure = [&](const char* what) {
      return ::testing::AssertionFailure()
             << "contact " << c << " " << what << ": impulse " << lambda.transpose() << ", error "
             << error.transpose() << ", normal " << n.transpose();
    };
    if (pressing < -dl) return failure("pulls");
    if (n.dot(error) < -du) return failure("closes");
    if (pressing > dl && n.dot(error) > du) return failure("presses while opening");
    if (tangent > friction * pressing + dl) return failure("is outside its cone");
    if (tangent < friction * pressing - dl && slip.norm() > du) {
      return failure("slips inside its cone");
    }
    if (slip.norm() > du &&
        (Tangential(lambda, n) + friction * pressing * slip.normalized()).norm() > dl) {
      return failure("does not push against the slip");
    }
  }
  return ::testing::AssertionSuccess();
}

// The sliding impulse p (n - friction s) of one contact, for the unit tangent s along which the
// slip it leaves points: bisection on the angle of s over the sign changes of the slip's part
// across s. NaN when there is none.
Vector3d SlidingImpulse(const Matrix3d& w, const Vector3d& b, const Vector3d& n, double friction) {
  const Vector3d t1 = n.unitOrthogonal();
  const Vector3d t2 = n.cross(t1);
  auto along = [&](double angle) { return Vector3d(std::cos(angle) * t1 + std::sin(angle) * t2); };
  auto impulse = [&](double angle) {
    const Vector3d direction = n - friction * along(angle);
    return Vector3d(-n.dot(b) / n.dot(w * direction) * direction);
  };
  auto slip = [&](double angle) { return Tangential(b + w * impulse(angle), n); };
  auto across = [&](double angle) { return n.cross(along(angle)).dot(slip(angle)); };
  constexpr int kSteps = 360;
  for (int k = 0; k < kSteps; ++k) {
    double lo = 2.0 * kPi * k / kSteps;
    double hi = 2.0 * kPi * (k + 1) / kSteps;
    if ((across(lo) > 0.0) == (across(hi) > 0.0)) continue;
    for (int halving = 0; halving < 60; ++halving) {
      const double mid = 0.5 * (lo + hi);
      ((across(mid) > 0.0) == (across(lo) > 0.0) ? lo : hi) = mid;
    }
    const double angle = 0.5 * (lo + hi);
    const bool pressed = Pressing(impulse(angle), n) > 0.0;
    const bool settled = std::abs(across(angle)) <= 1e-9 * slip(angle).norm();
    if (pressed && settled && along(angle).dot(slip(angle)) > 0.0) return impulse(angle);
  }
  return Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
}

// The impulse that obeys Coulomb's law at one contact of Delassus matrix w and free error b.
Vector3d OneContactImpulse(const Matrix3d& w,
                           const Vector3d& b,
                           const Vector3d& n,
                           double friction) {
  if (n.dot(b) >= 0.0) return Vector3d::Zero();
  if (friction == 0.0) return -n.dot(b) / n.dot(w * n) * n;
  const Vector3d stick = -w.ldlt().solve(b);
  if (InsideCone(stick, n, friction)) return stick;
  return SlidingImpulse(w, b, n, friction);
}

// Non-smooth Gauss-Seidel: each sweep solves every contact alone, the others' impulses held.
// True when a sweep changed no impulse by more than 1e-13 of the largest.
bool GaussSeidel(const Block& block, double friction, int sweeps, BlockVector* impulse) {
  const int m = static_cast<int>(block.normals.size());
  *impulse = BlockVector::Zero(3 * m);
  for (int sweep = 0; sweep < sweeps; ++sweep) {
    double change = 0.0;
    for (int c = 0; c < m; ++c) {
      const Matrix3d own = block.w.block<3, 3>(3 * c, 3 * c);
      const Vector3d lambda = impulse->segment<3>(3 * c);
      const Vector3d b =
          block.e.segment<3>(3 * c) + block.w.middleRows(3 * c, 3) * *impulse - own * lambda;
      const Vector3d next = OneContactImpulse(own, b, block.normals[c], friction);
      if (!next.allFinite()) return false;
      change = std::max(change, (next - lambda).norm());
      impulse->segment<3>(3 * c) = next;
    }
    if (change <= 1e-13 * impulse->cwiseAbs().maxCoeff()) return true;
  }
  return false;
}

// `contacts` points on as many random bodies, each against the ground or against a second body;
// W = J M^-1 J^T, drawn again until its condition number is below 1000. Random unit normals and
// errors pressing on average.
Block RandomBlock(int contacts, std::mt19937* rng) {
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<int> pick(0, contacts - 1);
  auto random_vector = [&] { return Vector3d(gauss(*rng), gauss(*rng), gauss(*rng)); };
  const int bodies = contacts;
  for (;;) {
    Eigen::MatrixXd mobility = Eigen::MatrixXd::Zero(6 * bodies, 6 * bodies);
    for (int k = 0; k < bodies; ++k) {
      const double mass = 0.5 + 1.5 * unit(*rng);
      const Vector3d inertia = 0.1 * mass * (Vector3d::Constant(0.2) + random_vector().cwiseAbs());
      mobility.block<6, 6>(6 * k, 6 * k) = BodyMobility(mass, inertia);
    }
    Eigen::MatrixXd j = Eigen::MatrixXd::Zero(3 * contacts, 6 * bodies);
    for (int c = 0; c < contacts; ++c) {
      const int on = pick(*rng);
      j.block<3, 6>(3 * c, 6 * on) += RowsOfPoint(0.3 * random_vector());
      if (unit(*rng) < 0.5) {
        const int against = (on + 1 + pick(*rng) % (bodies - 1)) % bodies;
        j.block<3, 6>(3 * c, 6 * against) -= RowsOfPoint(0.3 * random_vector());
      }
    }
    const Eigen::MatrixXd w = j * mobility * j.transpose();
    const Eigen::VectorXd eigenvalues =
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(w).eigenvalues();
    if (eigenvalues.minCoeff() < 1e-3 * eigenvalues.maxCoeff()) continue;
    Block block;
    block.w = w;
    block.e.resize(3 * contacts);
    for (int c = 0; c < contacts; ++c) {
      block.normals.push_back(random_vector().normalized());
      block.e.segment<3>(3 * c) = random_vector() - 0.5 * block.normals.back();
    }
    return block;
  }
}

std::string Describe(const Block& block, double friction, const BlockVector& impulse) {
  std::ostringstream out;
  out.precision(17);
  out << "friction " << friction << "\nW\n" << block.w << "\ne " << block.e.transpose() << "\n";
  for (const Vector3d& n : block.normals) out << "normal " << n.transpose() << "\n";
  out << "impulse " << impulse.transpose();
  return out.str();
}

TEST(CoulombBlock, OneFrictionlessContactPushesAlongItsNormalOnly) {
  const Block block = OneContact(Vector3d(0.3, -0.4, -0.8));
  const Vector3d& n = block.normals[0];
  BlockVector impulse;
  ASSERT_TRUE(Solve(block, 0.0, &impulse));
  const Vector3d expected = -n.dot(block.e) / n.dot(block.w * n) * n;
  EXPECT_NEAR((impulse - expected).norm(), 0.0, 1e-12);
  EXPECT_NEAR(n.dot(block.e + block.w * impulse), 0.0, 1e-12);
}

TEST(CoulombBlock, OneContactSticksWhenItsStickingImpulseIsInsideTheCone) {
  const Block block = OneContact(Vector3d(0.05, -0.03, -0.8));
  const Vector3d stick = -Matrix3d(block.w).ldlt().solve(Vector3d(block.e));
  ASSERT_TRUE(InsideCone(stick, block.normals[0], 0.5));
  BlockVector impulse;
  ASSERT_TRUE(Solve(block, 0.5, &impulse));
  EXPECT_NEAR((impulse - stick).norm(), 0.0, 1e-12);
  EXPECT_NEAR((block.e + block.w * impulse).norm(), 0.0, 1e-12);
}

TEST(CoulombBlock, OneContactSlidesAgainstItsSlipWhenItsStickingImpulseIsOutsideTheCone) {
  const Block block = OneContact(Vector3d(1.5, -0.7, -0.8));
  const Vector3d& n = block.normals[0];
  const Vector3d stick = -Matrix3d(block.w).ldlt().solve(Vector3d(block.e));
  ASSERT_FALSE(InsideCone(stick, n, 0.5));
  const Vector3d expected = SlidingImpulse(Matrix3d(block.w), Vector3d(block.e), n, 0.5);
  ASSERT_TRUE(expected.allFinite());
  BlockVector impulse;
  ASSERT_TRUE(Solve(block, 0.5, &impulse));
  EXPECT_NEAR((impulse - expected).norm(), 0.0, 1e-9 * expected.norm());
  EXPECT_NEAR(
      Tangential(impulse, n).norm(), 0.5 * Pressing(impulse, n), 1e-9 * Pressing(impulse, n));
  EXPECT_TRUE(ObeysCoulomb(block, 0.5, impulse));
}

// At the centre of mass W = I / mass: the contact slides along its free slip.
TEST(CoulombBlock, AContactAtTheCentreOfMassSlidesAlongItsFreeSlip) {
  const double mass = 2.0;
  Block block;
  block.w = Matrix3d::Identity() / mass;
  block.normals = {Vector3d(0.0, 0.6, 0.8)};
  const Vector3d& n = block.normals[0];
  block.e = Vector3d(1.0, -0.8, 0.0);  // Closing at 0.64 m/s, slipping at 1.28 m/s.
  const double pressing = -mass * n.dot(block.e);
  const Vector3d slip = Tangential(block.e, n);
  const Vector3d expected = pressing * (n - 0.5 * slip.normalized());
  BlockVector impulse;
  ASSERT_TRUE(Solve(block, 0.5, &impulse));
  EXPECT_NEAR((impulse - expected).norm(), 0.0, 1e-12);
}

TEST(CoulombBlock, OneOpeningContactGetsNoImpulse) {
  const Block block = OneContact(Vector3d(0.3, -0.4, 0.2));
  ASSERT_GT(block.normals[0].dot(block.e), 0.0);
  for (const double friction : {0.0, 0.5}) {
    BlockVector impulse;
    ASSERT_TRUE(Solve(block, friction, &impulse));
    EXPECT_EQ(impulse.norm(), 0.0);
  }
}

TEST(CoulombBlock, ContactsAllOpeningGetNoImpulse) {
  std::mt19937 rng(7);
  Block block = RandomBlock(5, &rng);
  for (int c = 0; c < 5; ++c) {
    const Vector3d& n = block.normals[c];
    block.e.segment<3>(3 * c) += (0.1 + std::abs(n.dot(block.e.segment<3>(3 * c)))) * n;
  }
  for (const double friction : {0.0, 0.5}) {
    BlockVector impulse;
    ASSERT_TRUE(Solve(block, friction, &impulse));
    EXPECT_EQ(impulse.norm(), 0.0);
  }
}

TEST(CoulombBlock, NoContactsGetNoImpulse) {
  const Block block{BlockMatrix(0, 0), BlockVector(0), {}};
  BlockVector impulse;
  EXPECT_TRUE(Solve(block, 0.5, &impulse));
  EXPECT_EQ(impulse.size(), 0);
}

// Problems of 2 to kBlockContactsMax contacts (30 of each size up to 8, 10 of each larger): the
// solver must settle on most, obey Coulomb's law wherever it does, and agree with Gauss-Seidel
// where the solution is unique (without friction).
void ExpectRandomBlocksSolved(double friction) {
  constexpr int kSmall = 8;  // Contacts.
  std::mt19937 rng(2024);
  std::array<int, 2> problems{};  // Of up to kSmall contacts, and of more.
  std::array<int, 2> solved{};
  int converged = 0;  // By Gauss-Seidel.
  int compared = 0;
  int agreed = 0;
  int missed = 0;  // Unsettled where Gauss-Seidel converged.
  for (int contacts = 2; contacts <= kBlockContactsMax; ++contacts) {
    const int size = contacts <= kSmall ? 0 : 1;
    for (int draw = 0; draw < (size == 0 ? 30 : 10); ++draw) {
      const Block block = RandomBlock(contacts, &rng);
      ++problems[size];
      BlockVector reference;
      const bool reference_converged = GaussSeidel(block, friction, 20000, &reference);
      if (reference_converged) {
        ++converged;
        EXPECT_TRUE(ObeysCoulomb(block, friction, reference)) << "in Gauss-Seidel's solution";
      } else {
        EXPECT_NE(friction, 0.0) << "Gauss-Seidel has not converged\n"
                                 << Describe(block, friction, reference);
      }
      BlockVector impulse;
      if (!Solve(block, friction, &impulse)) {
        missed += reference_converged;
        continue;
      }
      ++solved[size];
      EXPECT_TRUE(ObeysCoulomb(block, friction, impulse)) << Describe(block, friction, impulse);
      if (!reference_converged) continue;
      ++compared;
      const double scale = reference.cwiseAbs().maxCoeff() + block.e.cwiseAbs().maxCoeff();
      const bool same = (impulse - reference).cwiseAbs().maxCoeff() <= kRelative * scale;
      agreed += same;
      if (friction == 0.0) {
        EXPECT_TRUE(same) << Describe(block, friction, impulse) << "\nGauss-Seidel "
                          << reference.transpose();
      }
    }
  }
  std::printf(
      "friction %.1f: solved %d of %d of 2-%d contacts and %d of %d of more (Gauss-Seidel "
      "converged on %d, on %d the solver did not); agreed with Gauss-Seidel on %d of %d\n",
      friction,
      solved[0],
      problems[0],
      kSmall,
      solved[1],
      problems[1],
      converged,
      missed,
      agreed,
      compared);
  ::testing::Test::RecordProperty("solved_small", solved[0]);
  ::testing::Test::RecordProperty("solved_large", solved[1]);
  EXPECT_GE(solved[0], 0.9 * problems[0]);
  EXPECT_GE(solved[1], 0.8 * problems[1]);
}

TEST(CoulombBlock, RandomFrictionlessBlocksMatchGaussSeidel) { ExpectRandomBlocksSolved(0.0); }

TEST(CoulombBlock, RandomFrictionalBlocksObeyCoulomb) { ExpectRandomBlocksSolved(0.5); }

}  // namespace
}  // namespace marsupial::sim
