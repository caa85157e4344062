// Live commands: destination points and a tether length sent while a run goes on (JSON lines).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace marsupial::sim {

/// One command; absent fields keep the current target.
struct LiveCommand {
  std::optional<Eigen::Vector3d> p_WA;  ///< UAV destination [m].
  std::optional<Eigen::Vector2d> p_WG;  ///< UGV destination [m].
  std::optional<double> tether_length;  ///< Winch target [m], > 0.
};

/// Parses one line `{"uav":[x,y,z], "ugv":[x,y], "tether": L}` (any subset, at least one);
/// throws InputError (source `source`, line `line`) for bad JSON, unknown keys or bad values.
LiveCommand ParseLiveCommand(const std::string& line, const std::string& source, int line_number);

/// What one poll of a command source brought.
struct CommandPoll {
  std::vector<LiveCommand> commands;  ///< Complete commands since the last poll, in order.
  std::vector<std::string> errors;    ///< Messages of lines that could not be parsed.
};

/// Where live commands come from; polled without blocking.
class CommandSource {
 public:
  virtual ~CommandSource() = default;
  virtual CommandPoll Poll() = 0;
};

/// Reads JSON lines from a file descriptor (stdin, or a named pipe opened for reading) without
/// blocking; bad lines are skipped and reported in the poll's errors.
class FdCommandSource final : public CommandSource {
 public:
  /// Takes `fd` (not owned, left open); `source` names it in errors.
  FdCommandSource(int fd, std::string source);
  CommandPoll Poll() override;

 private:
  int fd_ = -1;
  std::string source_;
  std::string pending_;
  int line_ = 0;
  bool closed_ = false;
};

}  // namespace marsupial::sim
