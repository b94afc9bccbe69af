// thesis §3.5, §4.5.5: the lexicon — each word (or fixed phrase: "pick up", "to the left of")
// with its lexical category and features, loaded from a text file (the Trisk lexicon is
// behaviors/language/lexicon.txt). One entry a line,
//
//   WORD [WORD ...] : CATEGORY [KEY=VALUE ...]     # '#' starts a comment
//
// e.g. `green : Color color=green`, `pick up : Verb fragment=PickUp`. A word may have several
// entries (several categories). An utterance becomes a lattice of its words: at each word, every
// entry whose words follow from there (so "a little" is both one entry and "a" then "little",
// and the parser takes what fits); a word no matching entry covers is reported by name. A
// question mark is a word of its own (`? : QMark`), so the grammar can tell "can you lift it?"
// from "can you lift it". A word whose entry has `skip=yes` (a hesitation: "um", "er") carries
// nothing wherever it stands and is left out of the lattice. A malformed line is refused with a LanguageError naming the file and
// the line.
#pragma once
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "engine/language/grammar.hpp"

namespace osm {

struct LexicalEntry {
  std::vector<std::string> words;
  std::string category;
  std::map<std::string, std::string> features;
  int line = 0;
  // The value of feature `key`; empty if it has none.
  const std::string& feature(const std::string& key) const;
};

// An utterance's words, and at each word every entry that starts there and matches the words
// that follow (with how many words it spans), in lexicon order.
struct Lattice {
  struct Edge {
    std::size_t words;
    const LexicalEntry* entry;
  };
  std::vector<std::string> words;
  std::vector<std::vector<Edge>> from;  // from[i]: the entries starting at words[i]
  std::vector<std::string> unknown;     // the words no matching entry covers, in order
  // The words from `begin` to `end`, one blank between.
  std::string text(std::size_t begin, std::size_t end) const;
};

class Lexicon {
 public:
  static Lexicon load(const std::string& path);
  static Lexicon parse(const std::string& text, const std::string& file);

  // Lower-cased words: ASCII letters, digits and apostrophes (’ too), and every letter of other
  // scripts as it is; spaces and punctuation (ASCII or not) separate them, but for '?', a word
  // of its own.
  static std::vector<std::string> words(std::string_view utterance);
  // The lattice of `utterance` (its words less those to skip); with `drop_unknown`, less the
  // unknown ones too (still listed in `unknown`).
  Lattice lattice(std::string_view utterance, bool drop_unknown = false) const;
  bool has_category(const std::string& category) const;
  const std::vector<LexicalEntry>& entries() const { return entries_; }
  const std::string& file() const { return file_; }

 private:
  std::string file_;
  std::vector<LexicalEntry> entries_;  // file order
  std::size_t longest_ = 1;            // words in the longest entry
  // The entries by their first word, each list in file order (indices into entries_).
  std::map<std::string, std::vector<std::size_t>, std::less<>> by_first_;
};

}  // namespace osm
