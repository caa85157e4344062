// Box: an axis-aligned box in the world frame W, the shape of workspaces and field extents.
#pragma once

#include <string>

#include <Eigen/Core>

namespace marsupial {

/// An axis-aligned box [min, max] in the world frame [m]; empty when any max < min.
struct Box {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();  ///< Lower corner [m].
  Eigen::Vector3d max = Eigen::Vector3d::Zero();  ///< Upper corner [m].

  /// True when `p` lies inside or on the boundary.
  bool Contains(const Eigen::Vector3d& p) const;
  /// True when any max < min.
  bool IsEmpty() const;
  /// max - min [m].
  Eigen::Vector3d Size() const { return max - min; }
  /// The box grown by `margin` on every side [m].
  Box Inflated(double margin) const;
  /// The smallest box holding this one and `p`.
  Box Including(const Eigen::Vector3d& p) const;
  /// The intersection of two boxes (may be empty).
  Box Intersection(const Box& other) const;
  /// The point of the box nearest to `p`.
  Eigen::Vector3d Clamp(const Eigen::Vector3d& p) const;
  /// A region of a file (a workspace): throws InputError naming "min" or "max" unless every
  /// coordinate is finite and min < max on every axis.
  void Validate() const;
  /// Throws InputError (field `name`) unless all corners are finite and min <= max.
  void Validate(const std::string& name) const;
  bool operator==(const Box&) const = default;

  /// The empty box, the identity of Including.
  static Box Empty();
};

template <class V>
void VisitFields(Box& c, V&& v) {
  v("min", c.min);
  v("max", c.max);
}

}  // namespace marsupial
