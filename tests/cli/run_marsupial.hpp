// RunShell, RunMarsupial: run a command line or the built `marsupial` executable and capture its
// output and exit status;
// ScratchDir: where a test writes its files.
#pragma once

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include <sys/wait.h>

namespace marsupial::testing {

// A scratch folder of the build tree for one test program, created when missing.
inline std::filesystem::path ScratchDir(const std::string& name) {
  const auto dir = std::filesystem::path(MARSUPIAL_BINARY_DIR) / "test_scratch" / name;
  std::filesystem::create_directories(dir);
  return dir;
}

struct ProcessResult {
  int status = -1;
  std::string out;  // stdout, with stderr appended when requested
};

// Runs a shell command line and captures its stdout and exit status.
inline ProcessResult RunShell(const std::string& command) {
  ProcessResult run;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return run;
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) run.out.append(buffer.data(), n);
  const int raw = pclose(pipe);
  run.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return run;
}

// Runs the built executable with `arguments`; stderr is captured into `out` or dropped.
inline ProcessResult RunMarsupial(const std::string& arguments, bool with_stderr = false) {
  return RunShell(std::string(MARSUPIAL_BINARY_DIR "/cli/marsupial ") + arguments +
                  (with_stderr ? " 2>&1" : " 2>/dev/null"));
}

}  // namespace marsupial::testing
