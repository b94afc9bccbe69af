// thesis §3.5.2 (directive speech acts): what of an utterance is only the politeness around its
// request — the words before it and after it that name nothing and deny nothing.
#include "behaviors/politeness.hpp"

#include <algorithm>
#include <array>
#include <span>
#include <string>

namespace osm::behaviors {
namespace {

// The categories that say what is meant: descriptions, places, ways, amounts and denials. A word
// with none of them ("when you get a chance", "thanks in advance", "I'd be grateful if you'd")
// may be politeness; a word with one never is. A word the lexicon lists as politeness ("but",
// "sorry") is politeness whatever else it may be. A pronoun points at something: after the
// request it is one ("…, zorp it"), and before it too where a pause follows it ("zorp it, …");
// not in "would it be possible", "I'd appreciate it if you".
constexpr std::array<std::string_view, 35> kMeaningful = {
    "Color",   "Shape",   "Size",      "Nouns",    "Thing", "Rank",  "RankPost",
    "Number",  "Amount",  "Direction", "Relation", "Dont",  "IsNot", "Neither",
    "Nor",     "Except",  "Without",   "Instead",  "Halt",  "Unit",  "Degrees",
    "Turns",   "Ordinal", "Weight",    "Form",     "Again", "Other", "Same",
    "Nearest", "Between", "Count",     "All",      "Every", "OnTop", "Sense"};

// The categories that start a clause of its own: what follows one is a request too ("…, then
// blorp it"), never politeness.
constexpr std::array<std::string_view, 5> kClauseOpeners = {"Conj", "Then", "After", "Before",
                                                            "Until"};

constexpr std::array<std::string_view, 2> kPoliteness = {"Polite", "Tail"};
constexpr std::array<std::string_view, 1> kPointing = {"Pronoun"};

bool any_entry_in(const Lexicon& lexicon, const std::string& word,
                  std::span<const std::string_view> categories) {
  return std::any_of(
      lexicon.entries().begin(), lexicon.entries().end(), [&](const LexicalEntry& e) {
        return e.words.size() == 1 && e.words.front() == word &&
               std::find(categories.begin(), categories.end(), e.category) != categories.end();
      });
}

struct Word {
  std::string text;
  bool unknown = false;      // no entry covers it
  bool meaningful = false;   // an entry of a meaningful category
  bool opens = false;        // an entry that opens a clause
  bool pronoun = false;      // an entry that points back (\"it\", \"them\")
  bool after_pause = false;  // a comma, full stop or the like before it
};

// The utterance's words, each with what the lexicon says of it.
std::vector<Word> words_of(const Lexicon& lexicon, std::string_view utterance) {
  std::vector<Word> out;
  std::size_t begin = 0;
  while (begin <= utterance.size()) {
    const std::size_t end = utterance.find_first_of(",.;:!", begin);
    const std::string_view piece = utterance.substr(
        begin, end == std::string_view::npos ? std::string_view::npos : end - begin);
    const Lattice lattice = lexicon.lattice(piece);
    bool first = true;
    for (const std::string& w : lattice.words) {
      Word word{w};
      word.unknown =
          std::find(lattice.unknown.begin(), lattice.unknown.end(), w) != lattice.unknown.end();
      word.meaningful =
          any_entry_in(lexicon, w, kMeaningful) && !any_entry_in(lexicon, w, kPoliteness);
      word.opens = any_entry_in(lexicon, w, kClauseOpeners);
      word.pronoun = any_entry_in(lexicon, w, kPointing);
      word.after_pause = first && !out.empty();
      first = false;
      out.push_back(std::move(word));
    }
    if (end == std::string_view::npos) break;
    begin = end + 1;
  }
  return out;
}

std::string joined(const std::vector<Word>& words, std::size_t begin, std::size_t end) {
  std::string out;
  for (std::size_t i = begin; i < end; ++i) out += (out.empty() ? "" : " ") + words[i].text;
  return out;
}

// An act, a question or a negation: a request of its own; a phrase alone ("now the blue square")
// only when what was left out is all words it knows ("thank you! that's great. now the blue
// square"): with a word it does not know, that word may be the verb.
bool a_request(const ParseResult& r, bool left_out_known) {
  if (!r.ok()) return false;
  const std::string& form = r.tree->child("Core")->children.front().category;
  return form == "Act" || form == "Question" || form == "Negation" ||
         (form == "Objects" && left_out_known);
}

}  // namespace

std::optional<ParseResult> request_within(const Parser& parser, std::string_view utterance) {
  const std::vector<Word> w = words_of(parser.lexicon(), utterance);
  const std::size_t n = w.size();
  const bool asked = n > 0 && w.back().text == "?";
  const std::size_t last = asked ? n - 1 : n;  // (the question mark is kept)
  // How far politeness may run from the start, and from where it may run to the end.
  const auto pointing_before = [&](std::size_t i) {
    return w[i].pronoun && (i + 1 == n || w[i + 1].after_pause);
  };
  std::size_t lead = 0;
  while (lead < last && !w[lead].meaningful && !pointing_before(lead)) ++lead;
  std::size_t tail = last;
  while (tail > 0 && !w[tail - 1].meaningful && !w[tail - 1].pronoun) --tail;
  const auto unknown_in = [&](std::size_t begin, std::size_t end) {
    return std::any_of(w.begin() + static_cast<std::ptrdiff_t>(begin),
                       w.begin() + static_cast<std::ptrdiff_t>(end),
                       [](const Word& x) { return x.unknown; });
  };
  // The longest stretch that leaves every unknown word out and parses as a request. What follows
  // it begins after a pause and does not open a clause of its own; what comes before it does not
  // end in a word that opens one, nor, without a pause, in a word it does not know ("pls touch
  // …", "dont touch …": a word of the request itself, perhaps).
  for (std::size_t length = last; length > 0; --length) {
    for (std::size_t begin = 0; begin <= lead && begin + length <= last; ++begin) {
      const std::size_t end = begin + length;
      if (end < tail || (begin == 0 && end == last)) continue;
      if (unknown_in(begin, end)) continue;
      if (end < last && (!w[end].after_pause || w[end].opens)) continue;
      if (begin > 0 && (w[begin - 1].opens || w[begin].opens)) continue;
      if (begin > 0 && w[begin - 1].unknown && !w[begin].after_pause) continue;
      ParseResult r = parser.parse(joined(w, begin, end) + (asked ? " ?" : ""));
      if (a_request(r, !unknown_in(0, begin) && !unknown_in(end, last))) return r;
    }
  }
  return std::nullopt;
}

}  // namespace osm::behaviors
