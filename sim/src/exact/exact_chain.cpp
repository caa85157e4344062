// ExactChain: the linear-time chain step (Baraff 1996, linear-time dynamics using Lagrange
// multipliers, specialised to a chain of rods joined by ball joints).
#include "marsupial/sim/exact_chain.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "marsupial/mission/input_error.hpp"

#include "chain_rows.hpp"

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
// Contact iterations stop after this many re-solves (or at kContactVelocityTolerance).
constexpr int kContactIterations = 30;
// A solve stopped by kContactIterations with a velocity change above this left an unsettled
// (possibly infeasible) set [m/s].
constexpr double kContactSettledVelocity = 1e-3;
// Gradient iterations before a block step with the elements' mobility built afresh, and the
// factor by which each block step must cut the velocity change for the mobility to be kept.
constexpr int kGradientBeforeBlock = 4;
constexpr double kBlockContraction = 0.1;
constexpr int kBlockBuilds = 2;  // At most, per solve: 6 re-solves for each element.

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
  q.coeffs() *= 1.0 / q.coeffs().norm();
}

void Require(bool ok, const std::string& field, double value, const std::string& rule) {
  if (!ok) {
    throw InputError("exact_chain", 0, field, std::to_string(value), rule);
  }
}

// atan2(s, c) / s for s > 0: a series where the angle is small (round-off accurate, far
// cheaper than atan2), else atan2.
double AngleOverSine(double s, double c) {
  if (c > 0.0 && s < 0.03 * c) {
    const double inv_c = 1.0 / c;
    const double x = s * inv_c;
    const double x2 = x * x;
    return inv_c *
           (1.0 + x2 * (-1.0 / 3.0 + x2 * (1.0 / 5.0 + x2 * (-1.0 / 7.0 + x2 * (1.0 / 9.0)))));
  }
  return std::atan2(s, c) / s;
}

// 3x3 blocks of the banded elimination, for one scalar sweep (T = double) or two sweeps side by
// side in one SIMD register each (T = Lane2).
using Lane2 = double __attribute__((vector_size(16)));

double Reciprocal(double x) { return 1.0 / x; }
Lane2 Reciprocal(const Lane2& x) { return 1.0 / x; }

template <class T>
struct Vec3T {
  T x, y, z;
};
template <class T>
struct Sym3T {
  T xx, xy, xz, yy, yz, zz;
};
template <class T>
struct Mat3T {  // Row-major.
  T xx, xy, xz, yx, yy, yz, zx, zy, zz;
};

// [o]x - b f^T.
template <class T>
Mat3T<T> SkewMinusScaledTranspose(const Vec3T<T>& o, const T& b, const Mat3T<T>& f) {
  return {-b * f.xx,
          -o.z - b * f.yx,
          o.y - b * f.zx,
          o.z - b * f.xy,
          -b * f.yy,
          -o.x - b * f.zy,
          -o.y - b * f.xz,
          o.x - b * f.yz,
          -b * f.zz};
}

// a s with s symmetric.
template <class T>
Mat3T<T> MulSym(const Mat3T<T>& a, const Sym3T<T>& s) {
  return {a.xx * s.xx + a.xy * s.xy + a.xz * s.xz,
          a.xx * s.xy + a.xy * s.yy + a.xz * s.yz,
          a.xx * s.xz + a.xy * s.yz + a.xz * s.zz,
          a.yx * s.xx + a.yy * s.xy + a.yz * s.xz,
          a.yx * s.xy + a.yy * s.yy + a.yz * s.yz,
          a.yx * s.xz + a.yy * s.yz + a.yz * s.zz,
          a.zx * s.xx + a.zy * s.xy + a.zz * s.xz,
          a.zx * s.xy + a.zy * s.yy + a.zz * s.yz,
          a.zx * s.xz + a.zy * s.yz + a.zz * s.zz};
}

// d - a g^T - c s, where a g^T is symmetric.
template <class T>
Sym3T<T> Pivot(
    const Sym3T<T>& d, const Mat3T<T>& a, const Mat3T<T>& g, const T& c, const Sym3T<T>& s) {
  return {d.xx - (a.xx * g.xx + a.xy * g.xy + a.xz * g.xz) - c * s.xx,
          d.xy - (a.xx * g.yx + a.xy * g.yy + a.xz * g.yz) - c * s.xy,
          d.xz - (a.xx * g.zx + a.xy * g.zy + a.xz * g.zz) - c * s.xz,
          d.yy - (a.yx * g.yx + a.yy * g.yy + a.yz * g.yz) - c * s.yy,
          d.yz - (a.yx * g.zx + a.yy * g.zy + a.yz * g.zz) - c * s.yz,
          d.zz - (a.zx * g.zx + a.zy * g.zy + a.zz * g.zz) - c * s.zz};
}

template <class T>
Sym3T<T> Inverse(const Sym3T<T>& d) {
  const T c_xx = d.yy * d.zz - d.yz * d.yz;
  const T c_xy = d.xz * d.yz - d.xy * d.zz;
  const T c_xz = d.xy * d.yz - d.xz * d.yy;
  const T inv = Reciprocal(T(d.xx * c_xx + d.xy * c_xy + d.xz * c_xz));
  return {c_xx * inv,
          c_xy * inv,
          c_xz * inv,
          (d.xx * d.zz - d.xz * d.xz) * inv,
          (d.xy * d.xz - d.xx * d.yz) * inv,
          (d.xx * d.yy - d.xy * d.xy) * inv};
}

template <class T>
Vec3T<T> Mul(const Mat3T<T>& a, const Vec3T<T>& v) {
  return {a.xx * v.x + a.xy * v.y + a.xz * v.z,
          a.yx * v.x + a.yy * v.y + a.yz * v.z,
          a.zx * v.x + a.zy * v.y + a.zz * v.z};
}
template <class T>
Vec3T<T> MulTransposed(const Mat3T<T>& a, const Vec3T<T>& v) {
  return {a.xx * v.x + a.yx * v.y + a.zx * v.z,
          a.xy * v.x + a.yy * v.y + a.zy * v.z,
          a.xz * v.x + a.yz * v.y + a.zz * v.z};
}
template <class T>
Vec3T<T> Mul(const Sym3T<T>& s, const Vec3T<T>& v) {
  return {s.xx * v.x + s.xy * v.y + s.xz * v.z,
          s.xy * v.x + s.yy * v.y + s.yz * v.z,
          s.xz * v.x + s.yz * v.y + s.zz * v.z};
}

// The state of a sweep of the block LDL^T elimination after a row: the row's factor towards
// the previous row, the inverse pivots of the row and of the one before, and their eliminated
// right-hand sides times the inverse pivots.
template <class T>
struct Sweep {
  Mat3T<T> f;
  Sym3T<T> dinv, dinv2;
  Vec3T<T> u, u2;
};

// Eliminates the row with diagonal d, left block y (less the fill of the row before last), two
// left b I and right-hand side r.
template <class T>
void Eliminate(const Sym3T<T>& d, const Mat3T<T>& y, const T& b, const Vec3T<T>& r, Sweep<T>* s) {
  const Mat3T<T> f = MulSym(y, s->dinv);
  const Sym3T<T> dinv = Inverse(Pivot(d, y, f, T(b * b), s->dinv2));
  const Vec3T<T> yu = Mul(y, s->u);
  const Vec3T<T> z = {r.x - yu.x - b * s->u2.x, r.y - yu.y - b * s->u2.y, r.z - yu.z - b * s->u2.z};
  s->f = f;
  s->dinv2 = s->dinv;
  s->dinv = dinv;
  s->u2 = s->u;
  s->u = Mul(dinv, z);
}

// The state of a forward substitution with a stored factor: the last row's eliminated right-hand
// side, and it and the one before times their inverse pivots.
template <class T>
struct Forward {
  Vec3T<T> z, u, u2;
};

template <class T>
void Substitute(
    const Sym3T<T>& dinv, const Mat3T<T>& f, const T& b, const Vec3T<T>& r, Forward<T>* s) {
  const Vec3T<T> fz = Mul(f, s->z);
  const Vec3T<T> z = {r.x - fz.x - b * s->u2.x, r.y - fz.y - b * s->u2.y, r.z - fz.z - b * s->u2.z};
  s->z = z;
  s->u2 = s->u;
  s->u = Mul(dinv, z);
}

// x = u - dinv (b x_far) - f^T x_near.
template <class T>
Vec3T<T> BackRow(const Vec3T<T>& u,
                 const Sym3T<T>& dinv,
                 const T& b,
                 const Vec3T<T>& far,
                 const Mat3T<T>& f,
                 const Vec3T<T>& near) {
  const Vec3T<T> bf = {b * far.x, b * far.y, b * far.z};
  const Vec3T<T> p = Mul(dinv, bf);
  const Vec3T<T> q = MulTransposed(f, near);
  return {u.x - p.x - q.x, u.y - p.y - q.y, u.z - p.z - q.z};
}

// The banded system and its factor, stored by pairs of rows k and 2N - k (k = 0..N, the last
// pair holding row N alone): each value of a pair as two adjacent doubles, row k first.
// Blocks left of the diagonal ("outer": towards the end the row's sweep starts from) are those
// of row k - 1 and k - 2 for the first row of a pair and of rows k + 1 and k + 2 for the second,
// except row N + 1, which keeps its own (rows N - 1, N and N + 1 are eliminated one at a time).
constexpr int kD = 0;   // Diagonal block, symmetric (xx, xy, xz, yy, yz, zz).
constexpr int kO = 12;  // Outer block next to the diagonal, [o]x (its transpose for k > N + 1).
constexpr int kBOuter = 18;  // Outer block two from the diagonal, b I.
constexpr int kBInner = 20;  // Inner block two from the diagonal, b I.
constexpr int kF = 22;       // Factor towards the outer neighbour, row-major.
constexpr int kDinv = 40;    // Inverse pivot, symmetric.
constexpr int kU = 52;       // Eliminated right-hand side times the inverse pivot.
constexpr int kPairStride = 58;

// Where pair p starts in the band.
std::ptrdiff_t PairOffset(int p) { return static_cast<std::ptrdiff_t>(p) * kPairStride; }

Lane2 Load2(const double* p) {
  Lane2 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
void Store2(double* p, const Lane2& v) { std::memcpy(p, &v, sizeof v); }

Sym3T<Lane2> LoadSym2(const double* p) {
  return {Load2(p), Load2(p + 2), Load2(p + 4), Load2(p + 6), Load2(p + 8), Load2(p + 10)};
}
Mat3T<Lane2> LoadMat2(const double* p) {
  return {Load2(p),
          Load2(p + 2),
          Load2(p + 4),
          Load2(p + 6),
          Load2(p + 8),
          Load2(p + 10),
          Load2(p + 12),
          Load2(p + 14),
          Load2(p + 16)};
}
Vec3T<Lane2> LoadVec2(const double* p) { return {Load2(p), Load2(p + 2), Load2(p + 4)}; }
void StoreSym2(double* p, const Sym3T<Lane2>& s) {
  Store2(p, s.xx);
  Store2(p + 2, s.xy);
  Store2(p + 4, s.xz);
  Store2(p + 6, s.yy);
  Store2(p + 8, s.yz);
  Store2(p + 10, s.zz);
}
void StoreMat2(double* p, const Mat3T<Lane2>& m) {
  Store2(p, m.xx);
  Store2(p + 2, m.xy);
  Store2(p + 4, m.xz);
  Store2(p + 6, m.yx);
  Store2(p + 8, m.yy);
  Store2(p + 10, m.yz);
  Store2(p + 12, m.zx);
  Store2(p + 14, m.zy);
  Store2(p + 16, m.zz);
}
void StoreVec2(double* p, const Vec3T<Lane2>& v) {
  Store2(p, v.x);
  Store2(p + 2, v.y);
  Store2(p + 4, v.z);
}

// One lane of a pair.
Sym3T<double> LoadSym1(const double* p, int lane) {
  return {p[lane], p[2 + lane], p[4 + lane], p[6 + lane], p[8 + lane], p[10 + lane]};
}
Mat3T<double> LoadMat1(const double* p, int lane) {
  return {p[lane],
          p[2 + lane],
          p[4 + lane],
          p[6 + lane],
          p[8 + lane],
          p[10 + lane],
          p[12 + lane],
          p[14 + lane],
          p[16 + lane]};
}
Vec3T<double> LoadVec1(const double* p, int lane) { return {p[lane], p[2 + lane], p[4 + lane]}; }
void StoreSym1(double* p, int lane, const Sym3T<double>& s) {
  p[lane] = s.xx;
  p[2 + lane] = s.xy;
  p[4 + lane] = s.xz;
  p[6 + lane] = s.yy;
  p[8 + lane] = s.yz;
  p[10 + lane] = s.zz;
}
void StoreMat1(double* p, int lane, const Mat3T<double>& m) {
  p[lane] = m.xx;
  p[2 + lane] = m.xy;
  p[4 + lane] = m.xz;
  p[6 + lane] = m.yx;
  p[8 + lane] = m.yy;
  p[10 + lane] = m.yz;
  p[12 + lane] = m.zx;
  p[14 + lane] = m.zy;
  p[16 + lane] = m.zz;
}
void StoreVec1(double* p, int lane, const Vec3T<double>& v) {
  p[lane] = v.x;
  p[2 + lane] = v.y;
  p[4 + lane] = v.z;
}

Vec3T<double> LoadVec(const Vector3d& a) { return {a.x(), a.y(), a.z()}; }
Vec3T<Lane2> LoadVec(const Vector3d& a, const Vector3d& b) {
  return {Lane2{a.x(), b.x()}, Lane2{a.y(), b.y()}, Lane2{a.z(), b.z()}};
}
Vector3d ToVector(const Vec3T<double>& v) { return {v.x, v.y, v.z}; }
Vector3d ToVector(const Vec3T<Lane2>& v, int lane) { return {v.x[lane], v.y[lane], v.z[lane]}; }

Forward<double> LaneOf(const Forward<Lane2>& s, int lane) {
  return {{s.z.x[lane], s.z.y[lane], s.z.z[lane]},
          {s.u.x[lane], s.u.y[lane], s.u.z[lane]},
          {s.u2.x[lane], s.u2.y[lane], s.u2.z[lane]}};
}

// The blocks left of the diagonal of row k of a chain's system ([o]x and b I; zero beyond the
// last row): elements' half axes s_i = l_i / 2 a_i, inverse masses, damping times step.
void LeftBlocks(int k,
                const std::vector<double>& l,
                const std::vector<Vector3d>& axis,
                const std::vector<double>& minv,
                double damping_step,
                Vector3d* o,
                double* b) {
  const int n = static_cast<int>(l.size());
  *o = Vector3d::Zero();
  *b = 0.0;
  if (k > 2 * n) return;
  if (k % 2 == 0) {
    const int j = k / 2;
    if (j == 0) return;
    *o = -0.5 * l[j - 1] * axis[j - 1];
    *b = minv[j - 1];
  } else {
    const int i = k / 2;
    *o = 0.5 * l[i] * axis[i];
    *b = i > 0 ? -damping_step : 0.0;
  }
}

// The impulse nearest to `impulse` that does not pull along `normal`, with its tangential part
// cut to the friction disc of its normal part.
Vector3d FrictionDisc(const Vector3d& impulse, const Vector3d& normal, double friction) {
  const double along = impulse.dot(normal);
  if (!(along > 0.0)) return Vector3d::Zero();
  Vector3d tangent = impulse - along * normal;
  const double limit = friction * along;
  const double norm = tangent.norm();
  if (norm > limit) tangent *= norm > 0.0 ? limit / norm : 0.0;
  return along * normal + tangent;
}

}  // namespace

// Block LDL^T of the banded system by two sweeps that meet in the middle, side by side: rows 0
// to N - 2 from end A and rows 2N down to N + 2 from end B (a chain read backwards is a chain:
// the same recursion with the blocks right of the diagonal), then rows N - 1, N and N + 1 with
// the fill of both. The forward substitution of rhs_ rides along.
void ExactChain::Factor(double h) {
  const int n = size();
  const int last = 2 * n;
  double* const base = band_.data();
  // The sweeps' state is the factor stored for the pairs before (zero before the first).
  static constexpr std::array<double, kPairStride> kNone{};
  auto before = [&](int p) -> const double* {
    return p >= 0 ? base + PairOffset(p) : kNone.data();
  };
  for (int p = 0; p + 1 < n; ++p) {
    double* row = base + PairOffset(p);
    const double* prev = before(p - 1);
    const double* prev2 = before(p - 2);
    const Lane2 b = Load2(row + kBOuter);
    const Mat3T<Lane2> y = SkewMinusScaledTranspose(LoadVec2(row + kO), b, LoadMat2(prev + kF));
    const Mat3T<Lane2> f = MulSym(y, LoadSym2(prev + kDinv));
    StoreMat2(row + kF, f);
    const Sym3T<Lane2> dinv =
        Inverse(Pivot(LoadSym2(row + kD), y, f, Lane2(b * b), LoadSym2(prev2 + kDinv)));
    StoreSym2(row + kDinv, dinv);
    const Vec3T<Lane2> yu = Mul(y, LoadVec2(prev + kU));
    const Vec3T<Lane2> u2 = LoadVec2(prev2 + kU);
    const Vec3T<Lane2> r = LoadVec(rhs_[p], rhs_[last - p]);
    const Vec3T<Lane2> z = {r.x - yu.x - b * u2.x, r.y - yu.y - b * u2.y, r.z - yu.z - b * u2.z};
    StoreVec2(row + kU, Mul(dinv, z));
  }
  auto state = [&](int p, int lane) -> Sweep<double> {
    const double* prev = before(p);
    const double* prev2 = before(p - 1);
    return {LoadMat1(prev + kF, lane),
            LoadSym1(prev + kDinv, lane),
            LoadSym1(prev2 + kDinv, lane),
            LoadVec1(prev + kU, lane),
            LoadVec1(prev2 + kU, lane)};
  };
  Sweep<double> from_a = state(n - 2, 0);
  const Sweep<double> from_b = state(n - 2, 1);
  // Rows N - 1 and N + 1 are the lanes of pair N - 1, row N the first lane of pair N.
  double* const near = base + PairOffset(n - 1);
  double* const mid = base + PairOffset(n);
  auto eliminate = [&](double* row,
                       int lane,
                       const Sym3T<double>& d,
                       const Mat3T<double>& y,
                       const Vec3T<double>& r) {
    Eliminate(d, y, row[kBOuter + lane], r, &from_a);
    StoreMat1(row + kF, lane, from_a.f);
    StoreSym1(row + kDinv, lane, from_a.dinv);
    StoreVec1(row + kU, lane, from_a.u);
  };
  auto left = [&](const double* row, int lane) {
    return SkewMinusScaledTranspose(LoadVec1(row + kO, lane), row[kBOuter + lane], from_a.f);
  };
  eliminate(near, 0, LoadSym1(near + kD, 0), left(near, 0), LoadVec(rhs_[n - 1]));
  // The fill of the sweep from end B into rows N and N + 1.
  Vector3d o2;
  double b2 = 0.0;  // Block (N + 2, N).
  double b3 = 0.0;  // Block (N + 3, N + 1).
  Vector3d o3;
  const double damping_step = h * params_.joint_damping;
  LeftBlocks(n + 2, l_, a_axis_, minv_, damping_step, &o2, &b2);
  LeftBlocks(n + 3, l_, a_axis_, minv_, damping_step, &o3, &b3);
  const Mat3T<double> y_b = SkewMinusScaledTranspose({-o2.x(), -o2.y(), -o2.z()}, b3, from_b.f);
  const Mat3T<double> f_b = MulSym(y_b, from_b.dinv);
  middle_ = {f_b.xx, f_b.xy, f_b.xz, f_b.yx, f_b.yy, f_b.yz, f_b.zx, f_b.zy, f_b.zz, b2, b3};
  // Row N.
  const Mat3T<double> none = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  const Sym3T<double> d0 = Pivot(LoadSym1(mid + kD, 0), none, none, b2 * b2, from_b.dinv);
  eliminate(mid, 0, d0, left(mid, 0), LoadVec(Vector3d(rhs_[n] - b2 * ToVector(from_b.u))));
  // Row N + 1, whose left block gains the fill from end B too.
  const Sym3T<double> d1 = Pivot(LoadSym1(near + kD, 1), y_b, f_b, b3 * b3, from_b.dinv2);
  const Vector3d r1 = rhs_[n + 1] - ToVector(Mul(y_b, from_b.u)) - b3 * ToVector(from_b.u2);
  Mat3T<double> y1 = left(near, 1);
  y1 = {y1.xx - b2 * f_b.xx,
        y1.xy - b2 * f_b.xy,
        y1.xz - b2 * f_b.xz,
        y1.yx - b2 * f_b.yx,
        y1.yy - b2 * f_b.yy,
        y1.yz - b2 * f_b.yz,
        y1.zx - b2 * f_b.zx,
        y1.zy - b2 * f_b.zy,
        y1.zz - b2 * f_b.zz};
  eliminate(near, 1, d1, y1, LoadVec(r1));
}

// Forward substitution of rhs_ with the factor of Factor, in the same order.
void ExactChain::Solve() {
  const int n = size();
  const int last = 2 * n;
  double* const base = band_.data();
  const Lane2 zero = {0.0, 0.0};
  Forward<Lane2> pair = {{zero, zero, zero}, {zero, zero, zero}, {zero, zero, zero}};
  for (int p = 0; p + 1 < n; ++p) {
    double* row = base + PairOffset(p);
    Substitute(LoadSym2(row + kDinv),
               LoadMat2(row + kF),
               Load2(row + kBOuter),
               LoadVec(rhs_[p], rhs_[last - p]),
               &pair);
    StoreVec2(row + kU, pair.u);
  }
  Forward<double> from_a = LaneOf(pair, 0);
  const Forward<double> from_b = LaneOf(pair, 1);
  double* const near = base + PairOffset(n - 1);
  double* const mid = base + PairOffset(n);
  auto substitute = [&](double* row, int lane, const Vector3d& r) {
    Substitute(LoadSym1(row + kDinv, lane),
               LoadMat1(row + kF, lane),
               row[kBOuter + lane],
               LoadVec(r),
               &from_a);
    StoreVec1(row + kU, lane, from_a.u);
  };
  substitute(near, 0, rhs_[n - 1]);
  const double b2 = middle_[9];
  const double b3 = middle_[10];
  const Mat3T<double> f_b = {middle_[0],
                             middle_[1],
                             middle_[2],
                             middle_[3],
                             middle_[4],
                             middle_[5],
                             middle_[6],
                             middle_[7],
                             middle_[8]};
  substitute(mid, 0, rhs_[n] - b2 * ToVector(from_b.u));
  substitute(near, 1, rhs_[n + 1] - ToVector(Mul(f_b, from_b.z)) - b3 * ToVector(from_b.u2));
}

// Back substitution into sol_: rows N + 1, N and N - 1, then outwards to both ends side by side.
void ExactChain::BackSubstitute() {
  const int n = size();
  const int last = 2 * n;
  const double* const base = band_.data();
  const double* const near = base + PairOffset(n - 1);
  const double* const mid = base + PairOffset(n);
  const Vec3T<double> x1 = LoadVec1(near + kU, 1);
  const Vec3T<double> q = MulTransposed(LoadMat1(near + kF, 1), x1);
  const Vec3T<double> u0 = LoadVec1(mid + kU, 0);
  const Vec3T<double> x0 = {u0.x - q.x, u0.y - q.y, u0.z - q.z};
  const Vec3T<double> xa = BackRow(LoadVec1(near + kU, 0),
                                   LoadSym1(near + kDinv, 0),
                                   near[kBInner],
                                   x1,
                                   LoadMat1(mid + kF, 0),
                                   x0);
  sol_[n + 1] = ToVector(x1);
  sol_[n] = ToVector(x0);
  sol_[n - 1] = ToVector(xa);
  Vec3T<Lane2> x_near = {Lane2{xa.x, x1.x}, Lane2{xa.y, x1.y}, Lane2{xa.z, x1.z}};
  Vec3T<Lane2> x_far = {Lane2{x0.x, x0.x}, Lane2{x0.y, x0.y}, Lane2{x0.z, x0.z}};
  for (int p = n - 2; p >= 0; --p) {
    const double* row = base + PairOffset(p);
    const double* inner = base + PairOffset(p + 1);
    // The second lane's factor towards row N + 1 is the middle's.
    const Mat3T<Lane2> f = p == n - 2 ? Mat3T<Lane2>{Lane2{inner[kF], middle_[0]},
                                                     Lane2{inner[kF + 2], middle_[1]},
                                                     Lane2{inner[kF + 4], middle_[2]},
                                                     Lane2{inner[kF + 6], middle_[3]},
                                                     Lane2{inner[kF + 8], middle_[4]},
                                                     Lane2{inner[kF + 10], middle_[5]},
                                                     Lane2{inner[kF + 12], middle_[6]},
                                                     Lane2{inner[kF + 14], middle_[7]},
                                                     Lane2{inner[kF + 16], middle_[8]}}
                                      : LoadMat2(inner + kF);
    const Vec3T<Lane2> x =
        BackRow(LoadVec2(row + kU), LoadSym2(row + kDinv), Load2(row + kBInner), x_far, f, x_near);
    x_far = x_near;
    x_near = x;
    sol_[p] = ToVector(x, 0);
    sol_[last - p] = ToVector(x, 1);
  }
}

void ExactChain::WarmStart(const std::vector<ChainContact>& contacts) {
  // A contact starts from the force of the last Step's contact of the same element and kind
  // (ground or voxel) with its normal within kSameContactDirection, the nearest along the axis;
  // others from zero. Both lists run by element from end B (as FindChainContacts gives them); a
  // contact out of that order starts from zero.
  contact_force_.assign(contacts.size(), Vector3d::Zero());
  std::size_t k = 0;
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    const int e = contacts[c].element_from_b;
    while (k < last_contacts_.size() && last_contacts_[k].element_from_b < e) ++k;
    double nearest = std::numeric_limits<double>::infinity();  // Along the axis [m].
    for (std::size_t j = k; j < last_contacts_.size() && last_contacts_[j].element_from_b == e;
         ++j) {
      const double along = std::abs(last_contacts_[j].s - contacts[c].s);
      const bool same = (contacts[c].ground || last_contacts_settled_) &&
                        last_contacts_[j].ground == contacts[c].ground &&
                        last_contacts_[j].n_W.dot(contacts[c].n_W) >= kSameContactDirection;
      if (same && along < nearest) {
        nearest = along;
        contact_force_[c] = last_contact_force_[j];
      }
    }
  }
  contacts_ = contacts;
  contact_gap_.resize(contacts_.size());
  for (std::size_t c = 0; c < contacts_.size(); ++c) contact_gap_[c] = contacts_[c].distance;
}

void ExactChain::PrepareContacts(double h) {
  // Per contact, constant over the step's iterations: the arm from the element's centre, the
  // free mobility of the element at the point times its number of contacts (a bound on the
  // chain's mobility over all its contacts: joints only lower it) and the normal velocity aimed
  // at. The warm start's impulses go on the right-hand side before the factorisation.
  const int n = size();
  contacts_per_element_.assign(n, 0);
  live_contacts_ = 0;
  for (const ChainContact& contact : contacts_) {
    const int i = n - 1 - contact.element_from_b;
    if (i >= 0 && i < n) {
      ++contacts_per_element_[i];
      ++live_contacts_;
    }
  }
  if (live_contacts_ == 0) {
    element_impulse_.assign(n, Vector3d::Zero());
    return;
  }
  contact_impulse_.resize(contacts_.size());
  contact_arm_.resize(contacts_.size());
  contact_mobility_.resize(contacts_.size());
  contact_target_.resize(contacts_.size());
  for (std::size_t c = 0; c < contacts_.size(); ++c) {
    contact_impulse_[c] = h * contact_force_[c];
    const int i = n - 1 - contacts_[c].element_from_b;
    if (i < 0 || i >= n) continue;
    const Vector3d arm = std::clamp(contacts_[c].s, -0.5 * l_[i], 0.5 * l_[i]) * a_axis_[i];
    const double inertia = inertia_t_[i] + h * 2.0 * params_.joint_damping;
    contact_arm_[c] = arm;
    contact_mobility_[c] = (minv_[i] + arm.squaredNorm() / inertia) * contacts_per_element_[i];
    const double gap = contact_gap_[c];
    contact_target_[c] = gap >= 0.0 ? -gap / h : -0.2 * gap / h;
  }
  rhs_base_ = rhs_;
  AddContactImpulses();
}

void ExactChain::AddImpulse(int i, const Vector3d& arm, const Vector3d& impulse) {
  const Vector3d dv = minv_[i] * impulse;
  rhs_[ImpulseRow(i)] += dv;
  rhs_[ImpulseRow(i + 1)] -= dv;
  rhs_[SpinRow(i)] += arm.cross(impulse);
}

void ExactChain::AddContactImpulses() {
  const int n = size();
  element_impulse_.assign(n, Vector3d::Zero());
  for (std::size_t c = 0; c < contacts_.size(); ++c) {
    const int i = n - 1 - contacts_[c].element_from_b;
    if (i < 0 || i >= n) continue;
    element_impulse_[i] += contact_impulse_[c];
    AddImpulse(i, contact_arm_[c], contact_impulse_[c]);
  }
}

Vector3d ExactChain::ContactVelocity(std::size_t c, int i) const {
  const Vector3d v_center =
      free_v_[i] + minv_[i] * (sol_[ImpulseRow(i)] - sol_[ImpulseRow(i + 1)] + element_impulse_[i]);
  return v_center + sol_[SpinRow(i)].cross(contact_arm_[c]);
}

void ExactChain::MomentumStep(double friction, bool restart, double* theta) {
  // Nesterov's momentum on the gradient step contact_next_ from contact_previous_.
  if (restart) *theta = 1.0;
  const double theta_next = 0.5 * (1.0 + std::sqrt(1.0 + 4.0 * *theta * *theta));
  const double momentum = (*theta - 1.0) / theta_next;
  *theta = theta_next;
  for (std::size_t c = 0; c < contacts_.size(); ++c) {
    const Vector3d& next = contact_next_[c];
    contact_impulse_[c] =
        FrictionDisc(next + momentum * (next - contact_previous_[c]), contacts_[c].n_W, friction);
    contact_previous_[c] = next;
  }
}

void ExactChain::SolveContacts(double h, double friction) {
  // Accelerated projected gradient iterations on the contact impulses (Nesterov's momentum,
  // restarted whenever the step turns against the last one), each followed by an exact re-solve
  // of the chain with the same factorisation: the joints hold exactly whatever the contacts do.
  // The step on each impulse is one over its mobility bound, which bounds the contacts' coupled
  // mobility too. A few pressed voxel contacts are solved together instead (BlockStep: an
  // active-set Newton solve of Coulomb's law through their elements' mobility), at once when
  // the mobility kept from earlier Steps covers their elements, else after kGradientBeforeBlock
  // iterations; the mobility is built afresh when a block step fails to cut the velocity change
  // by kBlockContraction. They stop once no contact's velocity would change by more than
  // kContactVelocityTolerance, keeping the impulses the chain was solved with.
  active_contacts_ = 0;
  if (live_contacts_ == 0) return;
  const int n = size();
  contact_next_.resize(contacts_.size());
  contact_previous_ = contact_impulse_;
  bool block_allowed = live_contacts_ == static_cast<int>(contacts_.size());
  int block_builds = 0;  // Mobility built during this solve.
  block_w_contacts_.clear();
  double block_change = -1.0;  // Change before the last block step; negative: none.
  double theta = 1.0;          // Momentum sequence.
  for (int iteration = 0; iteration < kContactIterations; ++iteration) {
    double change = 0.0;   // Largest velocity change the update would make [m/s].
    double turning = 0.0;  // Gradient along the last step: positive when it overshot.
    for (std::size_t c = 0; c < contacts_.size(); ++c) {
      const int i = n - 1 - contacts_[c].element_from_b;
      contact_next_[c] = contact_impulse_[c];
      if (i < 0 || i >= n) continue;
      const double mobility = contact_mobility_[c];
      const Vector3d& normal = contacts_[c].n_W;
      const Vector3d error = ContactVelocity(c, i) - contact_target_[c] * normal;  // [m/s]
      const Vector3d& impulse = contact_impulse_[c];
      contact_next_[c] = FrictionDisc(impulse - error / mobility, normal, friction);
      change = std::max(change, (contact_next_[c] - impulse).norm() * mobility);
      turning +=
          (impulse - contact_next_[c]).dot(contact_next_[c] - contact_previous_[c]) / mobility;
    }
    if (change <= kContactVelocityTolerance) break;
    if (iteration + 1 == kContactIterations && change > kContactSettledVelocity) {
      contacts_settled_ = false;
    }
    if (block_change >= 0.0 && change > kBlockContraction * block_change) {
      // W no longer predicts the chain (or the block missed a contact): built afresh next.
      block_h_ = 0.0;
    }
    block_change = -1.0;
    if (block_allowed && (iteration >= kGradientBeforeBlock || block_h_ == h)) {
      bool reuse = false;
      const bool fits = SelectBlock(h, &reuse);
      if (fits && (reuse || (iteration >= kGradientBeforeBlock && block_builds < kBlockBuilds))) {
        if (!reuse) ++block_builds;
        if (BlockStep(h, friction, reuse)) {
          block_change = change;
          theta = 1.0;
          contact_previous_ = contact_impulse_;
        } else {
          block_allowed = false;
        }
      }
    }
    if (block_change < 0.0) MomentumStep(friction, turning > 0.0, &theta);
    rhs_ = rhs_base_;
    AddContactImpulses();
    Solve();
    BackSubstitute();
    ++contact_solves_;
  }
  // Gaps left for the next solve of this Step, and the forces the next one starts from.
  for (std::size_t c = 0; c < contacts_.size(); ++c) {
    contact_force_[c] = contact_impulse_[c] / h;
    const int i = n - 1 - contacts_[c].element_from_b;
    if (i < 0 || i >= n) continue;
    contact_gap_[c] += h * contacts_[c].n_W.dot(ContactVelocity(c, i));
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
  for (const double l : rest_lengths_from_b) {
    Require(finite(l) && l > 0, "rest_lengths_from_b", l, "must be > 0");
  }
  Require(min_element_ratio > 0 && min_element_ratio < 1,
          "min_element_ratio",
          min_element_ratio,
          "must be in (0, 1)");
  Require(finite(max_element_ratio) && max_element_ratio >= 1 + min_element_ratio,
          "max_element_ratio",
          max_element_ratio,
          "must be >= 1 + min_element_ratio");
  Require(erp > 0 && erp <= 1, "erp", erp, "must be in (0, 1]");
  Require(finite(projection_tolerance) && projection_tolerance >= 0,
          "projection_tolerance",
          projection_tolerance,
          "must be >= 0");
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
  stable_step_ = ComputeStableStep();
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

double ExactChain::ComputeStableStep() const {
  // An element turning by theta against tension T feels the explicit geometric torque K theta,
  // K = T l, on its transverse inertia I, with the joint damping C (implicit) on its relative
  // rotation. Symplectic Euler with implicit damping is stable while h^2 K < 4 I + 2 h C, i.e.
  // h < (C + sqrt(C^2 + 4 K I)) / K; without damping that is 2 sqrt(I / K), the zig-zag limit
  // h < l sqrt(rho / (3 T)) of a rod chain (omega^2 = 12 T / (m l)).
  double max_force2 = 0.0;
  double total_mass = 0.0;
  for (const Vector3d& f : force_) {
    max_force2 = std::max(max_force2, f.squaredNorm());
  }
  for (double m : m_) {
    total_mass += m;
  }
  const double fallback = std::max(total_mass * params_.gravity.norm(), 1e-6);
  const double c = size() > 1 ? params_.joint_damping : 0.0;
  // An element's limit is not below L exactly when L K <= C or C^2 + 4 K I >= (L K - C)^2: only
  // the elements that lower the running minimum take the square root (the highest tension is
  // usually at end B, so from there).
  const double bound = params_.max_step_s / params_.step_safety;
  double limit = std::numeric_limits<double>::infinity();
  double t2_after = force_[size()].squaredNorm();
  for (int i = size() - 1; i >= 0; --i) {
    const double t2_before = force_[i].squaredNorm();
    const double t = max_force2 > 0.0 ? std::sqrt(std::max(t2_before, t2_after)) : fallback;
    t2_after = t2_before;
    const double k = std::max(t, 1e-9) * l_[i];
    const double excess = std::min(limit, bound) * k - c;
    const double disc = c * c + 4.0 * k * inertia_t_[i];
    if (excess <= 0.0 || disc >= excess * excess) continue;
    limit = std::min(limit, (c + std::sqrt(disc)) / k);
  }
  if (!(limit < bound)) return params_.max_step_s;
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
  if (gaps_current_) {
    // Only the anchors moved since the last step.
    const int n = size();
    gap_[0] = c_[0] - 0.5 * l_[0] * a_axis_[0] - end_a_.p;
    gap_[n] = end_b_.p - (c_[n - 1] + 0.5 * l_[n - 1] * a_axis_[n - 1]);
    gap_max_ =
        std::max({gap_max_, gap_[0].lpNorm<Eigen::Infinity>(), gap_[n].lpNorm<Eigen::Infinity>()});
  }
  ChainStepResult result;
  const double limit = StableStep();
  result.substeps = std::max(1, static_cast<int>(std::ceil(dt / limit - 1e-9)));
  result.step_s = dt / result.substeps;
  Vector3d impulse_a = Vector3d::Zero();
  Vector3d impulse_b = Vector3d::Zero();
  WarmStart(contacts);
  contact_solves_ = 0;
  contacts_settled_ = true;
  for (int s = 0; s < result.substeps; ++s) {
    SubStep(result.step_s, payout_rate, friction);
    impulse_a -= result.step_s * force_.front();
    impulse_b += result.step_s * force_.back();
  }
  last_contacts_.swap(contacts_);
  last_contacts_settled_ = contacts_settled_;
  last_contact_force_.swap(contact_force_);
  result.contacts = active_contacts_;
  result.contact_solves = contact_solves_;
  result.f_W_a = impulse_a / dt;
  result.f_W_b = impulse_b / dt;
  if (!gaps_current_) ComputeGaps();
  double max_gap2 = 0.0;
  double sum_gap2 = 0.0;  // Not finite when a gap is not.
  for (int j = 0; j <= size(); ++j) {
    const double gap2 = gap_[j].squaredNorm();
    max_gap2 = std::max(max_gap2, gap2);
    sum_gap2 += gap2;
  }
  result.max_gap = std::sqrt(max_gap2);
  const bool finite = impulse_a.allFinite() && impulse_b.allFinite() && std::isfinite(sum_gap2);
  if (!finite || result.max_gap > 0.05 * params_.element_length) {
    result.status = ChainStepStatus::kDiverged;
  }
  return result;
}

double ExactChain::ComputeGaps() {
  const int n = size();
  gap_.resize(n + 1);
  a_axis_.resize(n);
  for (int i = 0; i < n; ++i) {
    a_axis_[i] = AxisOf(q_[i]);
  }
  gap_max_ = 0.0;
  for (int j = 0; j <= n; ++j) {
    const Vector3d p_after = j < n ? Vector3d(c_[j] - 0.5 * l_[j] * a_axis_[j]) : end_b_.p;
    const Vector3d p_before =
        j > 0 ? Vector3d(c_[j - 1] + 0.5 * l_[j - 1] * a_axis_[j - 1]) : end_a_.p;
    gap_[j] = p_after - p_before;
    gap_max_ = std::max(gap_max_, gap_[j].lpNorm<Eigen::Infinity>());
  }
  gaps_current_ = true;
  return gap_max_;
}

void ExactChain::BuildSystem(double h, double payout_rate) {
  // Unknowns in order P_0, w_0, P_1, w_1, ..., w_{n-1}, P_n: joint impulses P_j (on the element
  // after the joint) and new angular velocities w_i; joint rows are the negated velocity
  // constraints, so the matrix is symmetric and block-pentadiagonal. Row P_j, column w_{j-1}:
  // -[r+]x with r+ = l/2 a; row w_i, column P_i: -[r-]x with r- = -l/2 a; rows P_j and P_{j-1}:
  // the inverse mass of the element between them; rows w_i and w_{i-1}: the joint damping.
  const int n = size();
  const int last = 2 * n;
  const double c = params_.joint_damping;
  const double k = params_.joint_stiffness;
  const double damping_step = h * c;
  band_.resize(static_cast<std::size_t>(n + 1) * kPairStride);
  rhs_.resize(last + 1);
  sol_.resize(last + 1);
  minv_.resize(n);
  free_v_.resize(n);
  for (int i = 0; i < n; ++i) {
    minv_[i] = 1.0 / (m_[i] + h * params_.drag * l_[i]);
    free_v_[i] = minv_[i] * m_[i] * (v_[i] + h * params_.gravity);
  }
  double* const base = band_.data();
  // Row r's place in its pair, and whether it keeps its left blocks as the outer ones (the first
  // lane and row N + 1) or its right blocks (the second lane from row N + 2 on).
  auto place = [&](int r, int* lane, bool* left) {
    *lane = r > n ? 1 : 0;
    *left = r <= n + 1;
    return base + PairOffset(std::min(r, last - r));
  };
  const bool projected = params_.stabilisation == JointStabilisation::kProjection;
  // Projection closes inner gaps; the end gaps (anchors moved by their bodies) and, under
  // kBaumgarte, all gaps are removed through the velocity.
  const double erp_per_step = (projected ? 1.0 : params_.erp) / h;
  const Vector3d rheonomic = 0.5 * payout_rate * a_axis_[0];
  Vector3d s_before = Vector3d::Zero();  // Half axis of the element before the joint [m].
  Vector3d tau_before = Vector3d::Zero();
  for (int j = 0; j <= n; ++j) {
    // Row P_j.
    {
      const double minv_before = j > 0 ? minv_[j - 1] : 0.0;
      const double minv_after = j < n ? minv_[j] : 0.0;
      const double diag = -(minv_before + minv_after);
      const Vector3d s_after = j < n ? Vector3d(0.5 * l_[j] * a_axis_[j]) : Vector3d::Zero();
      int lane = 0;
      bool left = true;
      double* row = place(2 * j, &lane, &left);
      row[kD + lane] = diag;
      row[kD + 2 + lane] = 0.0;
      row[kD + 4 + lane] = 0.0;
      row[kD + 6 + lane] = diag;
      row[kD + 8 + lane] = 0.0;
      row[kD + 10 + lane] = diag;
      const Vector3d& o = left ? s_before : s_after;
      row[kO + lane] = -o.x();
      row[kO + 2 + lane] = -o.y();
      row[kO + 4 + lane] = -o.z();
      row[kBOuter + lane] = left ? minv_before : minv_after;
      row[kBInner + lane] = left ? minv_after : minv_before;
      for (const Matrix3d* mobility :
           {j == 0 ? &end_a_.mobility : nullptr, j == n ? &end_b_.mobility : nullptr}) {
        if (mobility == nullptr) continue;
        const Matrix3d& e = *mobility;
        row[kD + lane] -= e(0, 0);
        row[kD + 2 + lane] -= 0.5 * (e(0, 1) + e(1, 0));
        row[kD + 4 + lane] -= 0.5 * (e(0, 2) + e(2, 0));
        row[kD + 6 + lane] -= e(1, 1);
        row[kD + 8 + lane] -= 0.5 * (e(1, 2) + e(2, 1));
        row[kD + 10 + lane] -= e(2, 2);
      }
      const Vector3d v_after = j < n ? free_v_[j] : Vector3d(end_b_.v + h * end_b_.a);
      const Vector3d v_before = j > 0 ? free_v_[j - 1] : Vector3d(end_a_.v + h * end_a_.a);
      rhs_[ImpulseRow(j)] = v_after - v_before + erp_per_step * gap_[j];
      if (j <= 1) rhs_[ImpulseRow(j)] -= rheonomic;  // Element 0 grows about its centre.
      s_before = s_after;
    }
    if (j == n) break;
    // Row w_j, with the joint springs about straight (explicit): tau at joint j + 1 turns
    // element j towards element j + 1 and element j + 1 back.
    const int i = j;
    const Vector3d& a = a_axis_[i];
    Vector3d tau_after = Vector3d::Zero();
    if (k > 0.0 && i + 1 < n) {
      const Vector3d normal = a.cross(a_axis_[i + 1]);
      const double s = normal.norm();
      if (s > 1e-300) tau_after = (k * AngleOverSine(s, a.dot(a_axis_[i + 1]))) * normal;
    }
    const double axial = inertia_a_[i] - inertia_t_[i];
    const double alpha = inertia_t_[i] + h * ((i > 0 ? c : 0.0) + (i < n - 1 ? c : 0.0));
    const double beta = axial + (i == 0 ? h * params_.end_a_twist_damping : 0.0);
    int lane = 0;
    bool left = true;
    double* row = place(2 * i + 1, &lane, &left);
    const Vector3d ba = beta * a;
    row[kD + lane] = alpha + ba.x() * a.x();
    row[kD + 2 + lane] = ba.x() * a.y();
    row[kD + 4 + lane] = ba.x() * a.z();
    row[kD + 6 + lane] = alpha + ba.y() * a.y();
    row[kD + 8 + lane] = ba.y() * a.z();
    row[kD + 10 + lane] = alpha + ba.z() * a.z();
    // s_before now holds this element's half axis.
    row[kO + lane] = s_before.x();
    row[kO + 2 + lane] = s_before.y();
    row[kO + 4 + lane] = s_before.z();
    const double b_left = i > 0 ? -damping_step : 0.0;
    const double b_right = i + 1 < n ? -damping_step : 0.0;
    row[kBOuter + lane] = left ? b_left : b_right;
    row[kBInner + lane] = left ? b_right : b_left;
    rhs_[SpinRow(i)] =
        inertia_t_[i] * w_[i] + (axial * a.dot(w_[i])) * a + h * (tau_after - tau_before);
    tau_before = tau_after;
  }
}

void ExactChain::SubStep(double h, double payout_rate, double friction) {
  const int n = size();
  if (!gaps_current_) ComputeGaps();
  BuildSystem(h, payout_rate);
  PrepareContacts(h);
  Factor(h);
  BackSubstitute();
  SolveContacts(h, friction);

  // New velocities, then positions, axes and joint gaps.
  end_a_.v += h * end_a_.a - end_a_.mobility * sol_[0];
  end_b_.v += h * end_b_.a + end_b_.mobility * sol_[ImpulseRow(n)];
  end_a_.p += h * end_a_.v;
  end_b_.p += h * end_b_.v;
  double gap_max = 0.0;
  Vector3d p_before = end_a_.p;
  for (int i = 0; i < n; ++i) {
    v_[i] = free_v_[i] +
            minv_[i] * (sol_[ImpulseRow(i)] - sol_[ImpulseRow(i + 1)] + element_impulse_[i]);
    w_[i] = sol_[SpinRow(i)];
    c_[i] += h * v_[i];
    Rotate(h * w_[i], q_[i]);
    a_axis_[i] = AxisOf(q_[i]);
    const Vector3d half = 0.5 * l_[i] * a_axis_[i];
    gap_[i] = Vector3d(c_[i] - half) - p_before;
    gap_max = std::max(gap_max, gap_[i].lpNorm<Eigen::Infinity>());
    p_before = c_[i] + half;
  }
  gap_[n] = end_b_.p - p_before;
  gap_max_ = std::max(gap_max, gap_[n].lpNorm<Eigen::Infinity>());
  gaps_current_ = true;
  const double inv_h = 1.0 / h;
  for (int j = 0; j <= n; ++j) {
    force_[j] = inv_h * sol_[ImpulseRow(j)];
  }

  // Pay out or reel in at end A.
  if (payout_rate != 0.0) {
    const double min_length = params_.min_element_ratio * NominalLength(n - 1);
    const double new_length = std::max(l_[0] + h * payout_rate, n == 1 ? min_length : 1e-3);
    m_[0] = std::max(m_[0] + params_.linear_density * (new_length - l_[0]), 1e-9);
    l_[0] = new_length;
    UpdateInertia(0);
    SplitOrMerge();
    gaps_current_ = false;
  }
  if (params_.stabilisation == JointStabilisation::kProjection) {
    if (!gaps_current_) ComputeGaps();
    if (gap_max_ > params_.projection_tolerance) Project();
  }
  stable_step_ = ComputeStableStep();
}

double ExactChain::NominalLength(int from_b) const {
  const auto& rest = params_.rest_lengths_from_b;
  return from_b >= 0 && from_b < static_cast<int>(rest.size()) ? rest[from_b]
                                                               : params_.element_length;
}

bool ExactChain::SplitOrMerge() {
  // Element 0 starts the tether element (size() - 1)-th from end B; the others are whole ones.
  const int from_b = size() - 1;
  const double el = NominalLength(from_b);
  if (l_[0] - el > (params_.max_element_ratio - 1.0) * NominalLength(from_b + 1)) {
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
  const double min_length = params_.min_element_ratio * el;
  if (size() > 1 && l_[0] < min_length && (in_line || l_[0] < kMergeFraction * min_length)) {
    // Merge the short element into its neighbour, keeping mass, rest length, momentum and
    // angular momentum: one straight element of both lengths from the neighbour's far joint
    // towards the end, which the projection then closes onto the anchor.
    const Vector3d a0 = AxisOf(q_[0]);
    const Vector3d a1 = AxisOf(q_[1]);
    const Vector3d p_first = c_[0] - 0.5 * l_[0] * a0;
    const Vector3d p_last = c_[1] + 0.5 * l_[1] * a1;
    const Vector3d a = (p_last - p_first).normalized();
    const double len = l_[0] + l_[1];
    const double mass = m_[0] + m_[1];
    const Vector3d center = p_last - 0.5 * len * a;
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
    gaps_current_ = false;
    return true;
  }
  return false;
}

void ExactChain::Project() {
  // Mass-weighted projection onto the joint constraints: (J M^-1 J^T) mu = -gap, a block-
  // tridiagonal system. Chord iterations reuse its factor while they converge fast (gaps after
  // a step are O(h^2)); once one gains less than a factor of ten (a chain whipping onto the
  // ground), the system is factored anew at the current axes each iteration: Newton's method.
  const int n = size();
  const int joints = n + 1;
  proj_dinv_.resize(joints);
  proj_lower_.resize(joints);
  proj_sol_.resize(joints);
  if (!gaps_current_) ComputeGaps();
  if (gap_max_ < kGapTolerance) return;
  auto rotational = [&](int i) -> Matrix3d {
    const double s = l_[i] * l_[i] / (4.0 * inertia_t_[i]);
    return s * (Matrix3d::Identity() - a_axis_[i] * a_axis_[i].transpose());
  };
  auto factor = [&]() {
    for (int j = 0; j < joints; ++j) {
      Matrix3d d = Matrix3d::Zero();
      if (j > 0) d += rotational(j - 1) + Matrix3d::Identity() / m_[j - 1];
      if (j < n) d += rotational(j) + Matrix3d::Identity() / m_[j];
      d.diagonal().array() *= 1.0 + 1e-12;
      if (j > 0) {
        const Matrix3d off = rotational(j - 1) - Matrix3d::Identity() / m_[j - 1];
        const Matrix3d l1 = off * proj_dinv_[j - 1];
        d -= l1 * off.transpose();
        proj_lower_[j] = l1;
      }
      proj_dinv_[j] = d.inverse();
    }
  };
  factor();
  bool newton = false;
  for (int iteration = 0; iteration < kMaxProjections; ++iteration) {
    for (int j = 0; j < joints; ++j) {
      Vector3d z = -gap_[j];
      if (j > 0) z -= proj_lower_[j] * proj_sol_[j - 1];
      proj_sol_[j] = z;
    }
    for (int j = joints - 1; j >= 0; --j) {
      Vector3d x = proj_dinv_[j] * proj_sol_[j];
      if (j + 1 < joints) x -= proj_lower_[j + 1].transpose() * proj_sol_[j + 1];
      proj_sol_[j] = x;
    }
    for (int i = 0; i < n; ++i) {
      const Vector3d sum = proj_sol_[i] + proj_sol_[i + 1];
      c_[i] += (proj_sol_[i] - proj_sol_[i + 1]) / m_[i];
      Rotate((-0.5 * l_[i] / inertia_t_[i]) * a_axis_[i].cross(sum), q_[i]);
    }
    const double before = gap_max_;
    if (ComputeGaps() < kGapTolerance) break;
    newton = newton || gap_max_ > 0.1 * before;
    if (newton) factor();
  }
}

}  // namespace marsupial::sim
