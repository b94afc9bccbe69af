// A run's observer (sim/run_observer.hpp) from a function, for the tests that watch one thing.
#pragma once
#include <functional>
#include <string>
#include <string_view>
#include <utility>

#include "sim/run_observer.hpp"

namespace osm::test {

// Every event of the run, to `f`.
struct OnRecord : sim::RunObserver {
  explicit OnRecord(std::function<void(const Traced&)> f) : to(std::move(f)) {}
  void record(const Traced& e) override { to(e); }
  std::function<void(const Traced&)> to;
};

// Every narrative line of the run, to `f`.
struct OnNarrate : sim::RunObserver {
  explicit OnNarrate(std::function<void(const std::string&)> f) : to(std::move(f)) {}
  void narrate(const std::string& line) override { to(line); }
  std::function<void(const std::string&)> to;
};

}  // namespace osm::test
