// What every subcommand shares: exit codes, the stop signal and flag parsing.
#pragma once

#include <string>

#include <CLI/CLI.hpp>
#include <Eigen/Core>

namespace marsupial::cli {

/// The CLI's exit statuses.
enum class ExitCode : int {
  kSuccess = 0,
  kExpectedFailure = 1,  ///< No path, diverged, targets missed, violations found.
  kBadInput = 2,
  kInterrupted = 130,  ///< SIGINT.
  kTerminated = 143,   ///< SIGTERM.
};

/// Output formats of commands that print results.
enum class OutputFormat { kText, kJson, kCsv };

/// Where a subcommand leaves its exit status once it has run.
struct CommandStatus {
  ExitCode code = ExitCode::kSuccess;
};

/// Installs SIGINT and SIGTERM handlers that only record the signal.
void InstallStopHandlers();
/// The signal received (SIGINT or SIGTERM), or 0.
int StopSignal();
/// True once SIGINT or SIGTERM has been received.
bool StopRequested();
/// The exit code for the signal received, kSuccess when none was.
ExitCode StopExitCode();

/// Parses a finite number given to `flag`; throws InputError naming the flag.
double ParseFinite(const std::string& flag, const std::string& text);
/// Parses "X,Y,Z" given to `flag`; throws InputError naming the flag.
Eigen::Vector3d ParseVector3(const std::string& flag, const std::string& text);
/// Parses text|json|csv given to `flag`; `allowed` lists the accepted names.
OutputFormat ParseFormat(const std::string& flag,
                         const std::string& text,
                         std::initializer_list<OutputFormat> allowed);

}  // namespace marsupial::cli
