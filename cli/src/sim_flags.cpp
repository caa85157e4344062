// SimFlags: parsing and the rule between --winch and --tracking.
#include "sim_flags.hpp"

#include <optional>

#include "marsupial/mission/input_error.hpp"

namespace marsupial::cli {
namespace {

template <class E>
E ParseEnum(const std::string& flag, const std::string& text) {
  const std::optional<E> value = EnumFromName<E>(text);
  if (!value) throw InputError(flag, text, EnumRule<E>());
  return *value;
}

}  // namespace

void ApplySimFlags(const SimFlags& flags, bool mission_has_times, SimConfig* sim) {
  if (!flags.tracking.empty())
    sim->tracking = ParseEnum<TrackingMode>("--tracking", flags.tracking);
  if (!flags.backend.empty()) sim->backend = ParseEnum<TetherBackend>("--backend", flags.backend);
  if (flags.winch.empty()) return;
  sim->winch_mode = ParseEnum<WinchMode>("--winch", flags.winch);
  const bool trajectory = sim->tracking == TrackingMode::kTrajectory ||
                          (sim->tracking == TrackingMode::kAuto && mission_has_times);
  if (trajectory) {
    throw InputError("--winch",
                     flags.winch,
                     "applies to waypoint tracking only (the trajectory's winch follows its time "
                     "law); add --tracking waypoints");
  }
}

}  // namespace marsupial::cli
