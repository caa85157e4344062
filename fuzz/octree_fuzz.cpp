// Fuzz target: any bytes as an OctoMap .bt/.ot file; bad input must end as InputError.
#include <cstddef>
#include <cstdint>
#include <string>

#include "marsupial/maps/occupancy_map.hpp"
#include "marsupial/mission/input_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  try {
    const marsupial::maps::OccupancyMap map =
        marsupial::maps::OccupancyMap::FromBytes(bytes, "fuzz.bt");
    map.Info();
  } catch (const marsupial::InputError&) {
  }
  return 0;
}
