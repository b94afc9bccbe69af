// Reading a trace record back — see trace_reader.hpp.
#include "engine/trace_reader.hpp"

#include <cctype>
#include <charconv>

namespace osm {
namespace {

bool space(char c) { return c == ' ' || c == '\n' || c == '\r' || c == '\t'; }

// The end of the string literal starting at `i` (its opening quote), past the closing quote.
std::optional<std::size_t> string_end(std::string_view s, std::size_t i) {
  for (++i; i < s.size(); ++i) {
    if (s[i] == '\\') {
      ++i;
    } else if (s[i] == '"') {
      return i + 1;
    } else if (static_cast<unsigned char>(s[i]) < 0x20) {
      return std::nullopt;
    }
  }
  return std::nullopt;
}

// The end of the scalar (number, true, false, null) or string starting at `i`.
std::optional<std::size_t> scalar_end(std::string_view s, std::size_t i) {
  if (i >= s.size()) return std::nullopt;
  if (s[i] == '"') return string_end(s, i);
  const std::size_t from = i;
  while (i < s.size() && (std::isalnum(static_cast<unsigned char>(s[i])) || s[i] == '-' ||
                          s[i] == '+' || s[i] == '.')) {
    ++i;
  }
  if (i == from) return std::nullopt;
  return i;
}

std::optional<std::size_t> value_end(std::string_view s, std::size_t i) {
  if (i >= s.size() || s[i] != '[') return scalar_end(s, i);
  ++i;
  for (;;) {
    while (i < s.size() && space(s[i])) ++i;
    if (i < s.size() && s[i] == ']') return i + 1;
    const auto end = scalar_end(s, i);
    if (!end) return std::nullopt;
    i = *end;
    while (i < s.size() && space(s[i])) ++i;
    if (i < s.size() && s[i] == ',') {
      ++i;
    } else if (i >= s.size() || s[i] != ']') {
      return std::nullopt;
    }
  }
}

}  // namespace

std::optional<std::string> json_string(std::string_view s) {
  if (s.size() < 2 || s.front() != '"' || string_end(s, 0) != s.size()) return std::nullopt;
  std::string out;
  for (std::size_t i = 1; i + 1 < s.size(); ++i) {
    if (s[i] != '\\') {
      out += s[i];
      continue;
    }
    switch (s[++i]) {
      case 'n': out += '\n'; break;
      case 't': out += '\t'; break;
      case 'r': out += '\r'; break;
      case 'b': out += '\b'; break;
      case 'f': out += '\f'; break;
      case '"': case '\\': case '/': out += s[i]; break;
      case 'u': {
        unsigned code = 0;
        if (i + 4 >= s.size()) return std::nullopt;
        const auto [p, ec] = std::from_chars(s.data() + i + 1, s.data() + i + 5, code, 16);
        if (ec != std::errc() || p != s.data() + i + 5) return std::nullopt;
        if (code < 0x80) {
          out += static_cast<char>(code);
        } else if (code < 0x800) {
          out += static_cast<char>(0xc0 | (code >> 6));
          out += static_cast<char>(0x80 | (code & 0x3f));
        } else {
          out += static_cast<char>(0xe0 | (code >> 12));
          out += static_cast<char>(0x80 | ((code >> 6) & 0x3f));
          out += static_cast<char>(0x80 | (code & 0x3f));
        }
        i += 4;
        break;
      }
      default: return std::nullopt;
    }
  }
  return out;
}

std::optional<TraceRecord> TraceRecord::parse(std::string_view s) {
  TraceRecord r;
  std::size_t i = 0;
  while (i < s.size() && space(s[i])) ++i;
  if (i >= s.size() || s[i++] != '{') return std::nullopt;
  for (;;) {
    while (i < s.size() && space(s[i])) ++i;
    if (i < s.size() && s[i] == '}' && r.fields_.empty()) break;
    if (i >= s.size() || s[i] != '"') return std::nullopt;
    const auto key_end = string_end(s, i);
    if (!key_end) return std::nullopt;
    const std::string_view key = s.substr(i + 1, *key_end - i - 2);
    i = *key_end;
    while (i < s.size() && space(s[i])) ++i;
    if (i >= s.size() || s[i++] != ':') return std::nullopt;
    while (i < s.size() && space(s[i])) ++i;
    const auto end = value_end(s, i);
    if (!end) return std::nullopt;
    r.fields_.push_back({key, s.substr(i, *end - i)});
    i = *end;
    while (i < s.size() && space(s[i])) ++i;
    if (i < s.size() && s[i] == ',') {
      ++i;
      continue;
    }
    if (i < s.size() && s[i] == '}') break;
    return std::nullopt;
  }
  for (++i; i < s.size(); ++i) {
    if (!space(s[i])) return std::nullopt;
  }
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
