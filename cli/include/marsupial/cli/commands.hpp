// The subcommands of the marsupial executable, one source file each.
#pragma once

#include <CLI/CLI.hpp>

#include "marsupial/cli/command.hpp"

namespace marsupial::cli {

/// `marsupial catenary`: the tether hanging between two points.
void AddCatenaryCommand(CLI::App& app, CommandStatus& status);

/// `marsupial simulate`: a mission in the physics simulator, written to a run folder.
void AddSimulateCommand(CLI::App& app, CommandStatus& status);

}  // namespace marsupial::cli
