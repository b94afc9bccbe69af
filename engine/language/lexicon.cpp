// Loading the lexicon and splitting utterances into tokens — see lexicon.hpp.
#include "engine/language/lexicon.hpp"

#include <algorithm>
#include <cctype>

#include "engine/base/utf8.hpp"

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
    lex.by_first_[e.words.front()].push_back(lex.entries_.size());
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
        if (u == '?') out.emplace_back("?");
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

std::string Lattice::text(std::size_t begin, std::size_t end) const {
  std::string out;
  for (std::size_t k = begin; k < end; ++k) out += (k > begin ? " " : "") + words[k];
  return out;
}

Lattice Lexicon::lattice(std::string_view utterance, bool drop_unknown) const {
  Lattice out;
  out.words = words(utterance);
  std::erase_if(out.words, [&](const std::string& w) {
    const auto starting = by_first_.find(w);
    if (starting == by_first_.end()) return false;
    return std::any_of(starting->second.begin(), starting->second.end(), [&](std::size_t k) {
      return entries_[k].words.size() == 1 && entries_[k].feature("skip") == "yes";
    });
  });
  const auto fill = [&] {
    out.from.assign(out.words.size(), {});
    std::vector<bool> covered(out.words.size(), false);
    for (std::size_t i = 0; i < out.words.size(); ++i) {
      const auto starting = by_first_.find(out.words[i]);
      if (starting == by_first_.end()) continue;
      for (std::size_t k : starting->second) {
        const LexicalEntry& e = entries_[k];
        const std::size_t n = e.words.size();
        if (i + n > out.words.size() ||
            !std::equal(e.words.begin(), e.words.end(), out.words.begin() + i)) {
          continue;
        }
        out.from[i].push_back({n, &e});
        std::fill(covered.begin() + i, covered.begin() + i + n, true);
      }
    }
    return covered;
  };
  const std::vector<bool> covered = fill();
  std::vector<std::string> known;
  for (std::size_t i = 0; i < out.words.size(); ++i) {
    (covered[i] ? known : out.unknown).push_back(out.words[i]);
  }
  if (drop_unknown && !out.unknown.empty()) {
    out.words = std::move(known);
    fill();
  }
  return out;
}

bool Lexicon::has_category(const std::string& category) const {
  return std::any_of(entries_.begin(), entries_.end(),
                     [&](const LexicalEntry& e) { return e.category == category; });
}

}  // namespace osm
