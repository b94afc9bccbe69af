// What the tests share for the scenario loader's refusals: the message a scenario text is
// refused with (loaded as "bad.yaml"), or "(accepted)".
#pragma once
#include <string>

#include "sim/scenario.hpp"

namespace osm::test {

inline std::string error_of(const std::string& yaml) {
  try {
    sim::parse_scenario(yaml, "bad.yaml");
  } catch (const sim::ScenarioError& e) {
    return e.what();
  }
  return "(accepted)";
}

}  // namespace osm::test
