// The choice of tether backend.
#include "tether_physics.hpp"

namespace marsupial::sim {

std::unique_ptr<TetherPhysics> MakeTetherPhysics(TetherBackend kind, const TetherInit& init) {
  switch (kind) {
    case TetherBackend::kOde:
      return MakeOdeTether(init);
    case TetherBackend::kExact:
      return MakeExactTether(init);
  }
  return nullptr;
}

}  // namespace marsupial::sim
