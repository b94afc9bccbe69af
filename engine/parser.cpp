// The Earley parser — see parser.hpp. Items (rule, dot, origin) in one chart column per token
// boundary; each item keeps the first way it was made (the item before the dot moved, and the
// token or completed item it moved over), from which the tree is read back.
#include "engine/parser.hpp"

#include <algorithm>
#include <map>
#include <tuple>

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

Parser::Parser(Grammar grammar, Lexicon lexicon, ParserConfig config)
    : grammar_(std::move(grammar)), lexicon_(std::move(lexicon)), config_(config) {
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

struct Item {
  std::size_t rule, dot, origin;
  // How it was made: the item before the dot moved (column, index), and what it moved over —
  // a completed item (column, index) or a token's entry.
  std::size_t prev_col = 0, prev = SIZE_MAX;
  std::size_t child_col = 0, child = SIZE_MAX;
  const LexicalEntry* entry = nullptr;
};

class Chart {
 public:
  Chart(const Grammar& g, const std::vector<Token>& tokens)
      : g_(g), tokens_(tokens), columns_(tokens.size() + 1), seen_(tokens.size() + 1) {}

  // Fills the chart; the column after the last token that has items.
  std::size_t fill() {
    for (std::size_t r = 0; r < g_.rules().size(); ++r) {
      if (g_.rules()[r].lhs == g_.start()) add(0, {r, 0, 0});
    }
    for (std::size_t k = 0; k < columns_.size(); ++k) {
      if (columns_[k].empty()) return k - 1;
      for (std::size_t i = 0; i < columns_[k].size(); ++i) {
        const Item it = columns_[k][i];
        const GrammarRule& rule = g_.rules()[it.rule];
        if (it.dot == rule.rhs.size()) {
          complete(k, i);
          continue;
        }
        const std::string& next = rule.rhs[it.dot];
        if (g_.is_rule(next)) {
          for (std::size_t r = 0; r < g_.rules().size(); ++r) {
            if (g_.rules()[r].lhs == next) add(k, {r, 0, k});
          }
        } else if (k < tokens_.size()) {
          for (const LexicalEntry* e : tokens_[k].entries) {
            if (e->category != next) continue;
            Item moved{it.rule, it.dot + 1, it.origin, k, i};
            moved.entry = e;
            add(k + 1, moved);
          }
        }
      }
    }
    return tokens_.size();
  }

  // The complete parse of the whole utterance whose top rule comes first in the grammar.
  std::optional<ParseNode> tree() const {
    const std::vector<Item>& last = columns_.back();
    std::size_t best = SIZE_MAX;
    for (std::size_t i = 0; i < last.size(); ++i) {
      const Item& it = last[i];
      const GrammarRule& r = g_.rules()[it.rule];
      if (it.origin == 0 && it.dot == r.rhs.size() && r.lhs == g_.start() &&
          (best == SIZE_MAX || it.rule < last[best].rule)) {
        best = i;
      }
    }
    if (best == SIZE_MAX) return std::nullopt;
    return node(columns_.size() - 1, best);
  }

 private:
  void add(std::size_t col, const Item& it) {
    if (seen_[col].emplace(std::tuple{it.rule, it.dot, it.origin}, columns_[col].size()).second) {
      columns_[col].push_back(it);
    }
  }

  void complete(std::size_t k, std::size_t done) {
    const Item it = columns_[k][done];
    const std::string& lhs = g_.rules()[it.rule].lhs;
    const std::vector<Item>& from = columns_[it.origin];
    for (std::size_t j = 0; j < from.size(); ++j) {
      const Item& waiting = from[j];
      const GrammarRule& r = g_.rules()[waiting.rule];
      if (waiting.dot < r.rhs.size() && r.rhs[waiting.dot] == lhs) {
        Item moved{waiting.rule, waiting.dot + 1, waiting.origin, it.origin, j, k, done};
        add(k, moved);
      }
    }
  }

  // The tree of a completed item: its children read back right to left.
  ParseNode node(std::size_t col, std::size_t index) const {
    const Item& top = columns_[col][index];
    ParseNode n{g_.rules()[top.rule].lhs, nullptr, "", {}};
    std::size_t c = col, i = index;
    while (columns_[c][i].dot > 0) {
      const Item& it = columns_[c][i];
      if (it.entry != nullptr) {
        n.children.push_back({it.entry->category, it.entry, tokens_[it.prev_col].text, {}});
      } else {
        n.children.push_back(node(it.child_col, it.child));
      }
      const std::size_t pc = it.prev_col, pi = it.prev;
      c = pc;
      i = pi;
    }
    std::reverse(n.children.begin(), n.children.end());
    for (const ParseNode& child : n.children) n.text += (n.text.empty() ? "" : " ") + child.text;
    return n;
  }

  const Grammar& g_;
  const std::vector<Token>& tokens_;
  std::vector<std::vector<Item>> columns_;
  std::vector<std::map<std::tuple<std::size_t, std::size_t, std::size_t>, std::size_t>> seen_;
};

}  // namespace

ParseResult Parser::parse(std::string_view utterance) const {
  ParseResult out;
  const Tokens t = lexicon_.tokenize(utterance);
  const auto said = "\"" + std::string(utterance) + "\"";
  if (t.unknown) {
    out.status = ParseResult::Status::UnknownWord;
    out.word = *t.unknown;
    out.message = "I don't know the word \"" + out.word + "\"";
    return out;
  }
  if (t.tokens.empty()) {
    out.message = "I didn't hear any words";
    return out;
  }
  if (t.tokens.size() > config_.max_words) {
    out.status = ParseResult::Status::TooLong;
    out.message = "that is too long for me: " + std::to_string(t.tokens.size()) +
                  " words, and I take at most " + std::to_string(config_.max_words);
    return out;
  }
  Chart chart(grammar_, t.tokens);
  const std::size_t reached = chart.fill();
  out.tree = chart.tree();
  if (out.tree) {
    out.status = ParseResult::Status::Parsed;
    return out;
  }
  out.status = ParseResult::Status::Ungrammatical;
  if (reached < t.tokens.size()) {
    out.word = t.tokens[reached].text;
    out.message = "I didn't understand " + said + " from \"" + out.word + "\" on";
  } else {
    out.message = "I didn't understand " + said + ": it stops too soon";
  }
  return out;
}

}  // namespace osm
