// Fuzz target: any bytes as a scenario file; bad input must end as InputError, nothing else.
#include <cstddef>
#include <cstdint>
#include <string>

#include "marsupial/mission/input_error.hpp"
#include "marsupial/mission/scenario_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const marsupial::Scenario scenario = marsupial::ParseScenario(text, "fuzz/scenario.yaml");
    // What was read must write and read back.
    marsupial::ParseScenario(marsupial::FormatScenario(scenario), "fuzz/scenario_again.yaml");
  } catch (const marsupial::InputError&) {
  }
  return 0;
}
