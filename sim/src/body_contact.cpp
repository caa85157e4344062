// Body contact: sphere-against-voxel projection.
#include "body_contact.hpp"

#include <vector>

namespace marsupial::sim {
namespace {

constexpr int kPasses = 4;
constexpr double kQueryMargin = 0.02;  // [m] voxels fetched beyond the sphere.

}  // namespace

double DistanceToBox(const ContactBox& box, const Eigen::Vector3d& p, Eigen::Vector3d* normal) {
  const Eigen::Vector3d half = Eigen::Vector3d::Constant(0.5 * box.size);
  const Eigen::Vector3d local = p - box.centre;
  const Eigen::Vector3d nearest = local.cwiseMax(-half).cwiseMin(half);
  const Eigen::Vector3d out = local - nearest;
  const double d = out.norm();
  if (d > 0.0) {
    *normal = out / d;
    return d;
  }
  // Inside: out through the face nearest to p.
  const Eigen::Vector3d depth = half - local.cwiseAbs();
  int axis = 0;
  const double inside = depth.minCoeff(&axis);
  *normal = Eigen::Vector3d::Zero();
  (*normal)[axis] = local[axis] >= 0.0 ? 1.0 : -1.0;
  return -inside;
}

bool PushSphereOut(const ContactGeometry& geometry,
                   double radius,
                   ContactCache* cache,
                   Eigen::Vector3d* p_W,
                   Eigen::Vector3d* v_W) {
  std::vector<ContactBox> boxes;
  geometry.BoxesNear(*p_W, *p_W, radius, kQueryMargin, cache, &boxes);
  bool touched = false;
  for (int pass = 0; pass < kPasses; ++pass) {
    // The deepest overlap first.
    double depth = 0.0;
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    for (const ContactBox& box : boxes) {
      Eigen::Vector3d n;
      const double d = DistanceToBox(box, *p_W, &n);
      const double overlap = radius - d;
      if (overlap > depth) {
        depth = overlap;
        normal = n;
      }
    }
    if (depth <= 0.0) break;
    touched = true;
    *p_W += depth * normal;
    const double inward = v_W->dot(normal);
    if (inward < 0.0) *v_W -= inward * normal;
  }
  return touched;
}

}  // namespace marsupial::sim
