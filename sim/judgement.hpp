// What judging a scenario run finds (thesis chapter 5: what each interaction must show), apart
// from the judge (judge.hpp) that finds it and the runner (scenario_run.hpp) that reports it:
// each expectation's result, what the hand touched first, and what fell off the table.
#pragma once
#include <string>

#include "sim/scenario.hpp"

namespace osm::sim {

struct ExpectationResult {
  const Expectation* expectation = nullptr;
  bool met = false;
  std::string observed;  // what was seen instead, or what met it
};

// An object the hand touched first (not touched before), and when.
struct Touch {
  std::string id;
  double at_s = 0;
};

// An object that fell off the table (came lower than the table top's underside), and when.
struct Fall {
  std::string id;
  double at_s = 0;
};

}  // namespace osm::sim
