// Fuzz target: any bytes as a mission file; bad input must end as InputError, nothing else.
#include <cstddef>
#include <cstdint>
#include <string>

#include "marsupial/mission/input_error.hpp"
#include "marsupial/mission/mission_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const marsupial::Mission mission = marsupial::ParseMission(text, "fuzz_mission.yaml");
    // What was read must write and read back.
    marsupial::ParseMission(marsupial::FormatMission(mission), "fuzz_mission_again.yaml");
  } catch (const marsupial::InputError&) {
  }
  return 0;
}
