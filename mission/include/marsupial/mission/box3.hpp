// Box3: an axis-aligned box in the world frame, such as the planning workspace.
#pragma once

#include <Eigen/Core>

namespace marsupial {

/// Axis-aligned box [min, max] in the world frame W [m].
struct Box3 {
  Eigen::Vector3d min = Eigen::Vector3d(-10.0, -10.0, 0.0);  ///< Lower corner [m].
  Eigen::Vector3d max = Eigen::Vector3d(10.0, 10.0, 10.0);   ///< Upper corner [m].

  /// True when `p` lies inside or on the box.
  bool Contains(const Eigen::Vector3d& p) const {
    return (p.array() >= min.array()).all() && (p.array() <= max.array()).all();
  }
  /// Throws InputError unless every coordinate is finite and min < max on each axis.
  void Validate() const;
  bool operator==(const Box3&) const = default;
};

template <class V>
void VisitFields(Box3& c, V&& v) {
  v("min", c.min);
  v("max", c.max);
}

}  // namespace marsupial
