// UnknownSpace: how cells never observed by a map's sensor count.
#pragma once

#include <array>
#include <string_view>
#include <utility>

#include "marsupial/mission/enum_names.hpp"

namespace marsupial {

/// How cells never observed by the map's sensor count for planning, checking and distance fields.
enum class UnknownSpace { kFree, kOccupied };

template <>
struct EnumNames<UnknownSpace> {
  static constexpr std::array<std::pair<UnknownSpace, std::string_view>, 2> kNames{{
      {UnknownSpace::kFree, "free"},
      {UnknownSpace::kOccupied, "occupied"},
  }};
};

}  // namespace marsupial
