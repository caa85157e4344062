// What every subcommand shares: exit codes, the stop signal and flag parsing.
#pragma once

#include <filesystem>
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
/// Parses a whole number >= 0 given to `flag`; throws InputError naming the flag.
int ParseCount(const std::string& flag, const std::string& text);

/// Checks, before any work, that the output folder `dir` given to `flag` is a folder or can be
/// created as one and that it can be written to; creates nothing. Throws InputError naming the
/// flag otherwise.
void CheckOutputFolder(const std::string& flag, const std::filesystem::path& dir);
/// Creates the output folder `dir` (checked by CheckOutputFolder); throws InputError naming the
/// flag when it cannot be created.
void CreateOutputFolder(const std::string& flag, const std::filesystem::path& dir);

/// Parses text|json|csv given to `flag`; `allowed` lists the accepted names.
OutputFormat ParseFormat(const std::string& flag,
                         const std::string& text,
                         std::initializer_list<OutputFormat> allowed);

}  // namespace marsupial::cli
