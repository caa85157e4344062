// SimStatus: how a run ended, by name in summary.json.
#pragma once

#include <array>
#include <string_view>
#include <utility>

#include "marsupial/mission/enum_names.hpp"

namespace marsupial::sim {

/// How a run ended (kRunning while it goes on).
enum class SimStatus { kRunning, kCompleted, kTimedOut, kDiverged, kInterrupted };

/// "running", "completed", "timed_out", "diverged", "interrupted".
std::string_view SimStatusName(SimStatus status);

}  // namespace marsupial::sim

namespace marsupial {

template <>
struct EnumNames<sim::SimStatus> {
  using E = sim::SimStatus;
  static constexpr std::array<std::pair<E, std::string_view>, 5> kNames{{
      {E::kRunning, "running"},
      {E::kCompleted, "completed"},
      {E::kTimedOut, "timed_out"},
      {E::kDiverged, "diverged"},
      {E::kInterrupted, "interrupted"},
  }};
};

}  // namespace marsupial
