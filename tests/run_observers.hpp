// A run's observer (sim/run_observer.hpp) from a function, for the tests that watch one thing.
#pragma once
#include <functional>
#include <string>
#include <string_view>
#include <utility>

#include "sim/run_observer.hpp"

namespace osm::test {

// Every trace record of the run, to `f`.
struct OnRecord : sim::RunObserver {
  explicit OnRecord(std::function<void(std::string_view)> f) : to(std::move(f)) {}
  void record(std::string_view r) override { to(r); }
  std::function<void(std::string_view)> to;
};

// Every narrative line of the run, to `f`.
struct OnNarrate : sim::RunObserver {
  explicit OnNarrate(std::function<void(const std::string&)> f) : to(std::move(f)) {}
  void narrate(const std::string& line) override { to(line); }
  std::function<void(const std::string&)> to;
};

}  // namespace osm::test
