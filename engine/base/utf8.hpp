// UTF-8 as the engine reads it: what a person says and what a trace records are UTF-8 text, and
// bytes that are not (a broken file, a cut string) must neither vanish nor reach a trace raw.
#pragma once
#include <cstddef>
#include <string_view>

namespace osm {

// The length (1 to 4) of the well-formed UTF-8 sequence starting at `text[at]`, its code point
// in `code_point`; 0 when the bytes there are not one (a stray continuation byte, a sequence cut
// short, an overlong form, a surrogate, past U+10FFFF).
std::size_t utf8_sequence(std::string_view text, std::size_t at, char32_t& code_point);

}  // namespace osm
