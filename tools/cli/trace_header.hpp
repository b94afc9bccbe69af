// A trace file's first line, written by `osm run --trace` before the engine's records and not
// part of the trace hash: what made the trace — the scenario file (as named on the command
// line), its source hash, the seed and the build — so that `osm replay` can make it again.
//
//   {"trace":"osm","scenario":"scenarios/thesis/interaction1_explore.yaml",
//    "source":"7d6a428c0abdddd1","seed":240,"build":"c40df48 release g++ 12.2.0"}
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace osm::cli {

struct TraceHeader {
  std::string scenario;
  std::string source;  // the scenario file's FNV-1a hash, 16 hex digits (as in scenario.start)
  std::uint32_t seed = 0;
  std::string build;
};

// This program's build: its git description, build type and compiler.
std::string build_id();

std::string header_line(const TraceHeader& h);  // with its newline
// The header in `line`; nothing if the line is not one (a trace from before headers, a record).
std::optional<TraceHeader> parse_header(std::string_view line);

}  // namespace osm::cli
