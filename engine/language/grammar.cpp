// Loading a context-free grammar — see grammar.hpp.
#include "engine/language/grammar.hpp"

#include <algorithm>
#include <sstream>

#include "engine/base/input_file.hpp"

namespace osm {

std::vector<LanguageLine> lines_of(const std::string& text) {
  std::vector<LanguageLine> out;
  std::istringstream in(text);
  int line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    std::istringstream words(line.substr(0, line.find('#')));
    LanguageLine l{{}, line_no};
    for (std::string w; words >> w;) l.words.push_back(w);
    if (!l.words.empty()) out.push_back(std::move(l));
  }
  return out;
}

void fail_at(const std::string& file, int line, const std::string& what) {
  throw LanguageError(file + ":" + std::to_string(line) + ": " + what);
}

std::string read_language_file(const std::string& path) {
  try {
    return read_input(path, 16u << 20, "the language file");
  } catch (const InputError& e) {
    throw LanguageError(e.what());
  }
}

Grammar Grammar::load(const std::string& path) { return parse(read_language_file(path), path); }

Grammar Grammar::parse(const std::string& text, const std::string& file) {
  Grammar g;
  g.file_ = file;
  for (const auto& line : lines_of(text)) {
    const auto& [w, line_no] = line;
    const auto fail = [&, at = line_no](const std::string& what) { fail_at(file, at, what); };
    if (w.size() < 3 || w[1] != "->") fail("expected 'SYMBOL -> SYMBOLS | SYMBOLS ...'");
    if (w[0] == "|" || w[0] == "->") fail("expected a symbol before '->'");
    GrammarRule rule{w[0], {}, line_no};
    for (std::size_t i = 2; i <= w.size(); ++i) {
      if (i == w.size() || w[i] == "|") {
        if (rule.rhs.empty()) fail("an empty alternative for '" + rule.lhs + "'");
        g.rules_.push_back(rule);
        rule.rhs.clear();
      } else if (w[i] == "->") {
        fail("a second '->'");
      } else {
        rule.rhs.push_back(w[i]);
      }
    }
  }
  if (g.rules_.empty()) throw LanguageError(file + ": no rules");
  return g;
}

bool Grammar::is_rule(const std::string& symbol) const {
  return std::any_of(rules_.begin(), rules_.end(),
                     [&](const GrammarRule& r) { return r.lhs == symbol; });
}

}  // namespace osm
