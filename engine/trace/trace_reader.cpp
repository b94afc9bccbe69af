// Reading a trace record back — see trace_reader.hpp. The JSON is read by simdjson's On-Demand
// parser (Debian's libsimdjson), which gives each value's text as written.
#include "engine/trace/trace_reader.hpp"

#include <simdjson.h>

#include <algorithm>
#include <charconv>

namespace osm {
namespace {

namespace od = simdjson::ondemand;

// One parser a thread for records, one for the arrays in them: each keeps its buffers.
od::parser& parser(int which = 0) {
  thread_local od::parser p[2];
  return p[which];
}

std::string_view trim(std::string_view s) {
  while (!s.empty() &&
         (s.back() == ' ' || s.back() == '\n' || s.back() == '\r' || s.back() == '\t'))
    s.remove_suffix(1);
  return s;
}

bool flat_value(od::value v, std::string_view& raw, bool in_array);

// Whether the whole document has been read (nothing follows the value).
bool at_end(od::document& doc) { return doc.current_location().error() == simdjson::OUT_OF_BOUNDS; }

// A key as written, from its first character to its closing quote (not included).
std::string_view key_text(const char* from, const char* end) {
  const char* p = from;
  while (p < end && *p != '"') p += *p == '\\' ? 2 : 1;
  return {from, static_cast<std::size_t>(std::min(p, end) - from)};
}

// An array whose elements are all scalars, read from its own text.
bool flat_array(std::string_view text) {
  const simdjson::padded_string copy(text);
  od::document doc;
  od::array a;
  if (parser(1).iterate(copy).get(doc) || doc.get_array().get(a)) return false;
  for (auto element : a) {
    od::value e;
    std::string_view ignored;
    if (element.get(e) || !flat_value(e, ignored, true)) return false;
  }
  return at_end(doc);
}

// Whether `v` is a scalar (or, outside an array, a flat array of scalars), its text as
// written in `raw`.
bool flat_value(od::value v, std::string_view& raw, bool in_array) {
  od::json_type type;
  if (v.type().get(type)) return false;
  if (type == od::json_type::object) return false;
  if (type == od::json_type::array) {
    od::array a;
    if (in_array || v.get_array().get(a) || a.raw_json().get(raw)) return false;
    raw = trim(raw);
    return flat_array(raw);
  }
  raw = trim(v.raw_json_token());
  std::string_view text;
  od::number number;
  bool flag = false;
  switch (type) {
    case od::json_type::string: return !v.get_string().get(text);
    case od::json_type::number: return !v.get_number().get(number);
    case od::json_type::boolean: return !v.get_bool().get(flag);
    case od::json_type::null: return !v.is_null().get(flag) && flag;
    default: return false;
  }
}

}  // namespace

std::optional<std::string> json_string(std::string_view literal) {
  const simdjson::padded_string copy(literal);
  od::document doc;
  std::string_view decoded;
  if (parser().iterate(copy).get(doc) || doc.get_string().get(decoded) || !at_end(doc)) {
    return std::nullopt;
  }
  return std::string(decoded);
}

std::optional<TraceRecord> TraceRecord::parse(std::string_view line) {
  const simdjson::padded_string copy(line);
  // The views point into `line`, at the same places as into the copy.
  const auto in_line = [&](std::string_view v) {
    return line.substr(static_cast<std::size_t>(v.data() - copy.data()), v.size());
  };
  TraceRecord r;
  od::document doc;
  od::object object;
  if (parser().iterate(copy).get(doc) || doc.get_object().get(object)) return std::nullopt;
  for (auto field : object) {
    std::string_view raw;
    od::value value;
    if (field.error()) return std::nullopt;
    const std::string_view key = key_text(field.key().raw(), copy.data() + copy.size());
    if (field.value().get(value) || !flat_value(value, raw, false)) return std::nullopt;
    r.fields_.push_back({in_line(key), in_line(raw)});
  }
  if (!at_end(doc)) return std::nullopt;
  return r;
}

std::optional<std::string_view> TraceRecord::raw(std::string_view key) const {
  for (const Field& f : fields_) {
    if (f.key == key) return f.value;
  }
  return std::nullopt;
}

std::optional<std::string> TraceRecord::text(std::string_view key) const {
  const auto v = raw(key);
  return v ? json_string(*v) : std::nullopt;
}

std::optional<std::int64_t> TraceRecord::integer(std::string_view key) const {
  const auto v = raw(key);
  if (!v) return std::nullopt;
  std::int64_t n = 0;
  const auto [p, ec] = std::from_chars(v->data(), v->data() + v->size(), n);
  if (ec != std::errc() || p != v->data() + v->size()) return std::nullopt;
  return n;
}

std::string_view TraceRecord::kind() const {
  const auto v = raw("ev");
  return v && v->size() >= 2 ? v->substr(1, v->size() - 2) : std::string_view{};
}

}  // namespace osm
