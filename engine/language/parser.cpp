// The Earley parser — see parser.hpp. Items (rule, dot, origin) in one chart column per token
// boundary; each item keeps the first way it was made (the item before the dot moved, and the
// token or completed item it moved over), from which the tree is read back. Symbols are numbered
// once, when the parser is made; a column indexes its items by the symbol after their dot, so
// that completing a constituent visits only the items waiting for it.
#include "engine/language/parser.hpp"
#include "engine/base/errors.hpp"

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>

namespace osm {

const ParseNode* ParseNode::child(std::string_view cat) const {
  for (const ParseNode& c : children) {
    if (c.category == cat) return &c;
  }
  return nullptr;
}

std::vector<const ParseNode*> ParseNode::all(std::string_view cat) const {
  std::vector<const ParseNode*> out;
  for (const ParseNode& c : children) {
    if (c.category == cat) {
      out.push_back(&c);
    } else {
      const std::vector<const ParseNode*> below = c.all(cat);
      out.insert(out.end(), below.begin(), below.end());
    }
  }
  return out;
}

int Parser::Compiled::symbol(std::string_view name) const {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

namespace {

Parser::Compiled compile(const Grammar& g) {
  Parser::Compiled c;
  std::unordered_map<std::string, int> ids;
  const auto id = [&](const std::string& name) {
    const auto [it, added] = ids.emplace(name, static_cast<int>(c.names.size()));
    if (added) {
      c.names.push_back(name);
      c.heads.push_back(false);
      c.rules_of.emplace_back();
    }
    return it->second;
  };
  for (const GrammarRule& r : g.rules()) {
    const int lhs = id(r.lhs);
    c.heads[static_cast<std::size_t>(lhs)] = true;
    c.rules_of[static_cast<std::size_t>(lhs)].push_back(c.lhs.size());
    c.lhs.push_back(lhs);
    std::vector<int> rhs;
    for (const std::string& s : r.rhs) rhs.push_back(id(s));
    c.rhs.push_back(std::move(rhs));
  }
  return c;
}

}  // namespace

Parser::Parser(Grammar grammar, Lexicon lexicon, ParserConfig config)
    : grammar_(std::move(grammar)),
      lexicon_(std::move(lexicon)),
      config_(config),
      compiled_(compile(grammar_)) {
  for (const GrammarRule& r : grammar_.rules()) {
    for (const std::string& s : r.rhs) {
      if (!grammar_.is_rule(s) && !lexicon_.has_category(s)) {
        throw LanguageError(grammar_.file() + ":" + std::to_string(r.line) + ": '" + s +
                            "' heads no rule and is no category of " + lexicon_.file());
      }
    }
  }
}

namespace {

constexpr std::size_t kNone = SIZE_MAX;

struct Item {
  std::size_t rule, dot, origin;
  // How it was made: the item before the dot moved (column, index), and what it moved over —
  // a completed item (column, index) or a token's entry.
  std::size_t prev_col = 0, prev = kNone;
  std::size_t child_col = 0, child = kNone;
  const LexicalEntry* entry = nullptr;
};

class Chart {
 public:
  Chart(const Parser::Compiled& g, const Lattice& words, int start)
      : g_(g),
        words_(words),
        start_(start),
        columns_(words.words.size() + 1),
        waiting_(words.words.size() + 1, std::vector<std::vector<std::size_t>>(g.names.size())),
        seen_(words.words.size() + 1),
        best_(words.words.size() + 1) {}

  // Fills the chart; the last column (word boundary) that has items.
  std::size_t fill() {
    for (std::size_t r : g_.rules_of[static_cast<std::size_t>(start_)]) add(0, {r, 0, 0});
    std::size_t reached = 0;
    for (std::size_t k = 0; k < columns_.size(); ++k) {
      if (!columns_[k].empty()) reached = k;
      for (std::size_t i = 0; i < columns_[k].size(); ++i) {
        const Item it = columns_[k][i];
        const std::vector<int>& rhs = g_.rhs[it.rule];
        if (it.dot == rhs.size()) {
          complete(k, i);
          continue;
        }
        const auto next = static_cast<std::size_t>(rhs[it.dot]);
        if (g_.heads[next]) {
          for (std::size_t r : g_.rules_of[next]) add(k, {r, 0, k});
        } else if (k < words_.from.size()) {
          for (const Lattice::Edge& e : words_.from[k]) {
            if (e.entry->category != g_.names[next]) continue;
            Item moved{it.rule, it.dot + 1, it.origin, k, i};
            moved.entry = e.entry;
            add(k + e.words, moved);
          }
        }
      }
    }
    return reached;
  }

  // The complete parse of the whole utterance whose top rule comes first in the grammar.
  std::optional<ParseNode> tree() const {
    const std::vector<Item>& last = columns_.back();
    std::size_t best = kNone;
    for (std::size_t i = 0; i < last.size(); ++i) {
      const Item& it = last[i];
      if (it.origin == 0 && it.dot == g_.rhs[it.rule].size() && g_.lhs[it.rule] == start_ &&
          (best == kNone || it.rule < last[best].rule)) {
        best = i;
      }
    }
    if (best == kNone) return std::nullopt;
    return node(columns_.size() - 1, best);
  }

 private:
  void add(std::size_t col, const Item& it) {
    const std::uint64_t key = (static_cast<std::uint64_t>(it.rule) << 40) |
                              (static_cast<std::uint64_t>(it.dot) << 24) | it.origin;
    if (!seen_[col].emplace(key).second) return;
    const std::vector<int>& rhs = g_.rhs[it.rule];
    if (it.dot < rhs.size() && g_.heads[static_cast<std::size_t>(rhs[it.dot])]) {
      waiting_[col][static_cast<std::size_t>(rhs[it.dot])].push_back(columns_[col].size());
    }
    if (it.dot == rhs.size()) {  // the earliest rule of the grammar that derives this stretch
      const std::uint64_t span = (static_cast<std::uint64_t>(g_.lhs[it.rule]) << 32) | it.origin;
      const auto [best, first] = best_[col].emplace(span, columns_[col].size());
      if (!first && it.rule < columns_[col][best->second].rule) best->second = columns_[col].size();
    }
    columns_[col].push_back(it);
  }

  void complete(std::size_t k, std::size_t done) {
    const Item it = columns_[k][done];
    const auto lhs = static_cast<std::size_t>(g_.lhs[it.rule]);
    // (A completed item spans at least one token — the grammar has no empty alternatives — so
    // the column it started in is filled already, and its waiting lists no longer grow.)
    for (std::size_t j : waiting_[it.origin][lhs]) {
      const Item& w = columns_[it.origin][j];
      add(k, {w.rule, w.dot + 1, w.origin, it.origin, j, k, done});
    }
  }

  // Of the completed items deriving what item `index` of `col` derives (its symbol, over the same
  // words), the one whose rule comes first in the grammar.
  std::size_t preferred(std::size_t col, std::size_t index) const {
    const Item& it = columns_[col][index];
    const std::uint64_t span = (static_cast<std::uint64_t>(g_.lhs[it.rule]) << 32) | it.origin;
    return best_[col].at(span);
  }

  // The tree of a completed item: its children read back right to left, each the derivation of
  // its words by the earliest rule (`preferred`).
  ParseNode node(std::size_t col, std::size_t index) const {
    const Item& top = columns_[col][index];
    ParseNode n{g_.names[static_cast<std::size_t>(g_.lhs[top.rule])], nullptr, "", {}};
    std::size_t c = col, i = index;
    while (columns_[c][i].dot > 0) {
      const Item& it = columns_[c][i];
      if (it.entry != nullptr) {
        n.children.push_back({it.entry->category, it.entry, words_.text(it.prev_col, c), {}});
      } else {
        n.children.push_back(node(it.child_col, preferred(it.child_col, it.child)));
      }
      const std::size_t pc = it.prev_col, pi = it.prev;
      c = pc;
      i = pi;
    }
    std::reverse(n.children.begin(), n.children.end());
    for (const ParseNode& child : n.children) n.text += (n.text.empty() ? "" : " ") + child.text;
    return n;
  }

  const Parser::Compiled& g_;
  const Lattice& words_;
  int start_;
  std::vector<std::vector<Item>> columns_;
  // Per column, per symbol: the items whose dot stands before that symbol.
  std::vector<std::vector<std::vector<std::size_t>>> waiting_;
  // Per column, the items already in it (membership only: never iterated), and per symbol and
  // origin the completed item with the earliest rule.
  std::vector<std::unordered_set<std::uint64_t>> seen_;
  std::vector<std::unordered_map<std::uint64_t, std::size_t>> best_;
};

std::string quoted(const std::string& s) { return "\"" + s + "\""; }

// "\"x\"", "\"x\" and \"y\"", "\"x\", \"y\" and \"z\"".
std::string listed(const std::vector<std::string>& words) {
  std::string out;
  for (std::size_t i = 0; i < words.size(); ++i) {
    out += (i == 0 ? "" : i + 1 == words.size() ? " and " : ", ") + quoted(words[i]);
  }
  return out;
}

}  // namespace

ParseResult Parser::parse(std::string_view utterance) const {
  return parse_from(utterance, compiled_.symbol(grammar_.start()));
}

ParseResult Parser::parse(std::string_view utterance, std::string_view start) const {
  const int s = compiled_.symbol(start);
  if (s < 0 || !compiled_.heads[static_cast<std::size_t>(s)]) {
    throw LogicError("parse: '" + std::string(start) + "' heads no rule of " + grammar_.file());
  }
  return parse_from(utterance, s);
}

ParseResult Parser::parse_from(std::string_view utterance, int start) const {
  ParseResult out;
  const Lattice words = lexicon_.lattice(utterance, true);
  const auto said = quoted(std::string(utterance));
  const std::size_t count = words.words.size() + words.unknown.size();
  if (count == 0) {
    out.message = "I didn't hear any words";
    return out;
  }
  if (count > config_.max_words) {
    out.status = ParseResult::Status::TooLong;
    out.message = "that is too long for me: " + std::to_string(count) +
                  " words, and I take at most " + std::to_string(config_.max_words);
    return out;
  }
  Chart chart(compiled_, words, start);
  const std::size_t reached = words.words.empty() ? 0 : chart.fill();
  std::optional<ParseNode> tree = words.words.empty() ? std::nullopt : chart.tree();
  if (!words.unknown.empty()) {
    out.status = ParseResult::Status::UnknownWord;
    out.word = words.unknown.front();
    out.unknown = words.unknown;
    out.unknown_named =
        (words.unknown.size() == 1 ? "the word " : "the words ") + listed(words.unknown);
    if (tree) {
      out.understood = tree->text;
      if (out.understood.ends_with(" ?")) out.understood.resize(out.understood.size() - 2);
      out.message = "I know " + quoted(out.understood) + " but not " + out.unknown_named;
      out.tree = std::move(tree);  // the parse without them (the status says it is not the whole)
    } else {
      out.message = "I don't know " + out.unknown_named;
    }
    return out;
  }
  out.tree = std::move(tree);
  if (out.tree) {
    out.status = ParseResult::Status::Parsed;
    return out;
  }
  out.status = ParseResult::Status::Ungrammatical;
  if (reached < words.words.size()) {
    out.word = words.words[reached];
    out.message = "I didn't understand " + said + " from " + quoted(out.word) + " on";
  } else {
    out.message = "I didn't understand " + said + ": it stops too soon";
  }
  return out;
}

}  // namespace osm
