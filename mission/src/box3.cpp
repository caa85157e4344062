// Box3: validation.
#include "marsupial/mission/box3.hpp"

#include "field_check.hpp"

namespace marsupial {

void Box3::Validate() const {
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

}  // namespace marsupial
