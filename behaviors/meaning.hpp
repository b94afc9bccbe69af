// thesis §3.5.1: what a noun phrase of Trisk's grammar (behaviors/language/grammar.cfg) says — the
// description tokens its reference process matches against the object schemas' categories, and
// what picks among the objects they fit: a superlative or comparative ("the smaller white
// circle", "the leftmost square", "the circle nearest you"), a place ("the circle behind the red
// square"), a plural ("the circles", "two squares"), or an anaphor standing for what was said,
// touched or held before ("it", "them", "the other one", "another circle", "the blue one").
// Restating modifiers ("the red block on the table", "the square that is blue") add nothing but
// their categories. A reference schema's label is its phrase's words; the Reference process
// reads the phrase back through the grammar (`read_phrase` from the NP symbol).
#pragma once
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "behaviors/history_fields.hpp"
#include "engine/belief/reference.hpp"
#include "engine/language/parser.hpp"

namespace osm::behaviors {

enum class Anaphor {
  None,
  It,       // "it", "that one", "the same one": one thing just said, touched or held
  Them,     // "them", "both of them": the things just said
  Other,    // "the other one", "the other circle": not the one just said
  Another,  // "another one", "another circle": any but the ones just said
};

struct Phrase {
  std::string text;       // the words as said: "the smaller white circle"
  bool definite = true;   // "the": one best match; "a": any
  bool plural = false;    // every object it fits: "the circles", "all the squares"
  std::size_t count = 0;  // "two circles": how many of them (0: as many as it fits)
  // The categories it names (colour, size, shape, weight), and the word said for each field.
  std::vector<DescriptionToken> tokens;
  std::map<std::string, std::string> words;
  std::string noun;  // the noun said ("circle", "one", "tokens")
  // An order over what it fits, whose first is meant: small, large, left, right, near, far,
  // heavy, light ("the smaller", "the leftmost", "the nearest").
  std::string rank;
  // A relation to a landmark ("behind the red square": behind; "nearest the red square": near;
  // "farthest from it": far), or to the robot when `landmark` is null ("in front of you").
  std::string relation;
  std::shared_ptr<const Phrase> landmark;
  Anaphor anaphor = Anaphor::None;
  bool one = false;  // its noun is "one": its kind is that of what was said before
  // "the second circle from the left": which of its order (1: the first; 0: not said).
  std::size_t ordinal = 0;
  // "a circle that is not blue", "every square that isn't yellow": what it must not be.
  std::vector<DescriptionToken> unless;
  // "the circle you just touched": the plan fragment the robot did to it (the newest such).
  std::string done;
  bool pile = false;  // "the pile", "the stacks": what rests on something and what it rests on
  // The words the person names such things by ("tokens": squares and circles; lexicon `calls=`).
  std::vector<std::string> calls;

  bool anaphoric() const { return anaphor != Anaphor::None || one || !done.empty(); }
  // Whether it picks among what it fits by an order or a place.
  bool ranked() const { return !rank.empty() || !relation.empty() || ordinal > 0; }
};

// The categorical attributes a noun phrase's description tokens may name (thesis §3.5.1): what
// the colour, size and shape categorisers and the weighing write.
inline const std::array<std::string, 4> kCategories = {
    std::string(kColor.name), std::string(kSize.name), std::string(kShape.name),
    std::string(kWeight.name)};

// How a relation is said ("left_of": "to the left of").
std::string relation_words(const std::string& relation);

// The meaning of an NP node of a parse tree.
Phrase read_phrase(const ParseNode& np);
// The meaning of `text` parsed as a noun phrase alone; none if it is not one.
std::optional<Phrase> read_phrase(const Parser& parser, std::string_view text);

// `p` (whose noun is "one", or a pronoun-like "the other one") given the kind of `antecedent`:
// the categories it does not name itself taken from it ("the blue one" after "the large red
// circle": the large blue circle), its words rewritten so they read alone.
Phrase inherit(const Phrase& p, const Phrase& antecedent);

// "the green piece, the square one", "the green thing, the square": whether `after` restates `p`
// (its noun is "one", or `p` names no shape and `after` one — a thing, then what thing — and no
// category it names differs from one `p` names), and `p` with what it adds.
bool restates(const Phrase& p, const Phrase& after);
Phrase merged(const Phrase& p, const Phrase& after);

// "the yellow, white and green squares": a phrase for each of its modifiers (just itself when
// it has no such list).
std::vector<Phrase> each_of(const ParseNode& np);

}  // namespace osm::behaviors
