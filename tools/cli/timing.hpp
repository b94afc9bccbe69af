// Wall-clock timing for the benchmarks (never used inside the tick or in a test).
#pragma once
#include <algorithm>
#include <chrono>

namespace osm::cli {

using Clock = std::chrono::steady_clock;

inline double elapsed_ns(Clock::time_point since) {
  return std::chrono::duration<double, std::nano>(Clock::now() - since).count();
}

// Best of several repetitions: the least disturbed by the rest of the machine.
template <class F>
double best_of(int repetitions, F&& f) {
  double best = 1e300;
  for (int i = 0; i < repetitions; ++i) best = std::min(best, f());
  return best;
}

}  // namespace osm::cli
