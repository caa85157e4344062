// Points, samples and tensions along a solved tether.
#include "marsupial/catenary/curve.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "arc.hpp"

namespace marsupial::catenary {
namespace {

// The piece holding arclength s (clamped to the curve) and the arclength within it.
const CurvePiece& FindPiece(const Catenary& catenary, double s, double* s_in_piece) {
  assert(catenary.piece_count > 0);
  double rest = std::clamp(s, 0.0, catenary.length);
  const int last = catenary.piece_count - 1;
  for (int i = 0; i < last; ++i) {
    const CurvePiece& piece = catenary.pieces[static_cast<std::size_t>(i)];
    if (rest <= piece.length) {
      *s_in_piece = rest;
      return piece;
    }
    rest -= piece.length;
  }
  const CurvePiece& piece = catenary.pieces[static_cast<std::size_t>(last)];
  *s_in_piece = std::min(rest, piece.length);
  return piece;
}

Eigen::Vector3d ToWorld(const Catenary& catenary, const Eigen::Vector2d& q) {
  return catenary.p_WO + catenary.e_WH * q.x() + Eigen::Vector3d::UnitZ() * q.y();
}

}  // namespace

Eigen::Vector2d PlanarPointAtArclength(const Catenary& catenary, double s) {
  double s_in_piece = 0.0;
  const CurvePiece& piece = FindPiece(catenary, s, &s_in_piece);
  return internal::PiecePoint(piece, s_in_piece);
}

Eigen::Vector3d PointAtArclength(const Catenary& catenary, double s_from_O) {
  return ToWorld(catenary, PlanarPointAtArclength(catenary, s_from_O));
}

std::vector<Eigen::Vector3d> SamplePoints(const Catenary& catenary, int n) {
  assert(n >= 2);
  std::vector<Eigen::Vector3d> points;
  points.reserve(static_cast<std::size_t>(n));
  points.push_back(catenary.p_WO);
  for (int i = 1; i + 1 < n; ++i) {
    points.push_back(PointAtArclength(catenary, catenary.length * i / (n - 1)));
  }
  points.push_back(catenary.p_WA);
  return points;
}

double TensionAtArclength(const Catenary& catenary, double s) {
  double s_in_piece = 0.0;
  const CurvePiece& piece = FindPiece(catenary, s, &s_in_piece);
  const double sigma = piece.sigma_start + piece.sigma_rate * s_in_piece;
  return catenary.weight_per_length * std::sqrt(piece.a * piece.a + sigma * sigma);
}

}  // namespace marsupial::catenary
