// libFuzzer target: any bytes as a lexicon file (engine/language/lexicon.hpp), and a parser
// built from it with Trisk's grammar: entries, or a LanguageError naming the file, never a crash.
#include <cstddef>
#include <cstdint>
#include <string>

#include "engine/language/parser.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const osm::Grammar grammar =
      osm::Grammar::load(OSM_SOURCE_DIR "/behaviors/language/grammar.cfg");
  try {
    osm::Lexicon lexicon =
        osm::Lexicon::parse(std::string(reinterpret_cast<const char*>(data), size), "fuzz.txt");
    const osm::Parser parser(grammar, std::move(lexicon));
    parser.parse("touch the red block");
  } catch (const osm::LanguageError& e) {
    const std::string what = e.what();
    if (what.rfind("fuzz.txt", 0) != 0 && what.find("grammar.cfg") == std::string::npos) {
      __builtin_trap();  // names the file at fault
    }
  }
  return 0;
}
