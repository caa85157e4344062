// Live commands as JSON lines, read without blocking from a file descriptor.
#include "marsupial/sim/live_command.hpp"

#include <cerrno>
#include <cmath>

#include <fcntl.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "marsupial/mission/input_error.hpp"

namespace marsupial::sim {
namespace {

template <int N>
Eigen::Matrix<double, N, 1> ReadPoint(const nlohmann::json& value,
                                      const char* key,
                                      const std::string& source,
                                      int line) {
  const std::string rule =
      N == 3 ? "must be [x, y, z] of finite numbers" : "must be [x, y] of finite numbers";
  if (!value.is_array() || value.size() != N) {
    throw InputError(source, line, key, value.dump(), rule);
  }
  Eigen::Matrix<double, N, 1> p;
  for (int i = 0; i < N; ++i) {
    if (!value[i].is_number() || !std::isfinite(value[i].get<double>())) {
      throw InputError(source, line, key, value.dump(), rule);
    }
    p[i] = value[i].get<double>();
  }
  return p;
}

}  // namespace

LiveCommand ParseLiveCommand(const std::string& line, const std::string& source, int line_number) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(line);
  } catch (const nlohmann::json::parse_error&) {
    throw InputError(source, line_number, "command", line, "must be one JSON object");
  }
  if (!j.is_object() || j.empty()) {
    throw InputError(
        source, line_number, "command", line, "must be an object with uav, ugv or tether");
  }
  LiveCommand command;
  for (const auto& [key, value] : j.items()) {
    if (key == "uav") {
      command.p_WA = ReadPoint<3>(value, "uav", source, line_number);
    } else if (key == "ugv") {
      command.p_WG = ReadPoint<2>(value, "ugv", source, line_number);
    } else if (key == "tether") {
      if (!value.is_number() || !std::isfinite(value.get<double>()) || value.get<double>() <= 0.0) {
        throw InputError(source, line_number, "tether", value.dump(), "must be a number > 0");
      }
      command.tether_length = value.get<double>();
    } else {
      throw InputError(source, line_number, key, value.dump(), "unknown key (uav, ugv, tether)");
    }
  }
  return command;
}

FdCommandSource::FdCommandSource(int fd, std::string source) : fd_(fd), source_(std::move(source)) {
  const int flags = fcntl(fd_, F_GETFL, 0);
  if (flags >= 0) fcntl(fd_, F_SETFL, flags | O_NONBLOCK);
}

CommandPoll FdCommandSource::Poll() {
  CommandPoll poll;
  if (closed_) return poll;
  char buffer[4096];
  for (;;) {
    const ssize_t n = read(fd_, buffer, sizeof(buffer));
    if (n > 0) {
      pending_.append(buffer, static_cast<std::size_t>(n));
      continue;
    }
    if (n == 0) closed_ = true;
    break;  // EAGAIN: nothing more now; other errors end the stream.
  }
  std::size_t start = 0;
  for (std::size_t end = pending_.find('\n'); end != std::string::npos;
       end = pending_.find('\n', start)) {
    std::string text = pending_.substr(start, end - start);
    start = end + 1;
    ++line_;
    if (text.find_first_not_of(" \t\r") == std::string::npos) continue;
    try {
      poll.commands.push_back(ParseLiveCommand(text, source_, line_));
    } catch (const InputError& e) {
      poll.errors.push_back(e.what());
    }
  }
  pending_.erase(0, start);
  return poll;
}

}  // namespace marsupial::sim
