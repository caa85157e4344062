// Points on one piece of a solved tether, shared by the solver, the curve and the distances.
#pragma once

#include <cmath>

#include <Eigen/Core>

#include "marsupial/catenary/catenary.hpp"

namespace marsupial::catenary::internal {

/// Offset (x, z) from the start of an arc piece to the point at arclength s along it, without
/// cancellation for nearly straight and for nearly vertical arcs.
inline Eigen::Vector2d ArcOffset(const CurvePiece& arc, double s) {
  const double a = arc.a;
  const double sigma_0 = arc.sigma_start;
  const double sigma_1 = sigma_0 + s;
  const double y_0 = std::sqrt(a * a + sigma_0 * sigma_0);
  const double y_1 = std::sqrt(a * a + sigma_1 * sigma_1);
  double delta_u = 0.0;
  if (sigma_0 * sigma_1 > 0.0) {
    // asinh(p) - asinh(q) = asinh((p - q)(p + q) / (p sqrt(1 + q^2) + q sqrt(1 + p^2))).
    delta_u = std::asinh(s * (sigma_1 + sigma_0) / (sigma_1 * y_0 + sigma_0 * y_1));
  } else {
    delta_u = std::asinh(sigma_1 / a) - arc.u_start;
  }
  return {a * delta_u, s * (sigma_1 + sigma_0) / (y_1 + y_0)};
}

/// Offset (x, z) from the start of an arc piece to the point where the slope parameter has
/// grown by delta_u, and the arclength to it.
inline Eigen::Vector2d ArcOffsetAtAngle(const CurvePiece& arc, double delta_u, double* s) {
  const double half = 0.5 * delta_u;
  const double sinh_half = std::sinh(half);
  const double mid = arc.u_start + half;
  if (s != nullptr) *s = 2.0 * arc.a * std::cosh(mid) * sinh_half;
  return {arc.a * delta_u, 2.0 * arc.a * std::sinh(mid) * sinh_half};
}

/// Point (x, z) in the plane at arclength s from the start of a piece, 0 <= s <= length.
inline Eigen::Vector2d PiecePoint(const CurvePiece& piece, double s) {
  if (piece.kind == CurvePieceKind::kArc) return piece.start + ArcOffset(piece, s);
  if (piece.length <= 0.0) return piece.start;
  return piece.start + (piece.end - piece.start) * (s / piece.length);
}

}  // namespace marsupial::catenary::internal
