// MapConfig: validation.
#include "marsupial/mission/map_config.hpp"

#include "marsupial/mission/input_error.hpp"

namespace marsupial {

void MapConfig::Validate() const {
  if (IsBuiltin() && BuiltinName().empty()) {
    throw InputError("path", path, "must name a world after \"builtin:\"");
  }
  if (path.empty() && !traversability_path.empty()) {
    throw InputError("traversability", traversability_path, "needs map.path");
  }
  if (path.empty() && !obstacles_path.empty()) {
    throw InputError("obstacles", obstacles_path, "needs map.path");
  }
  if (IsBuiltin() && !traversability_path.empty()) {
    throw InputError("traversability", traversability_path, "a built-in world has its own");
  }
  if (IsBuiltin() && !obstacles_path.empty()) {
    throw InputError("obstacles", obstacles_path, "a built-in world has its own");
  }
}

}  // namespace marsupial
