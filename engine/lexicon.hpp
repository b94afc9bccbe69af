// thesis §3.5, §4.5.5: the lexicon — each word (or fixed phrase: "pick up", "to the left of")
// with its lexical category and features, loaded from a text file (the Trisk lexicon is
// behaviors/language/lexicon.txt). One entry a line,
//
//   WORD [WORD ...] : CATEGORY [KEY=VALUE ...]     # '#' starts a comment
//
// e.g. `green : Color color=green`, `pick up : Verb fragment=PickUp`. A word may have several
// entries (several categories). Utterances are split into tokens by the longest entry that
// matches; a word no entry starts is reported by name. A malformed line is refused with a
// LanguageError naming the file and the line.
#pragma once
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/grammar.hpp"

namespace osm {

struct LexicalEntry {
  std::vector<std::string> words;
  std::string category;
  std::map<std::string, std::string> features;
  int line = 0;
  // The value of feature `key`; empty if it has none.
  const std::string& feature(const std::string& key) const;
};

// One token of an utterance: its words and every entry they have.
struct Token {
  std::string text;  // the words, one blank between
  std::vector<const LexicalEntry*> entries;
};

struct Tokens {
  std::vector<Token> tokens;
  std::optional<std::string> unknown;  // the first word no entry starts
};

class Lexicon {
 public:
  static Lexicon load(const std::string& path);
  static Lexicon parse(const std::string& text, const std::string& file);

  // Lower-cased words: ASCII letters, digits and apostrophes (’ too), and every letter of other
  // scripts as it is; spaces and punctuation (ASCII or not) separate them.
  static std::vector<std::string> words(std::string_view utterance);
  Tokens tokenize(std::string_view utterance) const;
  bool has_category(const std::string& category) const;
  const std::vector<LexicalEntry>& entries() const { return entries_; }
  const std::string& file() const { return file_; }

 private:
  std::string file_;
  std::vector<LexicalEntry> entries_;  // file order
  std::size_t longest_ = 1;            // words in the longest entry
};

}  // namespace osm
