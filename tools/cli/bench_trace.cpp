// `osm bench trace`: what a trace record costs to write and to read back, beside a JSON
// library writing the same record — the figure that keeps the writer (engine/trace/trace.cpp,
// inside every tick) hand-written while the reader (engine/trace/trace_reader.cpp) uses simdjson.
//
//  ns_per_record_written        engine/trace/trace.hpp's emit: a history.attribute event with a
//                               three-number vector, written, hashed and appended to a string
//  ns_per_record_nlohmann       the same record built as an nlohmann::json object and dumped
//  ns_per_record_read           TraceRecord::parse of that line, and its tick, kind and value
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "engine/trace/trace.hpp"
#include "engine/trace/trace_reader.hpp"
#include "tools/cli/commands.hpp"
#include "tools/cli/timing.hpp"

namespace osm::cli {
namespace {

constexpr const char* kUsage =
    "usage: osm bench trace [--json]\n"
    "\n"
    "Measures a trace record: written by the engine's writer, built and dumped by nlohmann-json\n"
    "(the JSON library the writer is compared with), and read back by the trace reader.\n"
    "  --json   print one JSON object instead of a table\n";

constexpr int kRecords = 200'000;

double written() {
  Trace t;
  std::string out;  // as the nlohmann figure, each line appended to a string
  t.listen([&out](const Traced& e) { out.append(e.record); });
  const Value location = Vector{0.4512, -0.1034, 0.0251};
  return best_of(3, [&] {
    out.clear();
    const auto start = Clock::now();
    for (int i = 0; i < kRecords; ++i) {
      t.emit(i, events::HistoryAttribute{
                    .schema = 9, .field = "location", .value = &location, .src = 31});
    }
    return elapsed_ns(start) / kRecords;
  });
}

double nlohmann_dump() {
  std::string out;
  const std::vector<double> location{0.4512, -0.1034, 0.0251};
  return best_of(3, [&] {
    out.clear();
    const auto start = Clock::now();
    for (int i = 0; i < kRecords; ++i) {
      nlohmann::ordered_json r;
      r["t"] = i;
      r["ev"] = "history.attribute";
      r["schema"] = 9;
      r["field"] = "location";
      r["value"] = location;
      r["src"] = 31;
      out += r.dump();
      out += '\n';
    }
    return elapsed_ns(start) / kRecords;
  });
}

double read() {
  const std::string line =
      "{\"t\":1175,\"ev\":\"history.attribute\",\"schema\":9,\"field\":\"location\","
      "\"value\":[0.4512,-0.1034,0.0251],\"src\":31}\n";
  std::size_t seen = 0;
  const double ns = best_of(3, [&] {
    const auto start = Clock::now();
    for (int i = 0; i < kRecords; ++i) {
      const auto r = TraceRecord::parse(line);
      seen += r && r->tick() == 1175 && r->kind() == "history.attribute" && r->raw("value");
    }
    return elapsed_ns(start) / kRecords;
  });
  return seen == 3 * static_cast<std::size_t>(kRecords) ? ns : -1;
}

}  // namespace

int bench_trace(std::span<const std::string_view> args) {
  bool json = false;
  if (const int status = parse_bench_args(args, "trace", kUsage, json); status >= 0) return status;
  const double w = written(), n = nlohmann_dump(), r = read();
  if (r < 0) {
    std::fputs("osm bench trace: the record read back was not the one written\n", stderr);
    return 1;
  }
  if (json) {
    std::printf(
        "{\"ns_per_record_written\":%.1f,\"ns_per_record_nlohmann\":%.1f,"
        "\"ns_per_record_read\":%.1f}\n",
        w, n, r);
  } else {
    std::printf("record written (engine)   %8.1f ns\n", w);
    std::printf("record written (nlohmann) %8.1f ns   (%.1fx the engine's)\n", n, n / w);
    std::printf("record read (simdjson)    %8.1f ns\n", r);
  }
  return 0;
}

}  // namespace osm::cli
