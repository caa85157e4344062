// summary.json: how a simulation ended (docs/formats.md), written and read here only.
#pragma once

#include <filesystem>

#include "marsupial/eval/build_info.hpp"
#include "marsupial/mission/sim_config.hpp"
#include "marsupial/sim/simulation.hpp"

namespace marsupial::eval {

/// What summary.json holds.
struct SummaryFile {
  sim::SimSummary summary;
  WinchMode winch_mode = WinchMode::kRtta;
  BuildInfo build;  ///< The build that ran the simulation.
};

/// schema key of the files this build writes.
inline constexpr const char* kSummarySchema = "marsupial-summary/1";

/// Writes summary.json atomically (a whole file or none).
void WriteSummaryFile(const std::filesystem::path& path, const SummaryFile& file);

/// Reads summary.json; throws InputError naming the file and key for a file that is not JSON,
/// has another schema, or a missing or mistyped key or an unknown status or backend name.
SummaryFile ReadSummaryFile(const std::filesystem::path& path);

}  // namespace marsupial::eval
