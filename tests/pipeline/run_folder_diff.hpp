// RunFolderDifferences: two run folders compared file by file, byte for byte, with the values of
// the wall-clock fields masked by key.
#pragma once

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace marsupial::testing {

// The JSON keys (summary.json, metrics.json, plan.json) whose values are wall-clock measurements.
inline constexpr std::array<std::string_view, 6> kWallClockKeys = {"wall_time",
                                                                   "real_time_factor",
                                                                   "time_to_first_solution_s",
                                                                   "planning_time_s",
                                                                   "optimization_time_s",
                                                                   "world_build_time_s"};
// report.html's `subtitle` key ends with the real-time factor after this text.
inline constexpr std::string_view kSubtitleKey = "\"subtitle\":\"";
inline constexpr std::string_view kRealTimeFactorText = ", real-time factor ";
inline constexpr std::string_view kMasked = "<wall clock>";

inline std::string ReadBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The end of the JSON value starting at `at`: a flat object or a scalar.
inline std::size_t JsonValueEnd(const std::string& text, std::size_t at) {
  if (at < text.size() && text[at] == '{') {
    const std::size_t close = text.find('}', at);
    return close == std::string::npos ? text.size() : close + 1;
  }
  const std::size_t end = text.find_first_of(",}]\n", at);
  return end == std::string::npos ? text.size() : end;
}

// Replaces the value of every `"key":` in kWallClockKeys, and the number after
// kRealTimeFactorText in a `subtitle`, by kMasked.
inline std::string MaskWallClock(std::string text) {
  for (const std::string_view key : kWallClockKeys) {
    const std::string quoted = "\"" + std::string(key) + "\":";
    for (std::size_t at = text.find(quoted); at != std::string::npos;
         at = text.find(quoted, at + 1)) {
      std::size_t value = at + quoted.size();
      while (value < text.size() && text[value] == ' ') ++value;
      text.replace(value, JsonValueEnd(text, value) - value, kMasked);
    }
  }
  for (std::size_t at = text.find(kSubtitleKey); at != std::string::npos;
       at = text.find(kSubtitleKey, at + 1)) {
    const std::size_t close = text.find('"', at + kSubtitleKey.size());
    const std::size_t factor = text.find(kRealTimeFactorText, at);
    if (factor == std::string::npos || factor > close) continue;
    const std::size_t number = factor + kRealTimeFactorText.size();
    text.replace(number, close - number, kMasked);
  }
  return text;
}

inline std::set<std::string> FileNames(const std::filesystem::path& dir) {
  std::set<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    names.insert(entry.path().filename().string());
  }
  return names;
}

// One line per difference: a file in one folder only, or a file whose masked bytes differ (with
// the first differing offset and the text there).
inline std::vector<std::string> RunFolderDifferences(const std::filesystem::path& a,
                                                     const std::filesystem::path& b) {
  std::vector<std::string> differences;
  const std::set<std::string> names_a = FileNames(a);
  const std::set<std::string> names_b = FileNames(b);
  std::set<std::string> all = names_a;
  all.insert(names_b.begin(), names_b.end());
  for (const std::string& name : all) {
    if (!names_a.contains(name) || !names_b.contains(name)) {
      differences.push_back(name + ": in one folder only");
      continue;
    }
    const std::string text_a = MaskWallClock(ReadBytes(a / name));
    const std::string text_b = MaskWallClock(ReadBytes(b / name));
    if (text_a == text_b) continue;
    const auto [at_a, at_b] =
        std::mismatch(text_a.begin(), text_a.end(), text_b.begin(), text_b.end());
    const auto offset = static_cast<std::size_t>(at_a - text_a.begin());
    const std::size_t from = offset < 40 ? 0 : offset - 40;
    differences.push_back(name + ": differs at byte " + std::to_string(offset) + ": '" +
                          text_a.substr(from, 80) + "' vs '" + text_b.substr(from, 80) + "'");
  }
  return differences;
}

}  // namespace marsupial::testing
