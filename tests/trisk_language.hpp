// The parser over Trisk's grammar and lexicon (behaviors/language/), loaded once, for the tests
// of the parser and of understanding.
#pragma once
#include <string>

#include "engine/language/parser.hpp"

namespace osm::test {

inline const Parser& trisk_parser() {
  static const std::string dir = std::string(OSM_SOURCE_DIR) + "/behaviors/language/";
  static const Parser p(Grammar::load(dir + "grammar.cfg"), Lexicon::load(dir + "lexicon.txt"));
  return p;
}

}  // namespace osm::test
