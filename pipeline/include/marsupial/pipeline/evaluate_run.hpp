// EvaluateRunFolder: a run folder evaluated in the world its config.yaml names.
#pragma once

#include <filesystem>

#include "marsupial/eval/evaluate.hpp"

namespace marsupial::pipeline {

/// Reads the run folder `dir`, builds its world with LoadWorld (none for a run without a map),
/// and evaluates it: metrics.json and report.html are written into it. Throws InputError for a
/// missing or malformed file.
eval::Evaluation EvaluateRunFolder(const std::filesystem::path& dir);

}  // namespace marsupial::pipeline
