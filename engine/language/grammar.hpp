// thesis §3.5, §4.5.5: the context-free grammar the parser works with, loaded from a text file
// (the Trisk grammar is behaviors/language/grammar.cfg). One rule a line,
//
//   LHS -> SYMBOL SYMBOL ... | SYMBOL ...     # alternatives; '#' starts a comment
//
// The first rule's left-hand side is the start symbol. Symbols that head no rule are lexical
// categories, which the lexicon must define (checked when a Parser is built). A malformed line
// is refused with a LanguageError naming the file and the line.
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/base/errors.hpp"

namespace osm {

class LanguageError : public RuntimeError {
 public:
  using RuntimeError::RuntimeError;
};

struct GrammarRule {
  std::string lhs;
  std::vector<std::string> rhs;  // never empty
  int line = 0;
};

class Grammar {
 public:
  static Grammar load(const std::string& path);
  static Grammar parse(const std::string& text, const std::string& file);

  const std::string& start() const { return rules_.front().lhs; }
  const std::vector<GrammarRule>& rules() const { return rules_; }
  bool is_rule(const std::string& symbol) const;  // heads at least one rule
  const std::string& file() const { return file_; }

 private:
  std::string file_;
  std::vector<GrammarRule> rules_;  // file order: the parser's preference among parses
};

// A language file's non-empty lines (comments from '#' dropped), each split on blanks, with its
// line number; and the error for one of them.
struct LanguageLine {
  std::vector<std::string> words;
  int line = 0;
};
std::vector<LanguageLine> lines_of(const std::string& text);
[[noreturn]] void fail_at(const std::string& file, int line, const std::string& what);
// The text of a file; a LanguageError naming it when it cannot be read.
std::string read_language_file(const std::string& path);

}  // namespace osm
