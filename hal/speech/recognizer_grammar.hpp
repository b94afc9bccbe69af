// thesis §4.5.5: the speech recognizer's language model, made from the parser's own grammar and
// lexicon (engine/grammar.hpp, engine/lexicon.hpp) so that the recognizer never hears a word
// the parser does not know: a JSGF grammar with one rule per grammar symbol and one per lexical
// category (its entries' words as alternatives), and a pronouncing dictionary of exactly the
// words it uses, from the project's own additions and CMUdict. An entry that sounds like an
// earlier one of the same category and meaning (a spelling variant: "colour", "grey") is left
// out — the recognizer could not tell them apart, and the parser reads both the same. Each
// meaning of a category is equally likely, its words sharing its weight ("the" weighs as much
// as "a" and "an" together).
#pragma once
#include <string>
#include <vector>

#include "engine/grammar.hpp"
#include "engine/lexicon.hpp"

namespace osm::hal::speech {

struct RecognizerGrammar {
  std::string jsgf;        // "#JSGF V1.0; grammar osm; public <Utterance> = ...;"
  std::string dictionary;  // "word PH ON EMES" lines, variants as "word(2) ..."
};

// `pronunciations` are CMUdict-format files, every variant of a word in any of them used; a word
// found in none is a SpeechError naming it and its lexicon line.
RecognizerGrammar recognizer_grammar(const Grammar& grammar, const Lexicon& lexicon,
                                     const std::vector<std::string>& pronunciations);

}  // namespace osm::hal::speech
