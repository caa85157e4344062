// SolveCatenary: the slack, taut, vertical and on-ground regimes of a hanging tether.
#include "marsupial/catenary/solver.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "marsupial/catenary/catenary_autodiff.hpp"

#include "arc.hpp"

namespace marsupial::catenary {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The root alpha of sinh(alpha)/alpha = 1 + r_minus_1: Newton on the convex ln(sinh alpha / alpha)
// - ln r, which converges monotonically after the first step; a step below 1e-8 alpha leaves an
// error ~1e-16 alpha.
double SolveSinhcConverged(double r_minus_1) {
  const double log_r = std::log1p(r_minus_1);
  double alpha = SinhcStart(r_minus_1);
  for (int i = 0; i < 40; ++i) {
    const double step = (LogSinhcOf(alpha) - log_r) / LogSinhcSlope(alpha);
    alpha -= step;
    if (std::abs(step) <= 1e-8 * alpha) break;
  }
  return alpha;
}

// sinh(x) - x for 0 <= x < 1 by its Taylor series.
double SinhMinusX(double x) {
  const double x2 = x * x;
  return x * x2 / 6.0 *
         (1.0 +
          x2 / 20.0 *
              (1.0 +
               x2 / 42.0 *
                   (1.0 +
                    x2 / 72.0 *
                        (1.0 + x2 / 110.0 *
                                   (1.0 + x2 / 156.0 * (1.0 + x2 / 210.0 * (1.0 + x2 / 272.0)))))));
}

CurvePiece Segment(const Eigen::Vector2d& start,
                   const Eigen::Vector2d& end,
                   double length,
                   double a,
                   double sigma_start,
                   double sigma_rate) {
  CurvePiece piece;
  piece.kind = CurvePieceKind::kSegment;
  piece.start = start;
  piece.end = end;
  piece.length = length;
  piece.a = a;
  piece.sigma_start = sigma_start;
  piece.sigma_rate = sigma_rate;
  return piece;
}

CurvePiece Arc(const Eigen::Vector2d& start,
               const Eigen::Vector2d& end,
               double length,
               double a,
               double sigma_start,
               double u_start,
               double delta_u) {
  CurvePiece piece;
  piece.kind = CurvePieceKind::kArc;
  piece.start = start;
  piece.end = end;
  piece.length = length;
  piece.a = a;
  piece.sigma_start = sigma_start;
  piece.sigma_rate = 1.0;
  piece.u_start = u_start;
  piece.delta_u = delta_u;
  return piece;
}

void AddPiece(Catenary& c, const CurvePiece& piece) {
  assert(c.piece_count < static_cast<int>(c.pieces.size()));
  c.pieces[static_cast<std::size_t>(c.piece_count++)] = piece;
}

// The chord O-A against the tether in the vertical plane: h, v, d and L as in the notes.
struct Geometry {
  double h = 0.0;
  double v = 0.0;
  double d = 0.0;
  double L = 0.0;
  double w = 0.0;
};

// L <= d: the straight segment. Its tension is undetermined (infinite for a heavy inextensible
// tether) unless it is vertical, where it hangs from its upper end.
Eigen::Vector2d SolveTaut(const Geometry& g, Catenary& c) {
  c.status = CatenaryStatus::kTaut;
  c.length = g.d;
  const Eigen::Vector2d end(g.h, g.v);
  if (g.h <= kVerticalSpanRatio * g.d) {
    c.a = 0.0;
    c.horizontal_tension = 0.0;
    const double sigma_outlet = g.v > 0.0 ? 0.0 : -g.d;
    AddPiece(c, Segment(Eigen::Vector2d::Zero(), end, g.d, 0.0, sigma_outlet, 1.0));
    c.tension_O = g.w * std::abs(sigma_outlet);
    c.tension_A = g.w * std::abs(sigma_outlet + g.d);
  } else {
    c.a = kInf;
    c.horizontal_tension = kInf;
    AddPiece(c, Segment(Eigen::Vector2d::Zero(), end, g.d, kInf, 0.0, 0.0));
    c.tension_O = kInf;
    c.tension_A = kInf;
  }
  c.sag = 0.0;
  return g.v < 0.0 ? end : Eigen::Vector2d::Zero();
}

// The largest drop below the chord of one arc from O (angle u_outlet) to A (u_outlet + 2 alpha),
// found where the slopes agree, sinh(u*) = v/h, at angle delta = u* - u_outlet from O.
double ArcSag(const Geometry& g, double alpha, double a, double u_outlet) {
  // u* - m = atanh(v/d) - atanh(v/L) = atanh(v (L - d) / (L d - v^2)) keeps its precision when
  // nearly taut; far from taut the plain difference is well conditioned.
  const double excess = g.L - g.d;
  const double x = g.v * excess / (g.d * excess + g.h * g.h);
  const double delta =
      alpha + (std::abs(x) < 0.5 ? std::atanh(x) : std::asinh(g.v / g.h) - AtanhRatio(g.v, g.L));
  if (delta < 1.0) {
    const double sinh_half = std::sinh(0.5 * delta);
    return a * (g.d / g.h * 2.0 * sinh_half * sinh_half - g.v / g.h * SinhMinusX(delta));
  }
  return a * (g.v / g.h * delta - 2.0 * std::sinh(u_outlet + 0.5 * delta) * std::sinh(0.5 * delta));
}

// h <= 1e-9 L: two straight strands meeting at the bottom z = (z_O + z_A - L) / 2, placed
// horizontally at the vertex of the (nearly vertical) catenary, whose sag they take.
Eigen::Vector2d SolveVertical(const Geometry& g, Catenary& c) {
  c.status = CatenaryStatus::kVertical;
  c.length = g.L;
  const double down = 0.5 * (g.L - g.v);
  const double up = 0.5 * (g.L + g.v);
  double x_bottom = 0.5 * g.h;
  // Exactly vertical ends: the sag is the height of the upper end above the bottom.
  c.sag = std::max(down, up);
  const double r_minus_1 = g.h > 0.0 ? SinhcRatioMinusOne(g.h, g.v, g.d, g.L) : 0.0;
  if (g.h > 0.0 && std::isfinite(r_minus_1)) {
    const double alpha = SolveSinhcConverged(r_minus_1);
    const double a = g.h / (2.0 * alpha);
    const double m = AtanhRatio(g.v, g.L);
    x_bottom = std::clamp(a * (alpha - m), 0.0, g.h);
    c.sag = ArcSag(g, alpha, a, m - alpha);
  }
  Eigen::Vector2d bottom(x_bottom, -down);
  AddPiece(c, Segment(Eigen::Vector2d::Zero(), bottom, down, 0.0, -down, 1.0));
  AddPiece(c, Segment(bottom, Eigen::Vector2d(g.h, g.v), up, 0.0, 0.0, 1.0));
  c.a = 0.0;
  c.horizontal_tension = 0.0;
  c.tension_O = g.w * down;
  c.tension_A = g.w * up;
  return bottom;
}

// One catenary arc: sinh(alpha)/alpha = r with alpha = h / (2a); the ends sit at slope parameters
// u = atanh(v/L) -+ alpha.
Eigen::Vector2d SolveSlack(const Geometry& g, Catenary& c) {
  c.status = CatenaryStatus::kSlack;
  c.length = g.L;
  const double alpha = SolveSinhcConverged(SinhcRatioMinusOne(g.h, g.v, g.d, g.L));
  const double a = g.h / (2.0 * alpha);
  const double m = AtanhRatio(g.v, g.L);
  const double u_outlet = m - alpha;
  const double u_attachment = m + alpha;
  const double sigma_outlet = a * std::sinh(u_outlet);
  AddPiece(c,
           Arc(Eigen::Vector2d::Zero(),
               Eigen::Vector2d(g.h, g.v),
               g.L,
               a,
               sigma_outlet,
               u_outlet,
               2 * alpha));
  c.a = a;
  c.horizontal_tension = g.w * a;
  c.tension_O = g.w * a * std::cosh(u_outlet);
  c.tension_A = g.w * a * std::cosh(u_attachment);
  c.sag = ArcSag(g, alpha, a, u_outlet);
  if (u_outlet < 0.0 && u_attachment > 0.0) {
    const double sinh_half = std::sinh(0.5 * u_outlet);
    return {-a * u_outlet, -2.0 * a * sinh_half * sinh_half};
  }
  return u_outlet >= 0.0 ? Eigen::Vector2d::Zero() : Eigen::Vector2d(g.h, g.v);
}

// Horizontal reach x = a acosh(1 + k/a) and arclength s = sqrt(k^2 + 2ak) of a catenary arc
// rising k from its vertex.
struct Rise {
  double t = 0.0;  // acosh(1 + k / a)
  double x = 0.0;
  double s = 0.0;
};

Rise RiseFromVertex(double a, double k) {
  Rise rise;
  if (k <= 0.0) return rise;
  const double q = k / a;
  rise.t = std::log1p(q + std::sqrt(q * (q + 2.0)));
  rise.x = a * rise.t;
  rise.s = std::sqrt(k * (k + 2.0 * a));
  return rise;
}

// The on-ground balance F(a) = (x1 - s1) + (x2 - s2) + L - h, increasing in a from
// L - h - k1 - k2 at a = 0 to L - h; returns F and dF/d(ln a).
double GroundBalance(const Geometry& g, double k1, double k2, double a, double* slope) {
  const Rise r1 = RiseFromVertex(a, k1);
  const Rise r2 = RiseFromVertex(a, k2);
  *slope = a * (r1.t - 2.0 * r1.s / (2.0 * a + k1) + r2.t - 2.0 * r2.s / (2.0 * a + k2));
  return (r1.x - r1.s) + (r2.x - r2.s) + g.L - g.h;
}

// The ln a at which the on-ground balance vanishes, by safeguarded Newton in ln a; -inf when
// the tether lies slack (a = 0).
double SolveGroundParameter(const Geometry& g, double k1, double k2, double a_guess) {
  const double excess = g.L - g.h - k1 - k2;
  if (excess >= -1e-14 * g.L) return -kInf;
  double slope = 0.0;
  double b = std::log(a_guess);
  double lo = b;
  double hi = b;
  double f = GroundBalance(g, k1, k2, a_guess, &slope);
  // Bracket the root in ln a with growing steps.
  double step = 1.0;
  if (f < 0.0) {
    while (f < 0.0 && step < 4096.0) {
      lo = hi;
      hi += step;
      step *= 2.0;
      f = GroundBalance(g, k1, k2, std::exp(hi), &slope);
    }
  } else {
    while (f >= 0.0 && step < 4096.0) {
      hi = lo;
      lo -= step;
      step *= 2.0;
      f = GroundBalance(g, k1, k2, std::exp(lo), &slope);
    }
  }
  if (!(lo < hi)) return -kInf;
  b = 0.5 * (lo + hi);
  for (int i = 0; i < 200; ++i) {
    f = GroundBalance(g, k1, k2, std::exp(b), &slope);
    if (f < 0.0) {
      lo = b;
    } else {
      hi = b;
    }
    double next = slope > 0.0 ? b - f / slope : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const double change = std::abs(next - b);
    b = next;
    if (change <= 1e-15 * std::max(1.0, std::abs(b)) ||
        hi - lo <= 1e-15 * std::max(1.0, std::abs(b)))
      break;
  }
  return b;
}

// The vertical distance from the chord down to the plane point p (x within [0, h]).
double BelowChord(const Geometry& g, const Eigen::Vector2d& p) { return g.v * p.x() / g.h - p.y(); }

// Part of the tether lies on the ground at z_O - k1: the two hanging arcs have their vertices
// on the ground and share one a; the lying part has length L - s1 - s2.
Eigen::Vector2d SolveOnGround(const Geometry& g, double k1, double k2, Catenary& c) {
  const double a_guess = c.a > 0.0 && std::isfinite(c.a) ? c.a : g.L;
  Catenary fresh;
  fresh.p_WO = c.p_WO;
  fresh.p_WA = c.p_WA;
  fresh.e_WH = c.e_WH;
  fresh.span = c.span;
  fresh.rise = c.rise;
  fresh.weight_per_length = c.weight_per_length;
  c = fresh;
  c.status = CatenaryStatus::kTouchesGround;
  c.length = g.L;
  const double b = SolveGroundParameter(g, k1, k2, a_guess);
  const Eigen::Vector2d foot_outlet(0.0, -k1);
  const Eigen::Vector2d foot_attachment(g.h, -k1);
  const Eigen::Vector2d end(g.h, g.v);
  Eigen::Vector2d first_touch = foot_outlet;
  Eigen::Vector2d last_touch = foot_attachment;
  if (b == -kInf) {
    // No horizontal tension: vertical strands and a lying part longer than the span, laid out
    // straight beyond the foot of A and folded back to it.
    c.a = 0.0;
    c.lying_length = std::max(0.0, g.L - k1 - k2);
    const double out = 0.5 * (c.lying_length + g.h);
    const double back = std::max(0.0, 0.5 * (c.lying_length - g.h));
    const Eigen::Vector2d fold(out, -k1);
    if (k1 > 0.0) AddPiece(c, Segment(Eigen::Vector2d::Zero(), foot_outlet, k1, 0.0, -k1, 1.0));
    AddPiece(c, Segment(foot_outlet, back > 0.0 ? fold : foot_attachment, out, 0.0, 0.0, 0.0));
    if (back > 0.0) AddPiece(c, Segment(fold, foot_attachment, back, 0.0, 0.0, 0.0));
    if (k2 > 0.0) AddPiece(c, Segment(foot_attachment, end, k2, 0.0, 0.0, 1.0));
  } else {
    const double a = std::exp(b);
    c.a = a;
    const Rise r1 = RiseFromVertex(a, k1);
    const Rise r2 = RiseFromVertex(a, k2);
    first_touch = Eigen::Vector2d(r1.x, -k1);
    last_touch = Eigen::Vector2d(std::max(r1.x, g.h - r2.x), -k1);
    c.lying_length = std::max(0.0, g.L - r1.s - r2.s);
    if (k1 > 0.0)
      AddPiece(c, Arc(Eigen::Vector2d::Zero(), first_touch, r1.s, a, -r1.s, -r1.t, r1.t));
    AddPiece(c, Segment(first_touch, last_touch, c.lying_length, a, 0.0, 0.0));
    if (k2 > 0.0) AddPiece(c, Arc(last_touch, end, r2.s, a, 0.0, 0.0, r2.t));
  }
  c.horizontal_tension = g.w * c.a;
  c.tension_O = g.w * (c.a + k1);
  c.tension_A = g.w * (c.a + k2);
  Eigen::Vector2d lowest = 0.5 * (first_touch + last_touch);

  if (g.h == 0.0) {
    c.sag = std::max(0.0, g.v) - lowest.y();
    return lowest;
  }
  // Sag: the chord minus the curve is concave on each arc (largest where the slopes agree) and
  // linear on the lying part.
  c.sag = std::max(BelowChord(g, first_touch), BelowChord(g, last_touch));
  const double u_chord = std::asinh(g.v / g.h);
  for (int i = 0; i < c.piece_count; ++i) {
    const CurvePiece& piece = c.pieces[static_cast<std::size_t>(i)];
    if (piece.kind != CurvePieceKind::kArc) continue;
    const double delta_u = u_chord - piece.u_start;
    if (delta_u <= 0.0 || delta_u >= piece.delta_u) continue;
    const Eigen::Vector2d p = piece.start + internal::ArcOffsetAtAngle(piece, delta_u, nullptr);
    c.sag = std::max(c.sag, BelowChord(g, p));
  }
  return lowest;
}

}  // namespace

const char* ToString(CatenaryStatus status) {
  switch (status) {
    case CatenaryStatus::kSlack:
      return "slack";
    case CatenaryStatus::kTaut:
      return "taut";
    case CatenaryStatus::kVertical:
      return "vertical";
    case CatenaryStatus::kTouchesGround:
      return "touches_ground";
  }
  return "";
}

Catenary SolveCatenary(const CatenaryProblem& problem) {
  assert(problem.length > 0.0 && problem.weight_per_length > 0.0);
  Catenary c;
  c.p_WO = problem.p_WO;
  c.p_WA = problem.p_WA;
  c.weight_per_length = problem.weight_per_length;
  const Eigen::Vector3d chord = problem.p_WA - problem.p_WO;
  Geometry g;
  g.h = std::sqrt(chord.x() * chord.x() + chord.y() * chord.y());
  g.v = chord.z();
  g.d = std::sqrt(g.h * g.h + g.v * g.v);
  g.L = problem.length;
  g.w = problem.weight_per_length;
  c.span = g.h;
  c.rise = g.v;
  if (g.h > 0.0) c.e_WH = Eigen::Vector3d(chord.x() / g.h, chord.y() / g.h, 0.0);

  Eigen::Vector2d lowest = Eigen::Vector2d::Zero();
  if (g.L <= g.d) {
    lowest = SolveTaut(g, c);
  } else if (g.h <= kVerticalSpanRatio * g.L) {
    lowest = SolveVertical(g, c);
  } else {
    lowest = SolveSlack(g, c);
  }
  if (problem.ground_z && c.status != CatenaryStatus::kTaut) {
    const double k1 = problem.p_WO.z() - *problem.ground_z;
    const double k2 = problem.p_WA.z() - *problem.ground_z;
    if (k1 >= 0.0 && k2 >= 0.0 && lowest.y() < -k1) lowest = SolveOnGround(g, k1, k2, c);
  }
  c.lowest_point = c.p_WO + c.e_WH * lowest.x() + Eigen::Vector3d::UnitZ() * lowest.y();
  return c;
}

}  // namespace marsupial::catenary
