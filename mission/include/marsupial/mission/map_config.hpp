// MapConfig: which map a scenario runs on and how unknown space counts.
#pragma once

#include <string>
#include <string_view>

#include "marsupial/mission/enum_names.hpp"
#include "marsupial/mission/unknown_space.hpp"

namespace marsupial {

/// The map of a scenario. Relative file paths are resolved against the scenario file's folder
/// when it is read.
struct MapConfig {
  /// Octree file (.bt/.ot), "builtin:<name>" for a world built in code, or empty for flat
  /// ground at z = 0 without obstacles.
  std::string path{};
  /// Octree holding only the ground the UGV may drive on; empty: derived from `path`.
  std::string traversability_path{};
  /// Octree holding the map without its ground; empty: derived from `path`.
  std::string obstacles_path{};
  UnknownSpace unknown_space = UnknownSpace::kFree;  ///< How unobserved cells count.

  /// True when `path` names a built-in world ("builtin:<name>").
  bool IsBuiltin() const { return path.starts_with(kBuiltinPrefix); }
  /// The name after "builtin:" (empty unless IsBuiltin()).
  std::string BuiltinName() const {
    return IsBuiltin() ? path.substr(kBuiltinPrefix.size()) : std::string();
  }
  /// Throws InputError when "builtin:" has no name or a companion map is given without `path`.
  void Validate() const;
  bool operator==(const MapConfig&) const = default;

  static constexpr std::string_view kBuiltinPrefix = "builtin:";
};

template <class V>
void VisitFields(MapConfig& c, V&& v) {
  v("path", c.path);
  v("traversability", c.traversability_path);
  v("obstacles", c.obstacles_path);
  v("unknown_space", c.unknown_space);
}

}  // namespace marsupial
