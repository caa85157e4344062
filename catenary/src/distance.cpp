// Exact point-to-tether distance and the tether-shape error metrics.
#include "marsupial/catenary/distance.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <limits>

#include "marsupial/catenary/curve.hpp"

#include "arc.hpp"

namespace marsupial::catenary {
namespace {

// The closest point of one piece to q (plane coordinates): squared distance, arclength along
// the piece, point.
struct PieceHit {
  double distance2 = std::numeric_limits<double>::infinity();
  double s = 0.0;
  Eigen::Vector2d point = Eigen::Vector2d::Zero();
};

PieceHit ClosestOnSegment(const CurvePiece& segment, const Eigen::Vector2d& q) {
  const Eigen::Vector2d chord = segment.end - segment.start;
  const double chord2 = chord.squaredNorm();
  const double t =
      chord2 > 0.0 ? std::clamp((q - segment.start).dot(chord) / chord2, 0.0, 1.0) : 0.0;
  PieceHit hit;
  hit.point = segment.start + t * chord;
  hit.s = t * segment.length;
  hit.distance2 = (hit.point - q).squaredNorm();
  return hit;
}

// On an arc at slope parameter u = u_start + delta the squared distance to q has derivative
// 2a f(delta), f = (X - xq) + (Z - zq) sinh u, and f' = cosh u (a cosh u + Z - zq) changes
// sign only where cosh u = (zq + a cosh u_start) / (2a): f is monotone on at most three
// intervals, so every stationary point is bracketed and the minimum is exact.
PieceHit ClosestOnArc(const CurvePiece& arc, const Eigen::Vector2d& q_W) {
  const Eigen::Vector2d q = q_W - arc.start;
  const double a = arc.a;
  const auto f = [&](double delta, double* slope) {
    const Eigen::Vector2d p = internal::ArcOffsetAtAngle(arc, delta, nullptr);
    const double u = arc.u_start + delta;
    const double sinh_u = std::sinh(u);
    const double cosh_u = std::cosh(u);
    if (slope != nullptr) *slope = cosh_u * (a * cosh_u + p.y() - q.y());
    return (p.x() - q.x()) + (p.y() - q.y()) * sinh_u;
  };

  std::array<double, 4> knots{};
  int knot_count = 0;
  knots[static_cast<std::size_t>(knot_count++)] = 0.0;
  const double y_start = std::sqrt(a * a + arc.sigma_start * arc.sigma_start);
  const double cosh_critical = (q.y() + y_start) / (2.0 * a);
  if (cosh_critical > 1.0) {
    const double u_critical = std::acosh(cosh_critical);
    for (const double u : {-u_critical, u_critical}) {
      const double delta = u - arc.u_start;
      if (delta > 0.0 && delta < arc.delta_u) knots[static_cast<std::size_t>(knot_count++)] = delta;
    }
  }
  knots[static_cast<std::size_t>(knot_count++)] = arc.delta_u;

  PieceHit best;
  const auto consider = [&](double delta) {
    double s = 0.0;
    const Eigen::Vector2d p = internal::ArcOffsetAtAngle(arc, delta, &s);
    const double distance2 = (p - q).squaredNorm();
    if (distance2 < best.distance2) {
      best.distance2 = distance2;
      best.s = std::clamp(s, 0.0, arc.length);
      best.point = arc.start + p;
    }
  };
  consider(0.0);
  consider(arc.delta_u);
  for (std::size_t k = 0; k + 1 < static_cast<std::size_t>(knot_count); ++k) {
    double lo = knots[k];
    double hi = knots[k + 1];
    const double f_lo = f(lo, nullptr);
    const double f_hi = f(hi, nullptr);
    if (f_lo == 0.0) consider(lo);
    if (f_hi == 0.0) consider(hi);
    if ((f_lo < 0.0) == (f_hi < 0.0) || f_lo == 0.0 || f_hi == 0.0) continue;
    // Safeguarded Newton inside the bracket.
    double x = 0.5 * (lo + hi);
    const double tolerance = 1e-15 * std::max(std::abs(lo) + std::abs(hi), arc.delta_u);
    for (int i = 0; i < 200; ++i) {
      double slope = 0.0;
      const double fx = f(x, &slope);
      if (fx == 0.0) break;
      if ((fx < 0.0) == (f_lo < 0.0)) {
        lo = x;
      } else {
        hi = x;
      }
      double next = slope != 0.0 ? x - fx / slope : 0.5 * (lo + hi);
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      const double change = std::abs(next - x);
      x = next;
      if (change <= tolerance || hi - lo <= tolerance) break;
    }
    consider(x);
  }
  return best;
}

}  // namespace

CurvePoint ClosestPoint(const Catenary& catenary, const Eigen::Vector3d& p_W) {
  assert(catenary.piece_count > 0);
  const Eigen::Vector3d r = p_W - catenary.p_WO;
  const Eigen::Vector3d e_normal(-catenary.e_WH.y(), catenary.e_WH.x(), 0.0);
  const Eigen::Vector2d q(r.dot(catenary.e_WH), r.z());
  const double off_plane = r.dot(e_normal);

  PieceHit best;
  double best_offset = 0.0;
  double offset = 0.0;
  for (int i = 0; i < catenary.piece_count; ++i) {
    const CurvePiece& piece = catenary.pieces[static_cast<std::size_t>(i)];
    const PieceHit hit =
        piece.kind == CurvePieceKind::kArc ? ClosestOnArc(piece, q) : ClosestOnSegment(piece, q);
    if (hit.distance2 < best.distance2) {
      best = hit;
      best_offset = offset;
    }
    offset += piece.length;
  }
  CurvePoint result;
  result.point =
      catenary.p_WO + catenary.e_WH * best.point.x() + Eigen::Vector3d::UnitZ() * best.point.y();
  result.arclength = std::min(best_offset + best.s, catenary.length);
  result.distance = std::sqrt(best.distance2 + off_plane * off_plane);
  return result;
}

double MeanPerpendicularError(const Catenary& catenary, std::span<const Eigen::Vector3d> points) {
  if (points.empty()) return 0.0;
  double sum = 0.0;
  for (const Eigen::Vector3d& p : points) sum += ClosestPoint(catenary, p).distance;
  return sum / static_cast<double>(points.size());
}

double NearestSampleError(const Catenary& catenary,
                          std::span<const Eigen::Vector3d> points,
                          int samples) {
  assert(samples >= 2);
  if (points.empty()) return 0.0;
  const std::vector<Eigen::Vector3d> curve = SamplePoints(catenary, samples);
  double sum = 0.0;
  for (const Eigen::Vector3d& p : points) {
    double nearest2 = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector3d& c : curve) nearest2 = std::min(nearest2, (c - p).squaredNorm());
    sum += std::sqrt(nearest2);
  }
  return sum / static_cast<double>(points.size());
}

}  // namespace marsupial::catenary
