// libFuzzer target: any bytes as an utterance to Trisk's parser (thesis §3.5, the
// grammar and lexicon of behaviors/language): a parse or a clear refusal, never a crash.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "engine/language/parser.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const osm::Parser parser(
      osm::Grammar::load(OSM_SOURCE_DIR "/behaviors/language/grammar.cfg"),
      osm::Lexicon::load(OSM_SOURCE_DIR "/behaviors/language/lexicon.txt"));
  const osm::ParseResult r =
      parser.parse(std::string_view(reinterpret_cast<const char*>(data), size));
  if (!r.ok() && r.message.empty()) __builtin_trap();  // a refusal always says why
  return 0;
}
