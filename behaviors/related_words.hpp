// thesis §3.5 (words bound to what the robot knows): relating a word the lexicon lacks to words it
// has, through a lexical database — WordNet (Princeton; Debian's wordnet-base and wordnet-dev).
// An unknown verb is looked up in its first senses: the words of the same synset ("seize":
// "clutch"), then of the more general synsets above it ("seize" → "take"; "snatch" → "seize" →
// "take"); an unknown adjective its synset and the synsets it is similar to ("crimson": "red";
// "tiny": "small"); a noun its synset — each only as the part of speech the word is mostly used
// as (WordNet's counts of its senses in tagged text: "last" is no verb here). Of those, the ones the lexicon has, most related first.
// The Language process tries each in the utterance and, when one makes it understood, says what
// it took the word to mean ("I take \"seize\" to mean \"take\"").
//
// Built only when WordNet is found (meson option `wordnet`); without it there is no lexical
// database and an unknown word is only named.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "engine/language/lexicon.hpp"

namespace osm::behaviors {

class RelatedWords {
 public:
  virtual ~RelatedWords() = default;
  // The lexicon's words related to `word`, most related first (none if none is).
  virtual std::vector<std::string> known_words_for(const std::string& word) const = 0;
};

// The WordNet database over `lexicon`'s words; null when the build has no WordNet or its files
// cannot be read.
std::unique_ptr<RelatedWords> wordnet(const Lexicon& lexicon);

}  // namespace osm::behaviors
