// Fuzz target: a run folder's files from one input, cut at lines "%%" in the order config.yaml,
// mission.yaml, uav.csv, ugv.csv, tether.csv, events.csv, summary.json (absent files stay absent);
// bad input must end as InputError.
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "marsupial/eval/run_folder.hpp"
#include "marsupial/mission/input_error.hpp"

namespace {

const std::filesystem::path& Folder() {
  static const std::filesystem::path dir = [] {
    std::string pattern = (std::filesystem::temp_directory_path() / "fuzz_run_XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) std::abort();
    return std::filesystem::path(pattern);
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static constexpr std::array<const char*, 7> kFiles = {"config.yaml",
                                                        "mission.yaml",
                                                        "uav.csv",
                                                        "ugv.csv",
                                                        "tether.csv",
                                                        "events.csv",
                                                        "summary.json"};
  const std::string input(reinterpret_cast<const char*>(data), size);
  const std::filesystem::path& dir = Folder();
  std::size_t at = 0;
  for (const char* name : kFiles) {
    std::filesystem::remove(dir / name);
    if (at > input.size()) continue;
    const std::size_t cut = input.find("\n%%\n", at);
    const std::size_t end = cut == std::string::npos ? input.size() : cut + 1;
    std::ofstream(dir / name, std::ios::binary) << input.substr(at, end - at);
    at = cut == std::string::npos ? input.size() + 1 : cut + 4;
  }
  try {
    marsupial::eval::LoadRunFolder(dir);
  } catch (const marsupial::InputError&) {
  }
  return 0;
}
