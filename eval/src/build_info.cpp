// BuildInfo of this build: version and build type from CMake, the revision from git.
#include "marsupial/eval/build_info.hpp"

namespace marsupial::eval {
namespace internal {
extern const char* const kSourceRevision;
}  // namespace internal

BuildInfo CurrentBuild() {
  return {.version = MARSUPIAL_VERSION,
          .build_type = MARSUPIAL_BUILD_TYPE,
          .revision = internal::kSourceRevision};
}

}  // namespace marsupial::eval
