// thesis §4.5.5: the speech recognizer's language model, made from a grammar over the parser's
// own lexicon (engine/language/grammar.hpp, engine/language/lexicon.hpp; Trisk's is
// behaviors/language/spoken.cfg, the Token Test's forms) so that the recognizer never hears a word
// the parser does not know: a JSGF grammar with one rule per grammar symbol and one per lexical
// category (the words of its entries marked `heard=yes` as alternatives; "?" heard as nothing), and
// a pronouncing dictionary of exactly the words it uses, from the project's own additions and
// CMUdict. An entry that sounds like an earlier one of the same category and meaning (a spelling
// variant: "colour", "grey") is left out — the recognizer could not tell them apart, and the parser
// reads both the same. Each meaning of a category is equally likely, its words sharing its weight
// ("the" weighs as much as "a" and "an" together).
#pragma once
#include <string>
#include <vector>

#include "engine/language/grammar.hpp"
#include "engine/language/lexicon.hpp"

namespace osm::hal::speech {

struct RecognizerGrammar {
  std::string jsgf;        // "#JSGF V1.0; grammar osm; public <Utterance> = ...;"
  std::string dictionary;  // "word PH ON EMES" lines, variants as "word(2) ..."
};

// `pronunciations` are CMUdict-format files, every variant of a word in any of them used; a word
// found in none is a SpeechError naming it and its lexicon line.
RecognizerGrammar recognizer_grammar(const Grammar& grammar, const Lexicon& lexicon,
                                     const std::vector<std::string>& pronunciations);

// A written sign with no sound: "?" (the parser's question mark) is never heard.
bool silent(const std::string& word);

}  // namespace osm::hal::speech
