// thesis §3.5 (words bound to what the robot knows): a word the lexicon lacks that is one slip of
// the keyboard from one it has — a letter left out, one too many, one wrong, two side by side
// swapped ("sqaure", "cirlce", "teh", "tuoch") — read as that word. Only words of three letters
// or more are corrected, to words with the same first letter (a slip rarely changes the first),
// and a three-letter word only by a swap or a letter left out ("blu"); the Language process says
// what it took the word to mean ("I take \"sqaure\" to mean \"square\"").
#pragma once
#include <string>
#include <vector>

#include "engine/language/lexicon.hpp"

namespace osm::behaviors {

class Spelling {
 public:
  explicit Spelling(const Lexicon& lexicon);
  // The lexicon's one-word entries one slip from `word`, in lexicon order (none if none is).
  std::vector<std::string> known_words_for(const std::string& word) const;

 private:
  std::vector<std::string> words_;  // every one-word entry's word, once, in lexicon order
};

// Whether `a` becomes `b` by one slip: a letter left out or added, one changed, or two side by
// side swapped.
bool one_slip(const std::string& a, const std::string& b);

}  // namespace osm::behaviors
