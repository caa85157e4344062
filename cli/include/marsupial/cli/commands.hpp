// The subcommands of the marsupial executable, one source file each.
#pragma once

#include <CLI/CLI.hpp>

#include "marsupial/cli/command.hpp"

namespace marsupial::cli {


}  // namespace marsupial::cli
