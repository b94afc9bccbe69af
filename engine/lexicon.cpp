// Loading the lexicon and splitting utterances into tokens — see lexicon.hpp.
#include "engine/lexicon.hpp"

#include <algorithm>
#include <cctype>

#include "engine/utf8.hpp"

namespace osm {

const std::string& LexicalEntry::feature(const std::string& key) const {
  static const std::string kNone;
  const auto it = features.find(key);
  return it == features.end() ? kNone : it->second;
}

Lexicon Lexicon::load(const std::string& path) { return parse(read_language_file(path), path); }

Lexicon Lexicon::parse(const std::string& text, const std::string& file) {
  Lexicon lex;
  lex.file_ = file;
  for (const auto& line : lines_of(text)) {
    const auto& [w, line_no] = line;
    const auto fail = [&, at = line_no](const std::string& what) { fail_at(file, at, what); };
    const auto colon = std::find(w.begin(), w.end(), ":");
    if (colon == w.begin() || colon == w.end() || colon + 1 == w.end()) {
      fail("expected 'WORDS : CATEGORY [KEY=VALUE ...]'");
    }
    LexicalEntry e{{}, *(colon + 1), {}, line_no};
    for (auto it = w.begin(); it != colon; ++it) {
      const std::vector<std::string> one = words(*it);
      if (one.size() != 1 || one.front() != *it) fail("'" + *it + "' is not a lower-case word");
      e.words.push_back(*it);
    }
    if (e.category.find('=') != std::string::npos) fail("expected a category after ':'");
    for (auto it = colon + 2; it != w.end(); ++it) {
      const std::size_t eq = it->find('=');
      if (eq == std::string::npos || eq == 0 || eq + 1 == it->size()) {
        fail("expected KEY=VALUE, not '" + *it + "'");
      }
      e.features[it->substr(0, eq)] = it->substr(eq + 1);
    }
    lex.longest_ = std::max(lex.longest_, e.words.size());
    lex.entries_.push_back(std::move(e));
  }
  if (lex.entries_.empty()) throw LanguageError(file + ": no entries");
  return lex;
}

namespace {

// Outside ASCII, what separates words rather than spelling them: Latin-1's punctuation and
// signs, general punctuation (dashes, quotes, ellipsis, spaces), CJK punctuation.
bool separates(char32_t cp) {
  return (cp >= 0x80 && cp <= 0xBF && cp != 0xAA && cp != 0xB5 && cp != 0xBA) || cp == 0xD7 ||
         cp == 0xF7 || (cp >= 0x2000 && cp <= 0x206F) || (cp >= 0x3000 && cp <= 0x303F);
}

}  // namespace

std::vector<std::string> Lexicon::words(std::string_view utterance) {
  std::vector<std::string> out;
  std::string word;
  const auto split = [&] {
    if (!word.empty()) out.push_back(std::move(word));
    word.clear();
  };
  for (std::size_t i = 0; i < utterance.size();) {
    const auto u = static_cast<unsigned char>(utterance[i]);
    if (u < 0x80) {
      if (std::isalnum(u) || u == '\'') {
        word += static_cast<char>(std::tolower(u));
      } else {
        split();
      }
      ++i;
      continue;
    }
    // Any other script's letters are a word's too (one the lexicon lacks, named in the reply,
    // never dropped); a byte that is not UTF-8 stays in its word as it is.
    char32_t cp = 0;
    const std::size_t n = utf8_sequence(utterance, i, cp);
    if (n == 0) {
      word += utterance[i];
      ++i;
      continue;
    }
    if (cp == 0x2018 || cp == 0x2019) {
      word += '\'';  // a typographic apostrophe
    } else if (separates(cp)) {
      split();
    } else {
      word.append(utterance.substr(i, n));
    }
    i += n;
  }
  split();
  return out;
}

Tokens Lexicon::tokenize(std::string_view utterance) const {
  const std::vector<std::string> w = words(utterance);
  Tokens out;
  for (std::size_t i = 0; i < w.size();) {
    // The longest run of words from i that some entry spells.
    Token t;
    std::size_t n = std::min(longest_, w.size() - i);
    for (; n > 0; --n) {
      for (const LexicalEntry& e : entries_) {
        if (e.words.size() == n && std::equal(e.words.begin(), e.words.end(), w.begin() + i)) {
          t.entries.push_back(&e);
        }
      }
      if (!t.entries.empty()) break;
    }
    if (n == 0) {
      out.unknown = w[i];
      return out;
    }
    for (std::size_t k = 0; k < n; ++k) t.text += (k ? " " : "") + w[i + k];
    out.tokens.push_back(std::move(t));
    i += n;
  }
  return out;
}

bool Lexicon::has_category(const std::string& category) const {
  return std::any_of(entries_.begin(), entries_.end(),
                     [&](const LexicalEntry& e) { return e.category == category; });
}

}  // namespace osm
