// Reading a noun phrase's meaning from its parse — see meaning.hpp.
#include "behaviors/meaning.hpp"

#include <algorithm>
#include <cstdlib>
#include <set>

namespace osm::behaviors {
namespace {

bool has(const LexicalEntry& e, const char* key, const char* value) {
  return e.feature(key) == value;
}

void add_token(Phrase& p, const std::string& field, const std::string& value,
               const std::string& word) {
  std::erase_if(p.tokens, [&](const DescriptionToken& t) { return t.field == field; });
  p.tokens.push_back({field, value});
  p.words[field] = word;
}

void add_calls(Phrase& p, const LexicalEntry& e) {
  const std::string& calls = e.feature("calls");
  for (std::size_t from = 0; from < calls.size();) {
    const std::size_t comma = std::min(calls.find(',', from), calls.size());
    p.calls.push_back(calls.substr(from, comma - from));
    from = comma + 1;
  }
}

// The rank a relation to the robot means ("in front of you": the nearest).
std::string rank_of_relation(const std::string& relation) {
  if (relation == "left_of") return "left";
  if (relation == "right_of") return "right";
  if (relation == "behind" || relation == "away_from") return "far";
  return "near";
}

void read_into(Phrase& p, const ParseNode& node);
void read_leaf(Phrase& p, const ParseNode& leaf);

// A relative clause or a place after the noun: "that is red", "behind the red square",
// "nearest you", "on the left", "that isn't yellow", "you just touched".
void read_rel(Phrase& p, const ParseNode& rel) {
  if (rel.child("IsNot")) {  // what it must not be
    Phrase not_this;
    for (const ParseNode& c : rel.children) read_into(not_this, c);
    p.unless.insert(p.unless.end(), not_this.tokens.begin(), not_this.tokens.end());
    return;
  }
  if (const ParseNode* rank = rel.child("Rank"); rank && rel.child("Than")) {
    // "that's bigger than the other one": the bigger of what the noun names
    read_leaf(p, *rank);
    return;
  }
  if (const ParseNode* past = rel.child("Past")) {
    p.done = past->entry->feature("fragment");
    return;
  }
  const ParseNode* relation = rel.child("Relation");
  const ParseNode* nearest = rel.child("Nearest");
  const ParseNode* landmark = rel.child("NP");
  const ParseNode* word = relation ? relation : nearest;
  if (word && landmark) {
    p.relation = relation ? relation->entry->feature("relation") : nearest->entry->feature("rank");
    p.landmark = std::make_shared<const Phrase>(read_phrase(*landmark));
    p.words["where"] = word->text + " " + landmark->text;
  } else if (word) {  // "... to the left of you", "nearest you"
    p.rank = relation ? rank_of_relation(relation->entry->feature("relation"))
                      : nearest->entry->feature("rank");
    p.words["where"] = rel.text;
  } else {
    for (const ParseNode& c : rel.children) read_into(p, c);
  }
}

void read_leaf(Phrase& p, const ParseNode& leaf) {
  const LexicalEntry& e = *leaf.entry;
  const std::string& cat = e.category;
  if (cat == "Det") {
    p.definite = has(e, "definite", "yes");
    if (has(e, "other", "yes")) p.anaphor = p.definite ? Anaphor::Other : Anaphor::Another;
    if (has(e, "demonstrative", "yes") && p.anaphor == Anaphor::None) p.anaphor = Anaphor::It;
  } else if (cat == "Whichever") {  // "whichever is more to the left": one of what was said
    p.definite = true;
    p.one = true;
    p.noun = "one";
  } else if (cat == "All" || cat == "Every") {
    p.plural = true;
  } else if (cat == "Pronoun") {
    p.anaphor = has(e, "other", "yes")     ? Anaphor::Other
                : has(e, "number", "many") ? Anaphor::Them
                                           : Anaphor::It;
    p.one = has(e, "other", "yes");
  } else if (cat == "Color" || cat == "Size" || cat == "Weight" || cat == "Form") {
    for (const std::string& field : kCategories) {
      if (!e.feature(field).empty()) add_token(p, field, e.feature(field), leaf.text);
    }
  } else if (cat == "Shape" || cat == "Nouns" || cat == "Thing" || cat == "Anything") {
    if (!e.feature("shape").empty()) add_token(p, "shape", e.feature("shape"), leaf.text);
    p.noun = leaf.text;
    p.plural = p.plural || cat == "Nouns";
    p.one = p.one || leaf.text == "one" || leaf.text == "ones";
    if (cat == "Anything") p.definite = false;
    add_calls(p, e);
  } else if (cat == "Rank" || cat == "RankPost") {
    p.rank = e.feature("rank");
    p.words[cat == "Rank" ? "rank" : "where"] = leaf.text;
  } else if (cat == "Other") {
    p.anaphor = p.definite ? Anaphor::Other : Anaphor::Another;
  } else if (cat == "Same") {
    p.anaphor = Anaphor::It;
  } else if (cat == "Count") {
    p.count = std::strtoul(e.feature("count").c_str(), nullptr, 10);
    p.plural = true;
  } else if (cat == "Ordinal") {
    p.ordinal = std::strtoul(e.feature("ordinal").c_str(), nullptr, 10);
    p.words["ordinal"] = leaf.text;
  }
  if (has(e, "pile", "yes")) p.pile = true;
}

void read_into(Phrase& p, const ParseNode& node) {
  if (node.entry != nullptr) {
    read_leaf(p, node);
    return;
  }
  if (node.category == "Rel") {
    read_rel(p, node);
    return;
  }
  for (const ParseNode& c : node.children) {
    if (c.category != "NP") read_into(p, c);
  }
}

// "dogs" → "dog", "boxes" → "box": the noun for one of what a plural names.
std::string singular(const std::string& noun) {
  if (noun.ends_with("xes")) return noun.substr(0, noun.size() - 2);
  if (noun.ends_with("s")) return noun.substr(0, noun.size() - 1);
  return noun;
}

}  // namespace

Phrase read_phrase(const ParseNode& np) {
  Phrase p;
  p.text = np.text;
  // "the larger of the two blue circles", "two of the squares", "the bigger one of the white
  // squares", "any of the small tokens": the inner phrase, picked from.
  if (np.child("Of") != nullptr) {
    const ParseNode* inner = np.child("NP");
    if (inner) p = read_phrase(*inner);
    p.text = np.text;
    p.plural = false;
    const std::string noun = p.noun;
    for (const ParseNode& c : np.children) {
      if (c.category != "NP") read_into(p, c);
    }
    if (p.one) {  // "one of the white squares" is a square
      p.noun = noun;
      p.one = false;
    }
    if (const ParseNode* plural = np.child("Plural")) read_into(p, *plural);
    if (np.child("Count") != nullptr) {  // "two of the squares"; "one of the red tokens": any
      p.plural = p.count > 1;
      p.definite = false;
    } else {  // "the larger of the two blue circles": one of them
      p.plural = false;
      p.count = 0;
    }
    return p;
  }
  read_into(p, np);
  if (p.noun == "anything" && p.tokens.empty()) p.noun.clear();
  if (np.child("All") != nullptr) p.count = 0;  // "all three squares": every one of them
  return p;
}

std::optional<Phrase> read_phrase(const Parser& parser, std::string_view text) {
  const ParseResult r = parser.parse(text, "NP");
  if (!r.ok()) return std::nullopt;
  return read_phrase(*r.tree);
}

Phrase inherit(const Phrase& p, const Phrase& antecedent) {
  Phrase out = p;
  // "the little green circle and then the bigger one": its order says its size
  const bool sized = p.rank == "large" || p.rank == "small";
  for (const DescriptionToken& t : antecedent.tokens) {
    const bool named =
        std::any_of(p.tokens.begin(), p.tokens.end(),
                    [&](const DescriptionToken& own) { return own.field == t.field; });
    if (named || (sized && t.field == "size")) continue;
    out.tokens.push_back(t);
    const auto word = antecedent.words.find(t.field);
    if (word != antecedent.words.end()) out.words[t.field] = word->second;
  }
  out.calls = antecedent.calls;
  out.one = false;
  // The words: the determiner, what ranks it, its size, weight and colour, and the noun.
  // ("the yellow thing, the square one": its own shape word is the noun)
  const auto own_shape = p.words.find("shape");
  const std::string noun = own_shape != p.words.end() ? own_shape->second
                           : antecedent.plural        ? singular(antecedent.noun)
                           : antecedent.noun.empty()  ? "one"
                                                      : antecedent.noun;
  out.noun = p.plural ? noun + "s" : noun;
  std::string text = p.definite ? "the" : "a";
  for (const char* field : {"ordinal", "rank", "size", "weight", "color"}) {
    const auto word = out.words.find(field);
    if (word != out.words.end()) text += " " + word->second;
  }
  out.text = text + " " + out.noun;
  if (const auto where = out.words.find("where"); where != out.words.end()) {
    out.text += " " + where->second;
  }
  return out;
}

bool restates(const Phrase& p, const Phrase& after) {
  const auto shaped = [](const Phrase& x) {
    return std::any_of(x.tokens.begin(), x.tokens.end(),
                       [](const DescriptionToken& t) { return t.field == "shape"; });
  };
  const bool what_thing = p.anaphor == Anaphor::None && !shaped(p) && shaped(after);
  if (!(after.one || what_thing) || after.anaphor != Anaphor::None || p.plural || after.plural) {
    return false;
  }
  if (!p.rank.empty() && !after.rank.empty() && p.rank != after.rank) return false;
  for (const DescriptionToken& t : after.tokens) {
    for (const DescriptionToken& own : p.tokens) {
      if (own.field == t.field && own.value != t.value) return false;
    }
  }
  return true;
}

Phrase merged(const Phrase& p, const Phrase& after) {
  Phrase out = inherit(after, p);
  out.definite = p.definite;
  return out;
}

namespace {

// The list of modifiers in a phrase's relative clause ("the circles that are red, green and
// white"), if it has one (not in a phrase inside it).
const ParseNode* several_within(const ParseNode& node) {
  for (const ParseNode& c : node.children) {
    if (c.category == "Several") return &c;
    if (c.category == "NP") continue;
    if (const ParseNode* s = several_within(c)) return s;
  }
  return nullptr;
}

// Whether the modifiers of a relative clause's list hold of one object at once: "the one that's
// white and round" (a colour and a shape: both); not "the circles that are red or white" nor
// "… red and white" (two colours: one each, the ones of either).
bool at_once(const ParseNode& several) {
  if (!several.all("Or").empty()) return false;
  std::set<std::string> named;
  for (const ParseNode* m : several.all("Modifier")) {
    for (const ParseNode& leaf : m->children) {
      if (leaf.entry == nullptr) return false;
      for (const std::string& field : kCategories) {
        if (!leaf.entry->feature(field).empty() && !named.insert(field).second) return false;
      }
    }
  }
  return true;
}

// `node` with `target` (a node inside it) replaced by `with`.
ParseNode replaced(const ParseNode& node, const ParseNode* target, const ParseNode& with) {
  if (&node == target) return with;
  ParseNode out{node.category, node.entry, "", {}};
  for (const ParseNode& c : node.children) {
    out.children.push_back(replaced(c, target, with));
    out.text += (out.children.size() == 1 ? "" : " ") + out.children.back().text;
  }
  if (node.children.empty()) out.text = node.text;
  return out;
}

}  // namespace

std::vector<Phrase> each_of(const ParseNode& np) {
  const ParseNode* several = np.child("Several");
  if (several == nullptr) {
    const ParseNode* within = several_within(np);
    if (within == nullptr || at_once(*within)) return {read_phrase(np)};
    std::vector<Phrase> out;  // "the circles that are red or white": the red ones, the white ones
    for (const ParseNode* m : within->all("Modifier"))
      out.push_back(read_phrase(replaced(np, within, *m)));
    return out;
  }
  const Phrase base = read_phrase(np);
  std::vector<Phrase> out;
  for (const ParseNode* m : several->all("Modifier")) {
    ParseNode one{"NP", nullptr, "", {}};
    for (const ParseNode& c : np.children) {
      if (c.category == "Several") {
        one.children.push_back(*m);
      } else {
        one.children.push_back(c);
      }
    }
    Phrase p = read_phrase(one);
    // "the yellow, white and green squares": one of each; "all the green and blue tokens": all
    const bool all = np.child("All") != nullptr;
    p.plural = all;
    const std::string noun =
        base.noun.ends_with("s") ? base.noun.substr(0, base.noun.size() - 1) : base.noun;
    p.noun = all ? base.noun : noun;
    p.text = (p.definite ? "the " : "a ") + m->text + " " + p.noun;
    out.push_back(std::move(p));
  }
  return out;
}

// How a relation is said ("left_of": "to the left of").
std::string relation_words(const std::string& relation) {
  static const std::map<std::string, std::string> kWords = {{"left_of", "to the left of"},
                                                            {"right_of", "to the right of"},
                                                            {"in_front_of", "in front of"},
                                                            {"away_from", "away from"},
                                                            {"beside", "next to"}};
  const auto it = kWords.find(relation);
  return it == kWords.end() ? relation : it->second;
}

}  // namespace osm::behaviors
