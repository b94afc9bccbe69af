// A trace file's header line — see trace_header.hpp.
#include "tools/cli/trace_header.hpp"

#include "engine/trace/trace.hpp"
#include "engine/trace/trace_reader.hpp"
#include "tools/cli/build_id.hpp"

namespace osm::cli {

std::string build_id() { return std::string(OSM_BUILD_ID) + " " + OSM_BUILD_FLAVOUR; }

std::string header_line(const TraceHeader& h) {
  std::string out = "{\"trace\":\"osm\",\"scenario\":";
  append_json_string(out, h.scenario);
  out += ",\"source\":";
  append_json_string(out, h.source);
  out += ",\"seed\":" + std::to_string(h.seed) + ",\"build\":";
  append_json_string(out, h.build);
  out += "}\n";
  return out;
}

std::optional<TraceHeader> parse_header(std::string_view line) {
  const auto r = TraceRecord::parse(line);
  if (!r || r->text("trace") != "osm") return std::nullopt;
  const auto scenario = r->text("scenario"), source = r->text("source"), build = r->text("build");
  const auto seed = r->integer("seed");
  if (!scenario || !source || !build || !seed || *seed < 0 || *seed > 0xffffffffLL) {
    return std::nullopt;
  }
  return TraceHeader{*scenario, *source, static_cast<std::uint32_t>(*seed), *build};
}

}  // namespace osm::cli
