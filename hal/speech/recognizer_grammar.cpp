// The recognizer's grammar and dictionary from the parser's — see recognizer_grammar.hpp.
#include "hal/speech/recognizer_grammar.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <map>
#include <set>
#include <vector>

#include "hal/speech/audio.hpp"

namespace osm::hal::speech {
namespace {

using Pronunciations = std::map<std::string, std::vector<std::string>>;

// Every pronunciation of each wanted word in the files, in file order, without repeats.
Pronunciations pronounce(const std::set<std::string>& words,
                         const std::vector<std::string>& files) {
  Pronunciations found;
  for (const std::string& file : files) {
    std::ifstream in(file);
    if (!in) throw SpeechError(file + ": cannot read the pronouncing dictionary");
    for (std::string line; std::getline(in, line);) {
      const std::size_t space = line.find(' ');
      if (line.empty() || line[0] == ';' || line[0] == '#' || space == std::string::npos) continue;
      std::string word = line.substr(0, space);
      if (const std::size_t paren = word.find('('); paren != std::string::npos) word.resize(paren);
      if (!words.count(word)) continue;
      std::vector<std::string>& phones = found[word];
      const std::string p = line.substr(space + 1);
      if (std::find(phones.begin(), phones.end(), p) == phones.end()) phones.push_back(p);
    }
  }
  return found;
}

// The recognizer listens for the entries marked `heard=yes` only (lexicon.txt).
bool heard(const LexicalEntry& e) { return e.feature("heard") == "yes"; }

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

bool silent(const std::string& word) {
  return std::none_of(word.begin(), word.end(), [](unsigned char c) { return std::isalnum(c); });
}

RecognizerGrammar recognizer_grammar(const Grammar& grammar, const Lexicon& lexicon,
                                     const std::vector<std::string>& pronunciations) {
  std::set<std::string> words;
  std::map<std::string, int> first_line;
  for (const LexicalEntry& e : lexicon.entries()) {
    if (!heard(e)) continue;
    for (const std::string& w : e.words) {
      if (silent(w)) continue;
      words.insert(w);
      first_line.emplace(w, e.line);
    }
  }
  const Pronunciations said = pronounce(words, pronunciations);
  for (const std::string& w : words) {
    if (!said.count(w)) {
      throw SpeechError(lexicon.file() + ":" + std::to_string(first_line[w]) +
                        ": no pronunciation for '" + w + "' in " + joined(pronunciations));
    }
  }

  // symbol -> its alternatives, in file order
  std::vector<std::string> order;
  std::map<std::string, std::vector<std::string>> alternatives;
  auto add = [&](const std::string& symbol, std::string alternative) {
    if (!alternatives.count(symbol)) order.push_back(symbol);
    alternatives[symbol].push_back(std::move(alternative));
  };
  for (const GrammarRule& r : grammar.rules()) {
    std::string alt;
    for (const std::string& s : r.rhs) alt += (alt.empty() ? "<" : " <") + s + ">";
    add(r.lhs, alt);
  }
  // An entry sounding like an earlier one of the same category and meaning ("colour" after
  // "color", "grey" after "gray": word for word, a pronunciation in common) is left out: no
  // recognizer could tell which was said, and the parser reads both the same.
  auto alike = [&](const LexicalEntry& a, const LexicalEntry& b) {
    if (a.category != b.category || a.features != b.features || a.words.size() != b.words.size())
      return false;
    if (std::any_of(a.words.begin(), a.words.end(), silent)) return false;
    for (std::size_t i = 0; i < a.words.size(); ++i) {
      const auto& pa = said.at(a.words[i]);
      const auto& pb = said.at(b.words[i]);
      if (std::none_of(pa.begin(), pa.end(),
                       [&](const std::string& p) { return std::count(pb.begin(), pb.end(), p); }))
        return false;
    }
    return true;
  };
  std::vector<const LexicalEntry*> kept;
  for (const LexicalEntry& e : lexicon.entries()) {
    if (!heard(e)) continue;
    if (std::none_of(kept.begin(), kept.end(), [&](const LexicalEntry* k) { return alike(*k, e); }))
      kept.push_back(&e);
  }
  // Each meaning of a category is as likely as the next; the words for one meaning share its
  // weight ("the" weighs as much as "a" and "an" together).
  std::set<std::string> used;
  for (const LexicalEntry* e : kept) {
    const auto synonyms = std::count_if(kept.begin(), kept.end(), [&](const LexicalEntry* k) {
      return k->category == e->category && k->features == e->features;
    });
    std::string alt = "/" + std::to_string(1.0 / static_cast<double>(synonyms)).substr(0, 6) + "/";
    if (std::all_of(e->words.begin(), e->words.end(), silent)) {
      add(e->category, alt + " <NULL>");  // heard as nothing: "?" after a question
      continue;
    }
    for (const std::string& w : e->words) alt += " " + w;
    used.insert(e->words.begin(), e->words.end());
    add(e->category, alt);
  }

  RecognizerGrammar out;
  out.jsgf = "#JSGF V1.0;\ngrammar osm;\n";
  for (const std::string& symbol : order) {
    out.jsgf += (symbol == grammar.start() ? "public <" : "<") + symbol + "> =";
    const auto& alts = alternatives[symbol];
    for (std::size_t i = 0; i < alts.size(); ++i) out.jsgf += (i ? " | " : " ") + alts[i];
    out.jsgf += ";\n";
  }
  for (const std::string& w : used) {
    const std::vector<std::string>& phones = said.at(w);
    for (std::size_t i = 0; i < phones.size(); ++i) {
      out.dictionary += w + (i ? "(" + std::to_string(i + 1) + ")" : "") + " " + phones[i] + "\n";
    }
  }
  return out;
}

}  // namespace osm::hal::speech
