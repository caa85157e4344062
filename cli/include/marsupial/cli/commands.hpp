// The subcommands of the marsupial executable, one source file each.
#pragma once

#include <CLI/CLI.hpp>

#include "marsupial/cli/command.hpp"

namespace marsupial::cli {

/// `marsupial catenary`: the tether hanging between two points.
void AddCatenaryCommand(CLI::App& app, CommandStatus& status);

/// `marsupial map`: map facts (`info`) and distances to occupied voxels (`distance`).
void AddMapCommand(CLI::App& app, CommandStatus& status);

/// `marsupial simulate`: a mission in the physics simulator, written to a run folder.
void AddSimulateCommand(CLI::App& app, CommandStatus& status);

/// `marsupial plan`: a tethered UGV + UAV plan for a scenario (plan.yaml, plan.json).
void AddPlanCommand(CLI::App& app, CommandStatus& status);

/// `marsupial campaign`: list, run-task, merge and run a campaign file's tasks.
void AddCampaignCommand(CLI::App& app, CommandStatus& status);

/// `marsupial verify`: a mission checked against the exact occupied voxels.
void AddVerifyCommand(CLI::App& app, CommandStatus& status);

/// `marsupial run`: plan, simulate, evaluate and report a scenario in one run folder.
void AddRunCommand(CLI::App& app, CommandStatus& status);

/// `marsupial evaluate`: a run folder's metrics.json and report.html, recomputed from its files.
void AddEvaluateCommand(CLI::App& app, CommandStatus& status);

}  // namespace marsupial::cli
