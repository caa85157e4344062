// SimEvent: what a run's events.csv records, by name (docs/formats.md).
#pragma once

#include <array>
#include <string_view>
#include <utility>

#include "marsupial/mission/enum_names.hpp"

namespace marsupial::sim {

/// The events of a run. Contact events open and close an episode (it ends after 0.5 s without
/// the contact); the last four end the run with its status.
enum class SimEvent {
  kStart,
  kTakeoff,
  kAirborne,
  kLawStart,
  kLawPaused,
  kLawResumed,
  kWaypointReached,
  kWaypointMissed,
  kLiveTargetReached,
  kLiveTargetMissed,
  kCommandReceived,
  kCommandRejected,
  kLengthRaised,
  kLengthClamped,
  kGroundGap,
  kTetherContactBegin,
  kTetherContactEnd,
  kUavContactBegin,
  kUavContactEnd,
  kUgvContactBegin,
  kUgvContactEnd,
  kCompleted,
  kTimedOut,
  kDiverged,
  kInterrupted,
};

}  // namespace marsupial::sim

namespace marsupial {

template <>
struct EnumNames<sim::SimEvent> {
  using E = sim::SimEvent;
  static constexpr std::array<std::pair<E, std::string_view>, 25> kNames{{
      {E::kStart, "start"},
      {E::kTakeoff, "takeoff"},
      {E::kAirborne, "airborne"},
      {E::kLawStart, "law_start"},
      {E::kLawPaused, "law_paused"},
      {E::kLawResumed, "law_resumed"},
      {E::kWaypointReached, "waypoint_reached"},
      {E::kWaypointMissed, "waypoint_missed"},
      {E::kLiveTargetReached, "live_target_reached"},
      {E::kLiveTargetMissed, "live_target_missed"},
      {E::kCommandReceived, "command_received"},
      {E::kCommandRejected, "command_rejected"},
      {E::kLengthRaised, "length_raised"},
      {E::kLengthClamped, "length_clamped"},
      {E::kGroundGap, "ground_gap"},
      {E::kTetherContactBegin, "tether_contact_begin"},
      {E::kTetherContactEnd, "tether_contact_end"},
      {E::kUavContactBegin, "uav_contact_begin"},
      {E::kUavContactEnd, "uav_contact_end"},
      {E::kUgvContactBegin, "ugv_contact_begin"},
      {E::kUgvContactEnd, "ugv_contact_end"},
      {E::kCompleted, "completed"},
      {E::kTimedOut, "timed_out"},
      {E::kDiverged, "diverged"},
      {E::kInterrupted, "interrupted"},
  }};
};

}  // namespace marsupial
