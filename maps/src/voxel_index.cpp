// Occupied voxels in (x, y) buckets and the exact distance from an upright box to them.
#include "marsupial/maps/voxel_index.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace marsupial::maps {
namespace {

using Quad = std::array<Eigen::Vector2d, 4>;

// Squared distance from p to the segment [a, b].
double PointSegmentSquared(const Eigen::Vector2d& p,
                           const Eigen::Vector2d& a,
                           const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double length_squared = ab.squaredNorm();
  const double t =
      length_squared > 0.0 ? std::clamp((p - a).dot(ab) / length_squared, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).squaredNorm();
}

// True when the projections of p and q on `axis` are disjoint.
bool Separated(const Quad& p, const Quad& q, const Eigen::Vector2d& axis) {
  double p_min = std::numeric_limits<double>::infinity();
  double p_max = -p_min;
  double q_min = p_min;
  double q_max = -p_min;
  for (int i = 0; i < 4; ++i) {
    const double a = p[i].dot(axis);
    const double b = q[i].dot(axis);
    p_min = std::min(p_min, a);
    p_max = std::max(p_max, a);
    q_min = std::min(q_min, b);
    q_max = std::max(q_max, b);
  }
  return p_max < q_min || q_max < p_min;
}

// Squared distance between two rectangles given by their corners in order.
double QuadSquared(const Quad& p, const Quad& q) {
  bool separated = false;
  for (const Quad* r : {&p, &q}) {
    for (int i = 0; i < 2 && !separated; ++i) {
      const Eigen::Vector2d edge = (*r)[i + 1] - (*r)[i];
      separated = Separated(p, q, Eigen::Vector2d(-edge.y(), edge.x()));
    }
  }
  if (!separated) return 0.0;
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

VoxelIndex::VoxelIndex(const OccupancyMap& map, const Box& region, double bucket)
    : bucket_(bucket) {
  if (region.IsEmpty()) return;
  origin_ = region.min.head<2>();
  nx_ = std::max(1, static_cast<int>(std::ceil((region.max.x() - region.min.x()) / bucket)));
  ny_ = std::max(1, static_cast<int>(std::ceil((region.max.y() - region.min.y()) / bucket)));
  buckets_.resize(static_cast<std::size_t>(nx_) * ny_);
  map.ForEachOccupiedVoxel(region, [&](const Eigen::Vector3d& centre, double size) {
    const Eigen::Vector3d half = Eigen::Vector3d::Constant(0.5 * size);
    const int i =
        std::clamp(static_cast<int>(std::floor((centre.x() - origin_.x()) / bucket_)), 0, nx_ - 1);
    const int j =
        std::clamp(static_cast<int>(std::floor((centre.y() - origin_.y()) / bucket_)), 0, ny_ - 1);
    buckets_[static_cast<std::size_t>(j) * nx_ + i].push_back({centre - half, centre + half});
    ++count_;
  });
}

double VoxelIndex::UprightBoxClearance(const Eigen::Vector3d& centre,
                                       double yaw,
                                       const Eigen::Vector3d& size,
                                       double cap,
                                       double floor_z) const {
  const Eigen::Vector2d c = centre.head<2>();
  const Eigen::Vector2d u(std::cos(yaw), std::sin(yaw));
  const Eigen::Vector2d v(-u.y(), u.x());
  const Eigen::Vector2d a = 0.5 * size.x() * u;
  const Eigen::Vector2d b = 0.5 * size.y() * v;
  const Quad body = {c - a - b, c + a - b, c + a + b, c - a + b};
  const Eigen::Vector2d reach = a.cwiseAbs() + b.cwiseAbs();  // half extents of its (x, y) box
  const double z0 = centre.z() - 0.5 * size.z();
  const double z1 = centre.z() + 0.5 * size.z();
  double best = cap * cap;
  if (buckets_.empty()) return cap;
  // Voxels are collected by their centres: look one voxel beyond the reach.
  const double look = cap + 0.5 * bucket_;
  const int i0 =
      std::max(0, static_cast<int>(std::floor((c.x() - reach.x() - look - origin_.x()) / bucket_)));
  const int i1 = std::min(
      nx_ - 1, static_cast<int>(std::floor((c.x() + reach.x() + look - origin_.x()) / bucket_)));
  const int j0 =
      std::max(0, static_cast<int>(std::floor((c.y() - reach.y() - look - origin_.y()) / bucket_)));
  const int j1 = std::min(
      ny_ - 1, static_cast<int>(std::floor((c.y() + reach.y() + look - origin_.y()) / bucket_)));
  for (int j = j0; j <= j1; ++j) {
    for (int i = i0; i <= i1; ++i) {
      for (const Cube& cube : buckets_[static_cast<std::size_t>(j) * nx_ + i]) {
        if (cube.hi.z() <= floor_z + kFloorTolerance) continue;
        const double dz = std::max({0.0, cube.lo.z() - z1, z0 - cube.hi.z()});
        if (dz * dz >= best) continue;
        // The (x, y) boxes first, then the exact shapes.
        const double bx =
            std::max({0.0, cube.lo.x() - (c.x() + reach.x()), (c.x() - reach.x()) - cube.hi.x()});
        const double by =
            std::max({0.0, cube.lo.y() - (c.y() + reach.y()), (c.y() - reach.y()) - cube.hi.y()});
        if (bx * bx + by * by + dz * dz >= best) continue;
        const Quad square = {Eigen::Vector2d(cube.lo.x(), cube.lo.y()),
                             Eigen::Vector2d(cube.hi.x(), cube.lo.y()),
                             Eigen::Vector2d(cube.hi.x(), cube.hi.y()),
                             Eigen::Vector2d(cube.lo.x(), cube.hi.y())};
        best = std::min(best, QuadSquared(body, square) + dz * dz);
        if (best == 0.0) return 0.0;
      }
    }
  }
  return std::sqrt(best);
}

}  // namespace marsupial::maps
