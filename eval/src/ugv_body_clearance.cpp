// The UGV body's exact clearance: an upright box against the voxel cubes above its floor.
#include "ugv_body_clearance.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace marsupial::eval {
namespace {

using Quad = std::array<Eigen::Vector2d, 4>;

constexpr double kFloorTolerance = 1e-3;

double PointSegmentSquared(const Eigen::Vector2d& p,
                           const Eigen::Vector2d& a,
                           const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double ab2 = ab.squaredNorm();
  const double t = ab2 > 0.0 ? std::clamp((p - a).dot(ab) / ab2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).squaredNorm();
}

// Squared distance of two convex quadrilaterals: 0 when no edge normal separates them, else the
// least vertex-to-edge distance.
double QuadSquared(const Quad& p, const Quad& q) {
  const auto separated = [&](const Eigen::Vector2d& axis) {
    double p_lo = std::numeric_limits<double>::infinity(), p_hi = -p_lo, q_lo = p_lo, q_hi = -p_lo;
    for (int i = 0; i < 4; ++i) {
      p_lo = std::min(p_lo, p[i].dot(axis));
      p_hi = std::max(p_hi, p[i].dot(axis));
      q_lo = std::min(q_lo, q[i].dot(axis));
      q_hi = std::max(q_hi, q[i].dot(axis));
    }
    return p_hi < q_lo || q_hi < p_lo;
  };
  bool apart = false;
  for (const Quad* r : {&p, &q}) {
    for (int i = 0; i < 2 && !apart; ++i) {
      const Eigen::Vector2d edge = (*r)[i + 1] - (*r)[i];
      apart = separated(Eigen::Vector2d(-edge.y(), edge.x()));
    }
  }
  if (!apart) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      best = std::min(best, PointSegmentSquared(p[i], q[j], q[(j + 1) % 4]));
      best = std::min(best, PointSegmentSquared(q[i], p[j], p[(j + 1) % 4]));
    }
  }
  return best;
}

}  // namespace

double UgvBodyClearance(const maps::OccupancyMap& obstacles,
                        const Eigen::Vector3d& p_WG,
                        double yaw,
                        const Eigen::Vector3d& size,
                        double ground_gap,
                        double cap) {
  const Eigen::Vector2d c = p_WG.head<2>();
  const Eigen::Vector2d u(std::cos(yaw), std::sin(yaw));
  const Eigen::Vector2d v(-u.y(), u.x());
  const Eigen::Vector2d a = 0.5 * size.x() * u;
  const Eigen::Vector2d b = 0.5 * size.y() * v;
  const Quad body = {c - a - b, c + a - b, c + a + b, c - a + b};
  const double z0 = p_WG.z() + ground_gap;
  const double z1 = p_WG.z() + size.z();
  const Eigen::Vector2d reach = a.cwiseAbs() + b.cwiseAbs();
  maps::Box region = maps::Box::Empty();
  region = region.Including(Eigen::Vector3d(c.x() - reach.x(), c.y() - reach.y(), z0))
               .Including(Eigen::Vector3d(c.x() + reach.x(), c.y() + reach.y(), z1));
  region.min -= Eigen::Vector3d::Constant(cap);
  region.max += Eigen::Vector3d::Constant(cap);
  double best = cap * cap;
  const double floor_z = p_WG.z();
  obstacles.ForEachOccupiedVoxel(region, [&](const Eigen::Vector3d& centre, double edge) {
    const Eigen::Vector3d lo = centre - Eigen::Vector3d::Constant(0.5 * edge);
    const Eigen::Vector3d hi = centre + Eigen::Vector3d::Constant(0.5 * edge);
    if (best == 0.0 || hi.z() <= floor_z + kFloorTolerance) return;
    const double dz = std::max({0.0, lo.z() - z1, z0 - hi.z()});
    if (dz * dz >= best) return;
    const Quad square = {Eigen::Vector2d(lo.x(), lo.y()),
                         Eigen::Vector2d(hi.x(), lo.y()),
                         Eigen::Vector2d(hi.x(), hi.y()),
                         Eigen::Vector2d(lo.x(), hi.y())};
    best = std::min(best, QuadSquared(body, square) + dz * dz);
  });
  return std::sqrt(best);
}

}  // namespace marsupial::eval
