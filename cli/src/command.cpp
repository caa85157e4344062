// Exit codes, stop signals and flag parsing shared by the subcommands.
#include "marsupial/cli/command.hpp"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <system_error>
#include <vector>

#include <unistd.h>

#include "marsupial/mission/input_error.hpp"

namespace marsupial::cli {
namespace {

volatile std::sig_atomic_t g_stop_signal = 0;

extern "C" void RecordStopSignal(int signal) { g_stop_signal = signal; }

std::string Trim(const std::string& text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  const auto last = text.find_last_not_of(" \t");
  return text.substr(first, last - first + 1);
}

bool TryParseFinite(const std::string& raw, double& value) {
  const std::string text = Trim(raw);
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && errno != ERANGE && std::isfinite(value);
}

const char* FormatName(OutputFormat format) {
  switch (format) {
    case OutputFormat::kText:
      return "text";
    case OutputFormat::kJson:
      return "json";
    case OutputFormat::kCsv:
      return "csv";
  }
  return "";
}

}  // namespace

void InstallStopHandlers() {
  std::signal(SIGINT, RecordStopSignal);
  std::signal(SIGTERM, RecordStopSignal);
}

int StopSignal() { return g_stop_signal; }

bool StopRequested() { return g_stop_signal != 0; }

ExitCode StopExitCode() {
  if (g_stop_signal == SIGINT) return ExitCode::kInterrupted;
  if (g_stop_signal == SIGTERM) return ExitCode::kTerminated;
  return ExitCode::kSuccess;
}

double ParseFinite(const std::string& flag, const std::string& text) {
  double value = 0.0;
  if (!TryParseFinite(text, value)) throw InputError(flag, text, "must be a finite number");
  return value;
}

Eigen::Vector3d ParseVector3(const std::string& flag, const std::string& text) {
  std::vector<std::string> parts;
  std::string::size_type begin = 0;
  while (true) {
    const auto comma = text.find(',', begin);
    parts.push_back(text.substr(begin, comma - begin));
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  if (parts.size() != 3) throw InputError(flag, text, "must be three finite numbers X,Y,Z");
  for (int i = 0; i < 3; ++i) {
    if (!TryParseFinite(parts[i], p[i])) {
      throw InputError(flag, text, "must be three finite numbers X,Y,Z");
    }
  }
  return p;
}

int ParseCount(const std::string& flag, const std::string& text) {
  double value = 0.0;
  if (!TryParseFinite(text, value) || value < 0.0 || value > 1e9 || value != std::floor(value)) {
    throw InputError(flag, text, "must be a whole number >= 0");
  }
  return static_cast<int>(value);
}

void CheckOutputFolder(const std::string& flag, const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  const std::string shown = dir.string();
  if (shown.empty()) throw InputError(flag, "\"\"", "must name a folder");
  std::error_code ec;
  // The folder itself when it exists, else its nearest existing ancestor, must be a writable
  // folder.
  fs::path existing = fs::absolute(dir, ec).lexically_normal();
  while (!fs::exists(existing, ec) && existing.has_relative_path()) {
    existing = existing.parent_path();
  }
  if (!fs::is_directory(existing, ec)) {
    throw InputError(flag,
                     shown,
                     existing == fs::absolute(dir, ec).lexically_normal()
                         ? "is not a folder"
                         : "cannot be created: " + existing.string() + " is not a folder");
  }
  if (access(existing.c_str(), W_OK | X_OK) != 0) {
    throw InputError(
        flag,
        shown,
        "cannot be written: " + existing.string() + ": " + std::generic_category().message(errno));
  }
}

void CreateOutputFolder(const std::string& flag, const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(flag, dir.string(), "cannot be created: " + ec.message());
}

OutputFormat ParseFormat(const std::string& flag,
                         const std::string& text,
                         std::initializer_list<OutputFormat> allowed) {
  std::string names;
  for (const OutputFormat format : allowed) {
    if (text == FormatName(format)) return format;
    names += names.empty() ? "" : "|";
    names += FormatName(format);
  }
  throw InputError(flag, text, "must be one of " + names);
}

}  // namespace marsupial::cli
