// thesis §3.5, §4.5.5: the parser — an Earley parser over the grammar and lexicon, producing the
// parse tree the language perspective interprets: verb tokens, noun-phrase tokens and the
// description tokens inside them (Trisk's grammar is behaviors/language/grammar.cfg).
//
// Among several parses, the one whose top rule comes first in the grammar is taken; below the
// top, each constituent is the first derivation the chart found (it is filled in a fixed order,
// rules in file order, and each item keeps the first way it was made) — so the choice is
// deterministic, and the grammar's author steers it by rule order. An utterance longer than
// `max_words` tokens, with words the lexicon lacks, or outside the grammar gets a result saying
// so (never an exception); for unknown words, what the rest of the utterance says when it parses
// without them ("I know \"touch the circle\" but not \"frobnicate\""). A phrase can be parsed
// from another symbol than the start (a noun phrase alone, from `NP`).
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/language/grammar.hpp"
#include "engine/language/lexicon.hpp"

namespace osm {

struct ParseNode {
  std::string category;                 // a rule's left-hand side, or a lexical category
  const LexicalEntry* entry = nullptr;  // leaves: the lexicon entry
  std::string text;                     // the words below, one blank between
  std::vector<ParseNode> children;

  // The first child of `category`, or null.
  const ParseNode* child(std::string_view category) const;
  // Every node of `category` below this one (not below such a node), left to right.
  std::vector<const ParseNode*> all(std::string_view category) const;
};

struct ParseResult {
  enum class Status { Parsed, Empty, TooLong, UnknownWord, Ungrammatical };
  Status status = Status::Empty;
  std::optional<ParseNode> tree;
  std::string
      word;  // UnknownWord: the first word; Ungrammatical: the token where it stopped fitting
  std::vector<std::string> unknown;  // UnknownWord: every word the lexicon lacks, in order
  std::string understood;            // UnknownWord: the utterance without them, when that parses
  std::string unknown_named;         // UnknownWord: `the word "x"`, `the words "x" and "y"`
  std::string message;               // what went wrong, said to a person
  bool ok() const { return status == Status::Parsed; }
};

struct ParserConfig {
  std::size_t max_words = 60;  // tokens in an utterance
};

class Parser {
 public:
  // Every symbol the grammar uses must head a rule or be a lexicon category; otherwise a
  // LanguageError names the grammar's file and line.
  Parser(Grammar grammar, Lexicon lexicon, ParserConfig config = {});

  // The parse of `utterance` as the grammar's start symbol, or as `start` (a symbol that heads a
  // rule; anything else is a LogicError).
  ParseResult parse(std::string_view utterance) const;
  ParseResult parse(std::string_view utterance, std::string_view start) const;
  const Grammar& grammar() const { return grammar_; }
  const Lexicon& lexicon() const { return lexicon_; }

  // The grammar with its symbols numbered, for the chart (parser.cpp).
  struct Compiled {
    std::vector<std::string> names;                  // symbol -> its name
    std::vector<bool> heads;                         // symbol -> heads a rule
    std::vector<int> lhs;                            // rule -> its left-hand side
    std::vector<std::vector<int>> rhs;               // rule -> its symbols
    std::vector<std::vector<std::size_t>> rules_of;  // symbol -> the rules it heads, file order
    int symbol(std::string_view name) const;         // -1 if the grammar has no such symbol
  };

 private:
  ParseResult parse_from(std::string_view utterance, int start) const;
  Grammar grammar_;
  Lexicon lexicon_;
  ParserConfig config_;
  Compiled compiled_;
};

}  // namespace osm
