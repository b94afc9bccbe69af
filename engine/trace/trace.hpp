// docs/architecture.md "Design rules", determinism: every event of the stream (engine/trace/
// events.hpp: process lifecycle, resource grants, history writes, schema and plan changes, speech)
// is one JSON Lines record with its tick:
//
//   {"t":12,"ev":"process.finished","pid":7,"ok":false,"reason":"lost resource arm"}
//
// Numbers are printed in their shortest round-trip form, fields in the order written, so the
// same run gives the same bytes. The trace hash (FNV-1a, 64 bit, over every byte written) is the
// regression oracle. Written by hand, not through a JSON library: it runs inside every tick,
// allocates nothing once warm, and `osm bench trace` measures a history record at 430 ns here
// against 839 ns for nlohmann-json building and dumping the same (debugoptimized, this machine;
// reading records back is engine/trace/trace_reader's, through simdjson).
#pragma once
#include <cstdint>
#include <cstdio>
#include <functional>
#include <string>
#include <string_view>

#include "engine/base/time.hpp"
#include "engine/base/value.hpp"
#include "engine/trace/events.hpp"

namespace osm {

std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t state = 0xcbf29ce484222325ULL);
// A 64-bit hash as the traces and digests write it: 16 lowercase hex digits.
std::string hex64(std::uint64_t v);

// Appends `text` to `out` as a JSON string literal.
void append_json_string(std::string& out, std::string_view text);
// Appends `value` as JSON: null, true/false, a number, an array of numbers or a string.
void append_json_value(std::string& out, const Value& value);

class Trace {
 public:
  // Writes `event` as one record and hands it, with the record, to the listener:
  //   trace.emit(now, events::SchemaCreated{.schema = id, .type = "object", .by = pid});
  void emit(Tick tick, const TraceEvent& event);

  // Where records go besides the hash: kept in memory (for tests, replay and reports) and/or
  // written to a file the caller owns.
  void keep_text(bool keep) { keep_text_ = keep; }
  void write_to(std::FILE* file) { file_ = file; }
  // Sees every event as it is written — the scenario runner's observers.
  void listen(std::function<void(const Traced&)> listener) { listener_ = std::move(listener); }

  std::uint64_t hash() const { return hash_; }
  std::uint64_t events() const { return events_; }
  std::uint64_t bytes() const { return bytes_; }  // of every record, written anywhere or not
  const std::string& text() const { return text_; }

 private:
  std::string line_;  // reused: writing a record allocates nothing once warmed up
  std::string text_;
  std::FILE* file_ = nullptr;
  std::function<void(const Traced&)> listener_;
  bool keep_text_ = false;
  std::uint64_t hash_ = fnv1a64({});
  std::uint64_t events_ = 0;
  std::uint64_t bytes_ = 0;
};

}  // namespace osm
