// Integer time for the deterministic tick loop (docs/architecture.md "Design rules").
// Ticks count scheduler cycles; SimTime counts simulated microseconds. Neither is ever a float.
#pragma once
#include <cstdint>

namespace osm {

using Tick = std::int64_t;
using SimTime = std::int64_t;  // microseconds of simulated time

constexpr SimTime milliseconds(std::int64_t ms) { return ms * 1000; }
constexpr SimTime seconds(std::int64_t s) { return s * 1000 * 1000; }

}  // namespace osm
