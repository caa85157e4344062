// RunFolder: a run or `marsupial simulate` folder read back (files in docs/formats.md).
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "marsupial/eval/recording.hpp"
#include "marsupial/maps/world.hpp"
#include "marsupial/mission/mission.hpp"
#include "marsupial/mission/scenario.hpp"

namespace marsupial::eval {

/// What summary.json says about a simulated run.
struct RunSummary {
  std::string status;             ///< "completed", "timed_out", "diverged", "interrupted".
  double sim_time_s = 0.0;        ///< [s].
  double wall_time_s = 0.0;       ///< [s].
  double real_time_factor = 0.0;  ///< Simulated over wall time.
  int targets_total = 0;
  int targets_reached = 0;
  std::string backend;  ///< "ode" or "exact".
  std::string message;  ///< Why it stopped when not completed.
};

/// The files of a run folder, read and validated.
struct RunFolder {
  std::filesystem::path dir;
  Scenario config;                    ///< config.yaml: the fully resolved scenario.
  Mission mission;                    ///< mission.yaml: the mission that was executed.
  std::optional<RunSummary> summary;  ///< summary.json, when present.
  Recording recording;                ///< uav.csv, ugv.csv, tether.csv, events.csv.
};

/// Reads config.yaml, mission.yaml, summary.json (optional) and the four CSV files of `dir`.
/// Each tether frame gets the outlet position from the UGV row nearest in time. Throws InputError
/// naming the file (and line and column) for a missing or malformed file.
RunFolder LoadRunFolder(const std::filesystem::path& dir);

/// The world a scenario runs in: its map (a file or "builtin:<name>") with the distance field
/// over its workspace; none for flat ground (an empty map path). Throws InputError for bad maps.
std::optional<maps::World> LoadScenarioWorld(const Scenario& scenario);

}  // namespace marsupial::eval
