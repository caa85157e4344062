// BuildInfo: which build of marsupial made a run folder.
#pragma once

#include <string>

namespace marsupial::eval {

/// The marsupial version, the CMake build type and the source revision of this build.
struct BuildInfo {
  std::string version;     ///< "0.1.0".
  std::string build_type;  ///< "Release", "RelWithDebInfo", ...
  /// The git commit of the sources ("<sha>", "<sha>-dirty" with uncommitted changes), or
  /// "unknown" when the sources were not a git checkout.
  std::string revision;
};

/// The build this library belongs to.
BuildInfo CurrentBuild();

}  // namespace marsupial::eval
