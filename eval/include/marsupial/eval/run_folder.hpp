// RunFolder: a run or `marsupial simulate` folder read back (files in docs/formats.md).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "marsupial/eval/recording.hpp"
#include "marsupial/eval/summary_file.hpp"
#include "marsupial/mission/mission.hpp"
#include "marsupial/mission/scenario.hpp"

namespace marsupial::eval {

/// The files of a run folder, read and validated.
struct RunFolder {
  std::filesystem::path dir;
  Scenario config;                     ///< config.yaml: the fully resolved scenario.
  Mission mission;                     ///< mission.yaml: the mission that was executed.
  std::optional<SummaryFile> summary;  ///< summary.json, when present.
  Recording recording;                 ///< uav.csv, ugv.csv, tether.csv, events.csv.
  /// What the reader passed over, one line each: a CSV's last row cut short by a stopped run.
  std::vector<std::string> notes;
};

/// Reads config.yaml, mission.yaml, summary.json (optional) and the four CSV files of `dir`.
/// Each tether frame gets the outlet position from the UGV row nearest in time. Throws InputError
/// naming the file (and line and column) for a missing or malformed file. A CSV whose last line
/// lacks its line end (a killed run) is read up to its last whole row, with a note.
RunFolder LoadRunFolder(const std::filesystem::path& dir);

}  // namespace marsupial::eval
