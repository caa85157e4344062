// Box: containment, growth, intersection and validation.
#include "marsupial/mission/box.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "marsupial/mission/input_error.hpp"

#include "field_check.hpp"

namespace marsupial {

bool Box::Contains(const Eigen::Vector3d& p) const {
  return (p.array() >= min.array()).all() && (p.array() <= max.array()).all();
}

bool Box::IsEmpty() const { return (max.array() < min.array()).any(); }

Box Box::Inflated(double margin) const {
  const Eigen::Vector3d m = Eigen::Vector3d::Constant(margin);
  return {min - m, max + m};
}

Box Box::Including(const Eigen::Vector3d& p) const { return {min.cwiseMin(p), max.cwiseMax(p)}; }

Box Box::Intersection(const Box& other) const {
  return {min.cwiseMax(other.min), max.cwiseMin(other.max)};
}

Eigen::Vector3d Box::Clamp(const Eigen::Vector3d& p) const { return p.cwiseMax(min).cwiseMin(max); }

void Box::Validate() const {
  detail::RequireFinite("min", min);
  detail::RequireFinite("max", max);
  for (int axis = 0; axis < 3; ++axis) {
    if (!(min[axis] < max[axis])) {
      throw InputError("max",
                       detail::FormatVector(max),
                       "must exceed min = " + detail::FormatVector(min) + " on every axis");
    }
  }
}

void Box::Validate(const std::string& name) const {
  std::ostringstream value;
  value << "[" << min.x() << ", " << min.y() << ", " << min.z() << "] .. [" << max.x() << ", "
        << max.y() << ", " << max.z() << "]";
  if (!min.allFinite() || !max.allFinite()) {
    throw InputError(name, value.str(), "corners must be finite");
  }
  if (IsEmpty()) throw InputError(name, value.str(), "min must not exceed max on any axis");
}

Box Box::Empty() {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  return {Eigen::Vector3d::Constant(kInf), Eigen::Vector3d::Constant(-kInf)};
}

}  // namespace marsupial
