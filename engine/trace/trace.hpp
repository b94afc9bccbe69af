// docs/architecture.md "Design rules", determinism: every externally visible event (process
// lifecycle, resource grants, history writes, schema changes; later HAL commands and speech) is one
// JSON Lines record with its tick:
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
#include <span>
#include <string>
#include <string_view>

#include "engine/base/time.hpp"
#include "engine/base/value.hpp"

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
  // One record under construction; it is written when the builder goes out of scope:
  //   trace.event(now, "schema.created").num("schema", id).str("type", "object");
  class Record {
   public:
    Record(const Record&) = delete;
    Record& operator=(const Record&) = delete;
    ~Record();

    Record& num(std::string_view key, std::int64_t v);
    Record& real(std::string_view key, double v);
    Record& flag(std::string_view key, bool v);
    Record& str(std::string_view key, std::string_view v);
    Record& value(std::string_view key, const Value& v);
    Record& ids(std::string_view key, std::span<const std::uint32_t> v);

   private:
    friend class Trace;
    explicit Record(Trace& trace) : trace_(trace) {}
    void key(std::string_view k);
    Trace& trace_;
  };

  Record event(Tick tick, std::string_view kind);

  // Where records go besides the hash: kept in memory (for tests, replay and reports) and/or
  // written to a file the caller owns.
  void keep_text(bool keep) { keep_text_ = keep; }
  void write_to(std::FILE* file) { file_ = file; }
  // Sees every record as written (the line, with its newline) — the scenario runner's narrative.
  void listen(std::function<void(std::string_view)> listener) { listener_ = std::move(listener); }

  std::uint64_t hash() const { return hash_; }
  std::uint64_t events() const { return events_; }
  std::uint64_t bytes() const { return bytes_; }  // of every record, written anywhere or not
  const std::string& text() const { return text_; }

 private:
  void commit();

  std::string line_;  // reused: building a record allocates nothing once warmed up
  std::string text_;
  std::FILE* file_ = nullptr;
  std::function<void(std::string_view)> listener_;
  bool keep_text_ = false;
  std::uint64_t hash_ = fnv1a64({});
  std::uint64_t events_ = 0;
  std::uint64_t bytes_ = 0;
};

}  // namespace osm
