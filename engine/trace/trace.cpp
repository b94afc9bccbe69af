// The event trace and the events' fields — see trace.hpp and events.hpp.
#include "engine/trace/trace.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <iterator>

#include "engine/base/utf8.hpp"

namespace osm {

std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t state) {
  for (unsigned char c : bytes) {
    state ^= c;
    state *= 0x100000001b3ULL;
  }
  return state;
}

std::string hex64(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

void append_json_string(std::string& out, std::string_view text) {
  static constexpr char kHex[] = "0123456789abcdef";
  out.push_back('"');
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 0x80) {  // well-formed UTF-8 as it is; a byte that is not, U+FFFD (valid JSON)
      char32_t cp = 0;
      const std::size_t n = utf8_sequence(text, i, cp);
      if (n == 0) {
        out += "\\ufffd";
      } else {
        out.append(text.substr(i, n));
        i += n - 1;
      }
      continue;
    }
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (c < 0x20) {
          out += "\\u00";
          out.push_back(kHex[c >> 4]);
          out.push_back(kHex[c & 0xf]);
        } else {
          out.push_back(static_cast<char>(c));
        }
    }
  }
  out.push_back('"');
}

namespace {

void append_number(std::string& out, double v) {
  if (!std::isfinite(v)) {  // JSON has no NaN or infinity: keep them readable as strings
    out += std::isnan(v) ? "\"nan\"" : (v > 0 ? "\"inf\"" : "\"-inf\"");
    return;
  }
  char buf[32];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, end);
}

void append_integer(std::string& out, std::int64_t v) {
  char buf[24];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, end);
}

}  // namespace

void append_json_value(std::string& out, const Value& value) {
  struct Visitor {
    std::string& out;
    void operator()(std::monostate) const { out += "null"; }
    void operator()(bool b) const { out += b ? "true" : "false"; }
    void operator()(double d) const { append_number(out, d); }
    void operator()(const Vector& v) const {
      out.push_back('[');
      for (std::size_t i = 0; i < v.size(); ++i) {
        if (i) out.push_back(',');
        append_number(out, v[i]);
      }
      out.push_back(']');
    }
    void operator()(const std::string& s) const { append_json_string(out, s); }
  };
  std::visit(Visitor{out}, value);
}

void FieldWriter::key(std::string_view k) {
  out_.push_back(',');
  append_json_string(out_, k);
  out_.push_back(':');
}

FieldWriter& FieldWriter::num(std::string_view k, std::int64_t v) {
  key(k);
  append_integer(out_, v);
  return *this;
}

FieldWriter& FieldWriter::real(std::string_view k, double v) {
  key(k);
  append_number(out_, v);
  return *this;
}

FieldWriter& FieldWriter::flag(std::string_view k, bool v) {
  key(k);
  out_ += v ? "true" : "false";
  return *this;
}

FieldWriter& FieldWriter::str(std::string_view k, std::string_view v) {
  key(k);
  append_json_string(out_, v);
  return *this;
}

FieldWriter& FieldWriter::value(std::string_view k, const Value& v) {
  key(k);
  append_json_value(out_, v);
  return *this;
}

FieldWriter& FieldWriter::ids(std::string_view k, std::span<const std::uint32_t> v) {
  key(k);
  out_.push_back('[');
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i) out_.push_back(',');
    append_integer(out_, v[i]);
  }
  out_.push_back(']');
  return *this;
}

FieldWriter& FieldWriter::hash(std::string_view k, std::uint64_t v) { return str(k, hex64(v)); }

std::string_view name(EventKind kind) {
  static constexpr std::string_view kNames[] = {
      "process.created",   "process.rebound",   "process.activated", "process.resumed",
      "process.suspended", "process.finished",  "resource.granted",  "resource.lost",
      "resource.released", "history.attribute", "history.outcome",   "schema.created",
      "schema.deleted",    "schema.merged",     "schema.resolved",   "parameter.set",
      "plan.supported",    "plan.attached",     "plan.discarded",    "plan.overtime",
      "plan.unplannable",  "plan.root_ended",   "scenario.start",    "scenario.event",
      "scenario.end",      "speech.recognized", "speech.out"};
  static_assert(std::size(kNames) == std::variant_size_v<TraceEvent>);
  return kNames[static_cast<std::size_t>(kind)];
}

std::string fields_text(const TraceEvent& e) {
  std::string out;
  FieldWriter w(out);
  std::visit([&](const auto& ev) { ev.fields(w); }, e);
  if (!out.empty()) out.erase(0, 1);  // the first field's comma
  return out;
}

void Trace::emit(Tick tick, const TraceEvent& event) {
  line_.clear();
  line_ += "{\"t\":";
  append_integer(line_, tick);
  line_ += ",\"ev\":";
  append_json_string(line_, name(kind_of(event)));
  FieldWriter w(line_);
  std::visit([&](const auto& ev) { ev.fields(w); }, event);
  line_ += "}\n";
  hash_ = fnv1a64(line_, hash_);
  ++events_;
  bytes_ += line_.size();
  if (keep_text_) text_ += line_;
  if (file_ != nullptr) std::fwrite(line_.data(), 1, line_.size(), file_);
  if (listener_) listener_(Traced{tick, event, line_});
}

}  // namespace osm
