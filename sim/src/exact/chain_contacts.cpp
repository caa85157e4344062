// Contacts of an ExactChain's elements with the ground plane and the map's voxel cubes.
#include "chain_contacts.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace marsupial::sim {

void SegmentBoxClosest(const Eigen::Vector3d& a,
                       const Eigen::Vector3d& b,
                       const ContactBox& box,
                       Eigen::Vector3d* on_segment,
                       Eigen::Vector3d* on_box) {
  // The squared distance of a + t (b - a) to the cube is convex and piecewise quadratic in t,
  // with breaks where a coordinate enters or leaves the cube's slab: minimise it exactly on
  // each piece.
  const Eigen::Vector3d lo = box.centre.array() - 0.5 * box.size;
  const Eigen::Vector3d hi = box.centre.array() + 0.5 * box.size;
  const Eigen::Vector3d d = b - a;
  if (d.isZero(0.0)) {
    *on_segment = a;
    *on_box = a.cwiseMax(lo).cwiseMin(hi);
    return;
  }
  double breaks[8];
  int count = 0;
  breaks[count++] = 0.0;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(d[k]) < 1e-300) continue;
    for (const double bound : {lo[k], hi[k]}) {
      const double t = (bound - a[k]) / d[k];
      if (t > 0.0 && t < 1.0) breaks[count++] = t;
    }
  }
  breaks[count++] = 1.0;
  for (int i = 1; i < count; ++i) {
    for (int j = i; j > 0 && breaks[j - 1] > breaks[j]; --j) std::swap(breaks[j - 1], breaks[j]);
  }
  auto squared = [&](double t) {
    const Eigen::Vector3d p = a + t * d;
    return (p - p.cwiseMax(lo).cwiseMin(hi)).squaredNorm();
  };
  double best_t = 0.0;
  double best = squared(0.0);
  for (int piece = 0; piece + 1 < count; ++piece) {
    const double t0 = breaks[piece];
    const double t1 = breaks[piece + 1];
    // On this piece each coordinate is either inside its slab or beyond one face.
    const Eigen::Vector3d mid = a + 0.5 * (t0 + t1) * d;
    double quadratic = 0.0;
    double linear = 0.0;
    for (int k = 0; k < 3; ++k) {
      double face = 0.0;
      if (mid[k] < lo[k]) {
        face = lo[k];
      } else if (mid[k] > hi[k]) {
        face = hi[k];
      } else {
        continue;
      }
      quadratic += d[k] * d[k];
      linear += d[k] * (a[k] - face);
    }
    double t = t1;
    if (quadratic > 0.0) t = std::clamp(-linear / quadratic, t0, t1);
    const double value = squared(t);
    if (value < best) {
      best = value;
      best_t = t;
    }
  }
  *on_segment = a + best_t * d;
  *on_box = on_segment->cwiseMax(lo).cwiseMin(hi);
}

namespace {

// Whether the segment [a, b] lies wholly beyond a face of the cube that a neighbouring voxel
// covers, by more than `slack` [m]: every point of the cube nearest to it is on that face (or on
// one of its edges), inside the obstacles' surface, whose nearest point another cube gives; it
// stays so while no point of the segment moves farther than `slack`.
bool BeyondCoveredFace(const ContactBox& box,
                       const Eigen::Vector3d& a,
                       const Eigen::Vector3d& b,
                       double slack) {
  if (box.covered == 0) return false;
  const double half = 0.5 * box.size + slack;
  for (int axis = 0; axis < 3; ++axis) {
    const double low = std::min(a[axis], b[axis]) - box.centre[axis];
    const double high = std::max(a[axis], b[axis]) - box.centre[axis];
    if ((high < -half && box.Covered(2 * axis)) || (low > half && box.Covered(2 * axis + 1)))
      return true;
  }
  return false;
}

// Whether the point of `box` nearest to `p` lies on a covered face (or one of its edges).
bool NearestOnCoveredFace(const ContactBox& box, const Eigen::Vector3d& p) {
  return BeyondCoveredFace(box, p, p, 0.0);
}

// Whether the cube's uncovered faces lie across one axis at most: the inside of a flat face of
// the obstacles (or a buried cube), over which a straight segment comes nearest at one of its
// joints or where the face ends, at a cube with an edge.
bool InsideFlatFace(const ContactBox& box) {
  int axes = 0;
  for (int axis = 0; axis < 3; ++axis) {
    if (!box.Covered(2 * axis) || !box.Covered(2 * axis + 1)) ++axes;
  }
  return axes <= 1;
}

// The cubes within `margin` of the element [a, b] and more, less those it lies beyond a covered
// face of: those listed for a larger reach, while the element has moved by less than the
// difference and than kSlack (no point of it moved farther than its ends did).
const std::vector<ContactBox>& NearBoxes(const ContactGeometry& geometry,
                                         const Eigen::Vector3d& a,
                                         const Eigen::Vector3d& b,
                                         double radius,
                                         double margin,
                                         ElementContactCache* cache) {
  constexpr double kSlack = 0.005;  // [m]
  const double moved_squared = std::max((a - cache->a).squaredNorm(), (b - cache->b).squaredNorm());
  const double allowed = std::min(cache->reach - margin, kSlack);
  if (allowed < 0.0 || moved_squared > allowed * allowed) {
    cache->a = a;
    cache->b = b;
    cache->reach = margin + kSlack;
    geometry.BoxesNear(a, b, radius, cache->reach, &cache->region, &cache->near);
    std::erase_if(cache->near,
                  [&](const ContactBox& box) { return BeyondCoveredFace(box, a, b, kSlack); });
  }
  return cache->near;
}

// Whether the segment [a, b] meets the cube (its parameter interval within every slab).
bool SegmentMeetsBox(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const ContactBox& box) {
  const double half = 0.5 * box.size;
  const Eigen::Array3d lo_box = box.centre.array() - half;
  const Eigen::Array3d hi_box = box.centre.array() + half;
  if ((a.array().min(b.array()) > hi_box).any() || (a.array().max(b.array()) < lo_box).any())
    return false;
  double t0 = 0.0;
  double t1 = 1.0;
  for (int axis = 0; axis < 3; ++axis) {
    const double lo = lo_box[axis] - a[axis];
    const double hi = hi_box[axis] - a[axis];
    const double d = b[axis] - a[axis];
    if (d == 0.0) {
      if (lo > 0.0 || hi < 0.0) return false;
      continue;
    }
    const double enter = std::min(lo / d, hi / d);
    const double leave = std::max(lo / d, hi / d);
    t0 = std::max(t0, enter);
    t1 = std::min(t1, leave);
    if (t0 > t1) return false;
  }
  return true;
}

// The way out of the cube from `p` inside it: the outward normal of the nearest face among the
// uncovered ones (among all, when every face is covered), and p's depth below it [m].
Eigen::Vector3d NearestOpenFace(const ContactBox& box, const Eigen::Vector3d& p, double* depth) {
  const bool buried = box.covered == 0x3F;
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  *depth = std::numeric_limits<double>::infinity();
  for (int face = 0; face < 6; ++face) {
    if (!buried && box.Covered(face)) continue;
    const double side = face % 2 == 0 ? -1.0 : 1.0;
    const double below = 0.5 * box.size - side * (p[face / 2] - box.centre[face / 2]);
    if (below < *depth) {
      *depth = below;
      normal = side * Eigen::Vector3d::Unit(face / 2);
    }
  }
  return normal;
}

// One element's voxel contacts, contacts[begin, end): those of its end joint (the ground
// plane's point) in [begin, segment), the segment's nearest points after. Keeps, per direction
// (normals within 10 degrees), the joint's nearest cube, and the segment's nearest point when it
// lies deeper by more than kEdge (an edge or a corner under the element): the cubes of a flat
// face would otherwise hold the element at several points, a redundant set the contact
// iterations only slowly share the load over.
void KeepSupportContacts(std::size_t begin,
                         std::size_t segment,
                         std::vector<char>* kept,
                         std::vector<ChainContact>* contacts) {
  constexpr double kEdge = 1e-3;            // [m].
  constexpr double kSupportSpacing = 0.01;  // [m].
  std::vector<ChainContact>& all = *contacts;
  auto same = [&](std::size_t c, std::size_t d) {
    return all[c].n_W.dot(all[d].n_W) >= kSameContactDirection;
  };
  // Two supports of the segment, such as two corners under it: far apart along the axis and
  // within kEdge of each other's distance.
  auto two_supports = [&](std::size_t c, std::size_t d) {
    return std::abs(all[c].s - all[d].s) >= kSupportSpacing &&
           std::abs(all[c].distance - all[d].distance) <= kEdge;
  };
  // Nearer, ties to the first: order-independent, whatever the cubes' order.
  auto nearer = [&](std::size_t d, std::size_t c) {
    return all[d].distance < all[c].distance || (all[d].distance == all[c].distance && d < c);
  };
  kept->assign(all.size() - begin, 1);
  for (std::size_t c = begin; c < all.size(); ++c) {
    const bool at_joint = c < segment;
    for (std::size_t d = begin; d < all.size() && (*kept)[c - begin]; ++d) {
      if (d == c || !same(c, d)) continue;
      if ((d < segment) == at_joint) {
        if (nearer(d, c) && (at_joint || !two_supports(c, d))) (*kept)[c - begin] = 0;
      } else if (!at_joint && all[d].distance <= all[c].distance + kEdge) {
        (*kept)[c - begin] = 0;  // A joint holds this face: not an edge under the element.
      }
    }
  }
  std::size_t out = begin;
  for (std::size_t c = begin; c < all.size(); ++c) {
    if ((*kept)[c - begin]) all[out++] = all[c];
  }
  all.resize(out);
}

}  // namespace

void FindChainContacts(const ExactChain& chain,
                       const ContactGeometry& geometry,
                       double radius,
                       double margin,
                       std::vector<ElementContactCache>* caches,
                       std::vector<ChainContact>* contacts) {
  contacts->clear();
  const int n = chain.size();
  caches->resize(n);
  std::vector<char> kept;
  for (int from_b = 0; from_b < n; ++from_b) {
    const int i = n - 1 - from_b;
    const Eigen::Vector3d& c = chain.center(i);
    const Eigen::Vector3d u = chain.axis(i);
    const double half = 0.5 * chain.element_length(i);
    const Eigen::Vector3d a = c - half * u;
    const Eigen::Vector3d b = c + half * u;
    if (const auto plane = geometry.plane_z()) {
      // Each joint once, on the element before it from end A (the outlet, joint 0, is held).
      const double gap = b.z() - radius - *plane;
      if (gap < margin) contacts->push_back({from_b, half, Eigen::Vector3d::UnitZ(), gap});
    }
    if (!geometry.has_map()) continue;
    const std::size_t voxels_begin = contacts->size();
    const std::vector<ContactBox>& boxes =
        NearBoxes(geometry, a, b, radius, margin, &(*caches)[from_b]);
    for (const ContactBox& box : boxes) {
      // The element's end joint, as on the ground plane (a joint inside the cube is left to
      // the segment's contact below).
      Eigen::Vector3d joint;
      Eigen::Vector3d on_box;
      SegmentBoxClosest(b, b, box, &joint, &on_box);
      if (NearestOnCoveredFace(box, joint)) continue;
      const Eigen::Vector3d out = joint - on_box;
      const double gap = out.norm() - radius;
      if (out.norm() > 1e-12 && gap < margin) {
        contacts->push_back({from_b, half, out.normalized(), gap, false});
      }
    }
    const std::size_t segment_begin = contacts->size();
    for (const ContactBox& box : boxes) {
      if (InsideFlatFace(box) && !SegmentMeetsBox(a, b, box)) continue;
      Eigen::Vector3d p;
      Eigen::Vector3d q;
      SegmentBoxClosest(a, b, box, &p, &q);
      if (NearestOnCoveredFace(box, p)) continue;
      Eigen::Vector3d normal = p - q;
      double gap = normal.norm() - radius;
      if (normal.norm() > 1e-12) {
        normal.normalize();
      } else {
        // The axis is inside the cube: out through the nearest uncovered face.
        double depth = 0.0;
        normal = NearestOpenFace(box, p, &depth);
        gap = -depth - radius;
      }
      if (gap < margin) {
        contacts->push_back({from_b, (p - c).dot(u), normal, gap, false});
      }
    }
    KeepSupportContacts(voxels_begin, segment_begin, &kept, contacts);
  }
}

}  // namespace marsupial::sim
