// libFuzzer target: any bytes as a grammar file (engine/language/grammar.hpp): the rules, or a
// LanguageError naming the file and line, never a crash.
#include <cstddef>
#include <cstdint>
#include <string>

#include "engine/language/grammar.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    osm::Grammar::parse(std::string(reinterpret_cast<const char*>(data), size), "fuzz.cfg");
  } catch (const osm::LanguageError& e) {
    if (std::string(e.what()).rfind("fuzz.cfg", 0) != 0) __builtin_trap();  // names the file
  }
  return 0;
}
