// libFuzzer target: any bytes as a scenario file (sim/scenario.hpp): a scenario, or a
// ScenarioError naming the file, line and field, never a crash and never another exception.
#include <cstddef>
#include <cstdint>
#include <string>

#include "sim/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    osm::sim::parse_scenario(std::string(reinterpret_cast<const char*>(data), size),
                             "/nonexistent/fuzz.yaml");
  } catch (const osm::sim::ScenarioError& e) {
    if (std::string(e.what()).rfind("/nonexistent/fuzz.yaml", 0) != 0) __builtin_trap();
  }
  return 0;
}
