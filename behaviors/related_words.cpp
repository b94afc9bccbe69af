// Relating unknown words to the lexicon's through WordNet — see related_words.hpp.
#include "behaviors/related_words.hpp"

#ifdef OSM_WORDNET
#include <wn.h>
#endif

#include <algorithm>
#include <map>
#include <set>

namespace osm::behaviors {

#ifdef OSM_WORDNET
namespace {

// How far a lookup goes: the senses of the word looked at (WordNet orders them by how often they
// are used), and the levels of more general synsets above each: two for a verb ("snatch" →
// "seize" → "take"), one for an adjective (a satellite to its head: "tiny" → "small"; further up,
// every colour is "chromatic"), none for a noun.
constexpr int kSenses = 2;
int levels(int pos) { return pos == VERB ? 2 : pos == ADJ ? 1 : 0; }

// The lexicon's categories a word of each part of speech may stand for.
bool fits(const LexicalEntry& e, int pos) {
  static const std::set<std::string> kVerbs = {"Verb",      "PutVerb",  "PushVerb", "TurnVerb",
                                               "StackVerb", "TakeVerb", "Give"};
  static const std::set<std::string> kAdjectives = {"Color", "Size", "Weight", "Rank"};
  static const std::set<std::string> kNouns = {"Shape", "Nouns", "Thing"};
  const std::set<std::string>& of = pos == VERB ? kVerbs : pos == ADJ ? kAdjectives : kNouns;
  return of.count(e.category) > 0;
}

// A WordNet lemma as the lexicon spells it: "get_hold_of" → "get hold of".
std::string spelled(const char* lemma) {
  std::string w = lemma;
  std::replace(w.begin(), w.end(), '_', ' ');
  std::transform(w.begin(), w.end(), w.begin(), [](unsigned char c) { return std::tolower(c); });
  return w;
}

class WordNet final : public RelatedWords {
 public:
  explicit WordNet(const Lexicon& lexicon) {
    for (const LexicalEntry& e : lexicon.entries()) {
      std::string w;
      for (const std::string& part : e.words) w += (w.empty() ? "" : " ") + part;
      for (int pos : {VERB, ADJ, NOUN}) {
        if (fits(e, pos)) known_[pos].insert(w);
      }
    }
  }

  std::vector<std::string> known_words_for(const std::string& word) const override {
    // Only as the part of speech it is mostly used as ("last" is an adjective or an adverb
    // before it is a verb, "time" a noun): a word taken in a rare sense is a wrong guess.
    std::map<int, int> used;
    int most = 0;
    for (int pos : {VERB, ADJ, NOUN, ADV}) {
      for (const std::string& base : bases(word, pos)) used[pos] += uses(base, pos);
      most = std::max(most, used[pos]);
    }
    std::vector<std::string> out;
    for (int pos : {VERB, ADJ, NOUN}) {
      if (used[pos] < most) continue;
      for (const std::string& base : bases(word, pos)) look(base, pos, out);
    }
    return out;
  }

 private:
  // The word and its base forms ("seized" → "seize").
  static std::vector<std::string> bases(const std::string& word, int pos) {
    std::vector<std::string> out = {word};
    std::string w = word;
    for (char* m = morphstr(w.data(), pos); m != nullptr; m = morphstr(nullptr, pos)) {
      if (std::find(out.begin(), out.end(), m) == out.end()) out.emplace_back(m);
    }
    return out;
  }

  void keep(const Synset& s, int pos, std::vector<std::string>& out) const {
    const auto known = known_.find(pos);
    for (int i = 0; known != known_.end() && i < s.wcount; ++i) {
      const std::string w = spelled(s.words[i]);
      if (known->second.count(w) && std::find(out.begin(), out.end(), w) == out.end()) {
        out.push_back(w);
      }
    }
  }

  // The synset at `offset`, its words kept, and the synsets `level` more general (or similar).
  void walk(int pos, long offset, int level, std::vector<std::string>& out) const {
    Synset* s = read_synset(pos, offset, const_cast<char*>(""));
    if (s == nullptr) return;
    keep(*s, pos, out);
    for (int i = 0; level > 0 && i < s->ptrcount; ++i) {
      const bool up = s->ptrtyp[i] == HYPERPTR || (pos == ADJ && s->ptrtyp[i] == SIMPTR);
      if (up && s->ppos[i] == pos) walk(pos, s->ptroff[i], level - 1, out);
    }
    free_synset(s);
  }

  // How often the word is used as `pos` in the tagged texts WordNet counts.
  static int uses(const std::string& word, int pos) {
    std::string w = word;
    Index* index = getindex(w.data(), pos);
    if (index == nullptr) return 0;
    int n = 0;
    for (int sense = 1; sense <= index->off_cnt; ++sense) n += GetTagcnt(index, sense);
    free_index(index);
    return n;
  }
  void look(const std::string& word, int pos, std::vector<std::string>& out) const {
    std::string w = word;
    Index* index = getindex(w.data(), pos);
    if (index == nullptr) return;
    for (int sense = 0; sense < std::min(index->off_cnt, kSenses); ++sense) {
      walk(pos, static_cast<long>(index->offset[sense]), levels(pos), out);
    }
    free_index(index);
  }

  std::map<int, std::set<std::string>> known_;  // by part of speech
};

}  // namespace

std::unique_ptr<RelatedWords> wordnet(const Lexicon& lexicon) {
  static const bool opened = wninit() == 0;
  if (!opened) return nullptr;
  return std::make_unique<WordNet>(lexicon);
}

#else

std::unique_ptr<RelatedWords> wordnet(const Lexicon&) { return nullptr; }

#endif

}  // namespace osm::behaviors
