// docs/architecture.md "Design rules", determinism: reading back what engine/trace/trace.hpp writes
// — one record, a flat JSON object whose values are numbers, strings, true/false/null or arrays of
// those — for replay, golden digests and reports. Values are kept as the JSON text written (a
// report embeds them as they are); `text` and `integer` decode the two kinds tools look into.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace osm {

class TraceRecord {
 public:
  // The record in `line` (a trailing newline allowed); nothing if it is not one flat JSON object.
  // The record's views point into `line`.
  static std::optional<TraceRecord> parse(std::string_view line);

  // The value of `key` as written (`"okay"`, `12`, `[1,2]`), if the record has it.
  std::optional<std::string_view> raw(std::string_view key) const;
  std::optional<std::string> text(std::string_view key) const;  // a string value, decoded
  std::optional<std::int64_t> integer(std::string_view key) const;
  // The tick ("t") and kind ("ev") every engine record starts with: -1 and "" if absent.
  std::int64_t tick() const { return integer("t").value_or(-1); }
  std::string_view kind() const;

  struct Field {
    std::string_view key, value;  // the value as written
  };
  // Every field, in the order written.
  const std::vector<Field>& fields() const { return fields_; }

 private:
  std::vector<Field> fields_;
};

// Decodes a JSON string literal (with its quotes); nothing if it is not one.
std::optional<std::string> json_string(std::string_view literal);

}  // namespace osm
