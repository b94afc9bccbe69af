// libFuzzer target: any bytes as a trace line (engine/trace/trace_reader.hpp), a trace header
// (tools/cli/trace_header.hpp) and a golden digest (sim/trace_digest.hpp): read or refused, never
// a crash; a record read back gives the same values when read again.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "engine/trace/trace_reader.hpp"
#include "sim/trace_digest.hpp"
#include "tools/cli/trace_header.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  if (const auto r = osm::TraceRecord::parse(text)) {
    (void)r->tick();
    (void)r->kind();
    (void)r->text("value");
  }
  if (const auto h = osm::cli::parse_header(text)) {
    const auto again = osm::cli::parse_header(osm::cli::header_line(*h));
    if (!again || again->scenario != h->scenario || again->seed != h->seed) __builtin_trap();
  }
  try {
    osm::sim::parse_digest(text, "fuzz.golden");
  } catch (const std::runtime_error&) {
  }
  return 0;
}
