// Answering questions from the belief context — see questions.hpp.
#include "behaviors/questions.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include "behaviors/belief_read.hpp"
#include "behaviors/class_names.hpp"
#include "behaviors/trisk.hpp"
#include "hal/arm.hpp"

namespace osm::behaviors {
namespace {

// A category the language data names (Trisk::start checks each is a text field).
const std::string* category(const Schema& s, std::string_view field) {
  return s.history.value(Field<std::string>{field});
}

std::string number_word(std::size_t n) {
  static const std::array<const char*, 21> kWords = {
      "no",       "one",     "two",     "three",     "four",     "five",     "six",
      "seven",    "eight",   "nine",    "ten",       "eleven",   "twelve",   "thirteen",
      "fourteen", "fifteen", "sixteen", "seventeen", "eighteen", "nineteen", "twenty"};
  return n < kWords.size() ? kWords[n] : std::to_string(n);
}

// The plan fragments whose success means the verb was done to an object (for "what did you …").
std::vector<std::string> done_by(const std::string& fragment) {
  if (fragment == kPickUp) return {kPickUp, kLift, kExplore, kHandMe};
  if (fragment == kMove) return {kMove, kMoveBetween, kMoveUnder, kMoveObjectTo};
  return {fragment};
}

// The past of a verb's fragment, for "I touched …".
std::string past(const std::string& fragment) {
  if (fragment == kTap) return "touched";
  if (fragment == kPickUp || fragment == kExplore) return "picked up";
  if (fragment == kHandMe) return "handed you";
  if (fragment == kPush) return "pushed";
  if (fragment == kTurn) return "turned";
  if (fragment == kGroup) return "grouped";
  return "moved";
}

struct Asking {
  const Trisk& t;
  const BeliefContext& b;
  const Refer& refer;
  const Vocabulary& words;

  std::string said(SchemaId id) const { return describe(b, *b.schema(id), words); }
  std::vector<std::string> said(const std::vector<SchemaId>& ids) const {
    std::vector<std::string> out;
    for (SchemaId id : ids) out.push_back(said(id));
    return out;
  }
  Answer list(const std::vector<SchemaId>& ids, const std::string& none) const {
    return {ids.empty() ? none : join(said(ids)), ids};
  }
  // The phrase's referent, or what to say instead.
  SchemaId one(const Phrase& p, std::string& instead) const {
    const Referents r = refer(p);
    if (r.referent != kNoSchema) return r.referent;
    instead = r.ambiguous ? which_one(b, p, r.fit, words) : "I don't see " + p.text;
    return kNoSchema;
  }
};

// what color is the ball
Answer attribute_of(const Asking& a, SchemaId id, const std::string& field, const Phrase& p) {
  const std::string* v = category(*a.b.schema(id), field);
  if (v == nullptr) return {"I don't know its " + field, {id}};
  const std::string word = a.words.word_for(field, *v);
  return {p.text + " is " + (field == "shape" ? "a " : "") + (word.empty() ? *v : word), {id}};
}

// is the green block heavy, is it big, is it red, is the white circle a square
Answer has_property(const Asking& a, SchemaId id, const DescriptionToken& asked) {
  const std::string* v = category(*a.b.schema(id), asked.field);
  if (v == nullptr) return {"I don't know", {id}};
  if (asked.admits(*v)) return {"yes", {id}};
  const std::string word = a.words.word_for(asked.field, *v);
  const std::string it = word.empty() ? *v : word;
  return {"no, it is " + std::string(asked.field == "shape" ? "a " : "") + it, {id}};
}

// is the red square to the left of the blue circle
Answer in_relation(const Asking& a, SchemaId id, const std::string& relation, SchemaId landmark) {
  const auto at = location_of(a.b, id), there = location_of(a.b, landmark);
  if (!at || !there) return {"I don't know where they are", {id, landmark}};
  const Eigen::Vector2d d = (*at - *there).head<2>();
  const char* side = std::abs(d.y()) >= std::abs(d.x()) ? (d.y() > 0 ? "left_of" : "right_of")
                                                        : (d.x() > 0 ? "behind" : "in_front_of");
  const bool on = at->z() - there->z() > 0.02 && d.norm() < 0.04;
  const bool yes = relation == "beside"  ? d.norm() < 0.15
                   : relation == "on"    ? on
                   : relation == "under" ? there->z() - at->z() > 0.02 && d.norm() < 0.04
                                         : relation == side;
  if (yes) return {"yes", {id, landmark}};
  return {"no, it is " + (on ? std::string("on") : relation_words(side)) + " " + a.said(landmark),
          {id, landmark}};
}

// is there a black square, do you see any green circles
Answer there_is(const Asking& a, const Phrase& p) {
  Phrase every = p;
  every.plural = true;
  every.count = 0;
  const std::vector<SchemaId> fit = resolve(a.b, every, false).fit;
  std::string what = p.text;
  for (const char* det : {"a ", "an ", "any ", "the ", "some "}) {
    if (what.starts_with(det)) what = what.substr(std::string(det).size());
  }
  if (what.starts_with("anything"))
    return {fit.empty() ? "no, nothing" + what.substr(8) : "yes: " + join(a.said(fit)), fit};
  if (p.count > 0 && fit.size() != p.count) {  // "are there three white circles?"
    return {"no, there " + std::string(fit.size() == 1 ? "is " : "are ") + number_word(fit.size()),
            fit};
  }
  if (fit.empty()) return {"no, I see no " + what, {}};
  if (fit.size() == 1) return {"yes, " + a.said(fit.front()), fit};
  return {"yes, there are " + number_word(fit.size()) + ": " + join(a.said(fit)), fit};
}

// what did you touch; did you touch the red circle
Answer done_on(const Asking& a, const std::string& fragment, const Phrase* asked) {
  const std::vector<SchemaId> done = done_to(a.t, a.b, fragment);
  if (asked) {
    std::string instead;
    const SchemaId id = a.one(*asked, instead);
    if (id == kNoSchema) return {instead, {}};
    const bool yes = std::find(done.begin(), done.end(), id) != done.end();
    return {yes ? "yes" : "no, I haven't " + past(fragment) + " " + asked->text, {id}};
  }
  if (done.empty()) return {"nothing yet", {}};
  return {"I " + past(fragment) + " " + join(a.said(done)), done};
}

// which circle is the largest: the phrase with the rank
Answer ranked(const Asking& a, const ParseNode& q) {
  const ParseNode* nominal = q.child("Nominal");
  const ParseNode* plural = q.child("Plural");
  Phrase p;
  if (nominal || plural) {
    ParseNode np{"NP", nullptr, "", {}};
    np.children.push_back(*(nominal ? nominal : plural));
    p = read_phrase(np);
  }
  p.plural = false;
  p.definite = true;
  p.rank = q.child("Rank")->entry->feature("rank");
  const Referents r = resolve(a.b, p, true);
  if (r.referent == kNoSchema) return {"I see none", {}};
  return {a.said(r.referent), {r.referent}};
}

// where is the green square: the relation to the nearest other object that the robot sees, from
// its point of view (x away from it, y to its left), as places.cpp reads the relations.
Answer where(const Asking& a, SchemaId id, const std::string& phrase) {
  const auto at = location_of(a.b, id);
  if (!at) return {"I don't know where " + phrase + " is", {id}};
  SchemaId nearest = kNoSchema;
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();
  for (const auto& [other, o] : a.b.schemas()) {
    const auto there =
        o.type == SchemaType::Object && other != id ? location_of(a.b, other) : std::nullopt;
    if (!there) continue;
    const Eigen::Vector2d d = at->head<2>() - there->head<2>();
    if (nearest == kNoSchema || d.norm() < offset.norm()) {
      nearest = other;
      offset = d;
    }
  }
  if (nearest == kNoSchema) return {phrase + " is the only thing I see", {id}};
  const char* relation = std::abs(offset.y()) >= std::abs(offset.x())
                             ? (offset.y() > 0 ? " is to the left of " : " is to the right of ")
                             : (offset.x() > 0 ? " is behind " : " is in front of ");
  return {phrase + relation + a.said(nearest), {id}};
}

std::vector<SchemaId> every_object(const BeliefContext& b) {
  std::vector<SchemaId> out;
  for (const auto& [id, s] : b.schemas()) {
    if (s.type == SchemaType::Object && location_of(b, id)) out.push_back(id);
  }
  left_to_right(b, out);
  return out;
}

// "circles" for "the circles".
std::string nominal_of(const Phrase& p) {
  return p.text.starts_with("the ") ? p.text.substr(4) : p.text;
}

// The phrase a question's plural and modifiers make ("which tokens are red": the red tokens).
Phrase plural_of(const ParseNode& q, const ParseNode& plural) {
  ParseNode np{"NP", nullptr, "", {}};
  for (const ParseNode& c : q.children) {  // "which tokens are small and white?": both
    if (c.category == "Modifier") np.children.push_back(c);
  }
  np.children.push_back(plural);
  Phrase p = read_phrase(np);
  p.plural = true;
  p.text = plural.text;
  return p;
}

// What rests on `id` ("on") or what `id` rests on ("under"), as the relation words resolve them.
std::vector<SchemaId> resting(const Asking& a, const Phrase& p, const std::string& relation) {
  Phrase any;
  any.definite = false;
  any.plural = true;
  any.relation = relation;
  any.landmark = std::make_shared<const Phrase>(p);
  return resolve(a.b, any, true).fit;
}

// "are the red circle and the red square the same colour?", "is the white square the same shape
// as the white circle?", "are all the circles the same size?"
Answer alike(const Asking& a, const ParseNode& q, const std::vector<const ParseNode*>& nps) {
  const std::string& field = q.child("Attribute")->entry->feature("field");
  std::vector<SchemaId> ids;
  std::string instead;
  if (nps.size() == 1) {
    ids = resolve(a.b, read_phrase(*nps.front()), false).fit;
    if (ids.size() < 2) return {"I see only one: there is nothing to compare it with", ids};
  } else {
    for (const ParseNode* np : nps) {
      const SchemaId id = a.one(read_phrase(*np), instead);
      if (id == kNoSchema) return {instead, ids};
      ids.push_back(id);
    }
  }
  std::vector<std::string> values, each;
  for (SchemaId id : ids) {
    const std::string* v = category(*a.b.schema(id), field);
    if (v == nullptr) return {"I don't know the " + field + " of " + a.said(id), ids};
    const std::string word = a.words.word_for(field, *v);
    values.push_back(word.empty() ? *v : word);
    each.push_back(a.said(id) + " is " + (field == "shape" ? "a " : "") + values.back());
  }
  if (std::all_of(values.begin(), values.end(),
                  [&](const std::string& v) { return v == values[0]; }))
    return {"yes, " + std::string(ids.size() == 2 ? "both are " : "all are ") + values.front(),
            ids};
  return {"no: " + join(each), ids};
}

// The piles seen: objects resting on another, with what they rest on, each pile bottom first.
std::vector<std::vector<SchemaId>> piles(const Asking& a) {
  const BeliefContext& b = a.b;
  std::vector<std::vector<SchemaId>> out;
  const auto near = [&](SchemaId x, SchemaId y) {
    const auto p = location_of(b, x), q = location_of(b, y);
    return p && q && (*p - *q).head<2>().norm() < 0.04;
  };
  for (SchemaId id : every_object(b)) {
    auto pile = std::find_if(out.begin(), out.end(), [&](const std::vector<SchemaId>& pl) {
      return std::any_of(pl.begin(), pl.end(), [&](SchemaId o) { return near(o, id); });
    });
    if (pile == out.end()) {
      out.push_back({id});
    } else {
      pile->push_back(id);
    }
  }
  std::erase_if(out, [&](const std::vector<SchemaId>& pl) {
    return pl.size() < 2 || std::none_of(pl.begin(), pl.end(), [&](SchemaId id) {
             return support_of(b, id) > a.t.actions.min_support;
           });
  });
  for (std::vector<SchemaId>& pl : out) {
    std::sort(pl.begin(), pl.end(), [&](SchemaId x, SchemaId y) {
      return location_of(b, x)->z() < location_of(b, y)->z();
    });
  }
  return out;
}

// "what's at the top of the pile?", "which token is at the bottom of the stack?", "what's in the
// middle of the stack?": the highest, lowest or middle object of the pile named (or of the one
// pile seen).
Answer pile_end(const Asking& a, const ParseNode& q, const std::vector<const ParseNode*>& nps) {
  const std::string& end_named = q.child("OnTop")->entry->feature("end");
  std::vector<std::vector<SchemaId>> seen = piles(a);
  if (!nps.empty()) {
    const Phrase p = read_phrase(*nps.front());
    if (!p.pile) {  // "the top of the blue square's pile": the pile it is in
      std::string instead;
      const SchemaId id = a.one(p, instead);
      if (id == kNoSchema) return {instead, {}};
      std::erase_if(seen, [&](const std::vector<SchemaId>& pl) {
        return std::find(pl.begin(), pl.end(), id) == pl.end();
      });
    }
  }
  if (seen.empty()) return {"I see no pile", {}};
  if (seen.size() > 1) return {"there are " + number_word(seen.size()) + " piles: which one?", {}};
  const std::vector<SchemaId>& pile = seen.front();
  if (end_named == "middle" && pile.size() != 3) return {"this pile has no middle", pile};
  const SchemaId end = end_named == "top"      ? pile.back()
                       : end_named == "middle" ? pile[1]
                                               : pile.front();
  return {a.said(end), {end}};
}

// Questions about what rests on what: "is the green circle on top of anything?", "does the
// green square have anything on it?", "what's at the top of the pile?"; none for another.
std::optional<Answer> about_piles(const Asking& a, const ParseNode& q,
                                  const std::vector<const ParseNode*>& nps) {
  if (q.child("Alike")) return alike(a, q, nps);
  if ((q.child("There") || q.child("See")) && !nps.empty() && read_phrase(*nps.front()).pile) {
    // "are there any piles on the table?"
    const std::vector<std::vector<SchemaId>> seen = piles(a);
    if (seen.empty()) return Answer{"no, I see no pile", {}};
    std::vector<std::string> each;
    std::vector<SchemaId> about;
    for (const std::vector<SchemaId>& pile : seen) {
      each.push_back(a.said(pile.back()) + " on " + a.said(pile.front()));
      about.insert(about.end(), pile.begin(), pile.end());
    }
    return Answer{"yes: " + join(each), about};
  }
  if (q.child("OnTop") && !q.child("Does")) return pile_end(a, q, nps);
  if (!q.child("Anything") || nps.empty()) return std::nullopt;
  const Phrase p = read_phrase(*nps.front());
  std::string instead;
  const SchemaId id = a.one(p, instead);
  if (id == kNoSchema) return Answer{instead, {}};
  if (q.child("Does")) {  // "does X have anything on it?"
    const std::vector<SchemaId> on = resting(a, p, "on");
    if (on.empty()) return Answer{"no, nothing is on " + a.said(id), {id}};
    return Answer{"yes, " + join(a.said(on)), on};
  }
  if (const ParseNode* relation = q.child("Relation"); relation && q.child("Be")) {
    const std::string& r = relation->entry->feature("relation");
    if (r != "on" && r != "under") return std::nullopt;
    // "is X on anything?": what it rests on; "is X under anything?": what rests on it
    const std::vector<SchemaId> found = resting(a, p, r == "on" ? "under" : "on");
    if (found.empty()) {
      return Answer{r == "on" ? "no, it is on the table" : "no, nothing is on it", {id}};
    }
    return Answer{"yes, " + std::string(r == "on" ? "it is on " : "under ") + a.said(found.front()),
                  {id, found.front()}};
  }
  return std::nullopt;
}

}  // namespace

std::vector<SchemaId> done_to(const Trisk& t, const BeliefContext& b, const std::string& fragment) {
  // A pick-up that holds is a condition achieved: no fragment's outcome says so, the hand's
  // grasp does (the object's `held`).
  std::vector<SchemaId> done = fragment == kPickUp ? ever_held(b) : std::vector<SchemaId>{};
  for (const std::string& name : done_by(fragment)) {
    if (const BehaviorClass* cls = t.engine.classes().find(name)) {
      for (SchemaId id : acted_on(b, cls->id)) {
        if (std::find(done.begin(), done.end(), id) == done.end()) done.push_back(id);
      }
    }
  }
  return done;
}

std::string can_do(const Trisk& t, const std::string& fragment, SchemaId object) {
  const std::string& doing = fragment == kPickUp || fragment == kHandMe || fragment == kExplore
                                 ? std::string(kLift)
                                 : fragment;
  const BehaviorClass* cls = t.engine.classes().find(doing);
  if (cls == nullptr || t.ids().planning == nullptr) return "I don't know";
  std::vector<SchemaId> bound(cls->slots.size(), kNoSchema);
  if (!bound.empty()) bound.front() = object;
  const double p = t.ids().planning->predict(cls->id, bound).likelihood;
  if (p == t.ids().planning->config().prediction.prior_likelihood) {
    // No experience to go by: what the body says — whether the hand reaches its top from above.
    const auto at = location_of(t.engine.belief(), object);
    if (!at) return "I don't know yet: I haven't tried";
    const hal::Pose above = hal::from_above(*at + Eigen::Vector3d(0, 0, t.actions.grasp_height));
    const bool reaches = t.robot.arm.chain().inverse(above, t.robot.arm.positions()).converged;
    return reaches ? "yes, I think so: I can reach it, though I haven't tried yet"
                   : "probably not: it is out of my reach";
  }
  return p > 0.5 ? "yes, I think so" : "probably not";
}

std::string which_one(const BeliefContext& b, const Phrase& phrase,
                      const std::vector<SchemaId>& candidates, const Vocabulary& words) {
  const std::string start = "I don't know which one you mean by " + phrase.text;
  auto value = [&](SchemaId id, const std::string& field) -> std::string {
    const Schema* s = b.schema(id);
    const std::string* v = s ? category(*s, field) : nullptr;
    return v ? *v : std::string();
  };
  for (const std::string& field : kCategories) {
    const bool named = std::any_of(phrase.tokens.begin(), phrase.tokens.end(),
                                   [&](const DescriptionToken& d) { return d.field == field; });
    if (named) continue;
    std::vector<std::string> seen;
    for (SchemaId id : candidates) {
      const std::string v = value(id, field);
      if (!v.empty() && std::find(seen.begin(), seen.end(), v) == seen.end()) seen.push_back(v);
    }
    if (seen.size() < 2) continue;
    std::vector<std::string> which;
    for (const std::string& v : seen) {
      const std::string word = words.word_for(field, v);
      which.push_back("a " + (word.empty() ? v : word) + (field == "shape" ? "" : " one"));
    }
    return start + ": there is " + join(which);
  }
  for (const DescriptionToken& d : phrase.tokens) {
    const bool unsure = std::any_of(candidates.begin(), candidates.end(),
                                    [&](SchemaId id) { return !d.admits(value(id, d.field)); });
    const auto word = phrase.words.find(d.field);
    if (unsure && word != phrase.words.end()) {
      return start + ": I can't tell which one is " + (d.field == "shape" ? "a " : "") +
             word->second;
    }
  }
  return start;
}

// A question about what is on the table as a whole, or about what the robot did or holds
// ("what did you touch?", "how many squares are there?", "what do you see?"); none for another.
std::optional<Answer> about_the_table(const Asking& a, const ParseNode& q,
                                      const std::vector<const ParseNode*>& nps) {
  const BeliefContext& b = a.b;
  if (q.child("Did")) {  // "what did you touch?", "which one did you just tap?"
    const ParseNode* verb = q.child("Verb") ? q.child("Verb") : q.child("Past");
    const Phrase asked = nps.empty() ? Phrase{} : read_phrase(*nps.front());
    const Answer done =
        done_on(a, verb->entry->feature("fragment"), nps.empty() ? nullptr : &asked);
    if (q.child("Anything")) {  // "have you touched anything yet?"
      return done.about.empty() ? Answer{"no, nothing yet", {}}
                                : Answer{"yes: " + done.text, done.about};
    }
    return done;
  }
  if (q.child("Which") && q.child("Rank")) return ranked(a, q);
  if (const ParseNode* plural = q.child("Plural")) {
    const Phrase p = plural_of(q, *plural);
    const std::vector<SchemaId> fit = resolve(b, p, false).fit;
    if (q.child("Which")) return a.list(fit, "none that I see");
    if (fit.empty()) return Answer{"I see no " + plural->text, {}};
    return Answer{
        std::string(fit.size() == 1 ? "there is " : "there are ") + number_word(fit.size()), fit};
  }
  if (q.child("CountQ")) {
    Phrase p = read_phrase(*q.child("Objects")->all("NP").front());
    p.plural = true;
    const std::vector<SchemaId> fit = resolve(b, p, false).fit;
    return Answer{fit.empty() ? "I see none" : number_word(fit.size()), fit};
  }
  if (q.child("Holding") && !q.child("NP")) {
    const SchemaId held = held_object(b);
    return held == kNoSchema ? Answer{"nothing", {}}
                             : Answer{"I am holding " + a.said(held), {held}};
  }
  if (const ParseNode* attr = q.child("Attribute"); attr && q.child("There")) {
    // "what shapes are there?", "what colours are there?"
    const std::string& field = attr->entry->feature("field");
    std::vector<std::string> seen;
    for (SchemaId id : every_object(b)) {
      const std::string* v = category(*b.schema(id), field);
      if (v == nullptr) continue;
      const std::string word = a.words.word_for(field, *v);
      const std::string said = (word.empty() ? *v : word) + (field == "shape" ? "s" : "");
      if (std::find(seen.begin(), seen.end(), said) == seen.end()) seen.push_back(said);
    }
    return Answer{seen.empty() ? "I don't know" : join(seen), every_object(b)};
  }
  if (q.child("WhatBe") && q.child("Modifier")) {  // "what's blue (on the table)?": which are
    ParseNode np{"NP", nullptr, "", {*q.child("Modifier")}};
    Phrase p = read_phrase(np);
    p.definite = false;
    p.plural = true;
    return a.list(resolve(b, p, false).fit, "nothing");
  }
  if (q.child("WhatSee") || (q.child("WhatBe") && q.child("Loc"))) {
    return a.list(every_object(b), "nothing");
  }
  if (const ParseNode* weight = q.child("Weight"); weight && q.child("WhatBe")) {  // what is heavy
    std::vector<SchemaId> found;
    for (SchemaId id : every_object(b)) {
      const std::string* v = b.schema(id)->history.value(kWeight);
      if (v && *v == weight->entry->feature("weight")) found.push_back(id);
    }
    return a.list(found, "nothing I know of");
  }
  if (q.child("Anything")) {  // "is anything on the green square?": is there
    ParseNode np{"NP", nullptr, "", {}};
    for (const ParseNode& c : q.children) {
      if (c.category != "Anything" && c.category != "Post") continue;
      np.text += (np.text.empty() ? "" : " ") + c.text;
      np.children.push_back(c);
    }
    return there_is(a, read_phrase(np));
  }
  return std::nullopt;
}

// A question about what a phrase describes, as a whole ("what's on X?", "what colours are the
// squares?", "is there a X?"); none for another.
std::optional<Answer> about_a_phrase(const Asking& a, const ParseNode& q,
                                     const std::vector<const ParseNode*>& nps, const Phrase& p) {
  const BeliefContext& b = a.b;
  if (q.child("WhatBe") && q.child("Relation") && q.children.size() == 3) {  // "what's on X?"
    Phrase any;
    any.definite = false;
    any.plural = true;
    any.relation = q.child("Relation")->entry->feature("relation");
    any.landmark = std::make_shared<const Phrase>(p);
    return a.list(resolve(b, any, true).fit, "nothing");
  }
  if (p.plural && q.child("Attribute")) {  // "what colours are the squares?"
    const std::string& field = q.child("Attribute")->entry->feature("field");
    std::vector<std::string> each;
    const std::vector<SchemaId> fit = resolve(b, p, false).fit;
    for (SchemaId id : fit) {
      Phrase named;
      named.text = a.said(id);
      each.push_back(attribute_of(a, id, field, named).text);
    }
    return Answer{each.empty() ? "I see no " + nominal_of(p) : join(each), fit};
  }
  if ((q.child("There") || q.child("See")) && nps.size() == 2) {  // "is there a x and a y?"
    const Answer first = there_is(a, p), second = there_is(a, read_phrase(*nps[1]));
    const bool x = first.text.starts_with("yes"), y = second.text.starts_with("yes");
    if (x && y) return Answer{"yes, both", first.about};
    return Answer{"no: " + (x ? second.text.substr(4) : first.text.substr(4)), first.about};
  }
  if (q.child("There") || q.child("See")) return there_is(a, p);
  if (!p.definite && !p.plural && p.anaphor == Anaphor::None && q.child("Property")) {
    // "are any of the circles white?", "is a square red?": whether there is one that is
    Phrase some = p;
    const Phrase asked = read_phrase(*q.child("Property"));
    some.tokens.insert(some.tokens.end(), asked.tokens.begin(), asked.tokens.end());
    Answer found = there_is(a, some);
    if (found.about.empty()) found.text = "no, none is " + q.child("Property")->text;
    return found;
  }
  if (p.plural && q.child("Property")) {  // "are all the squares large?"
    const Phrase asked = read_phrase(*q.child("Property"));
    const std::vector<SchemaId> fit = resolve(b, p, false).fit;
    if (fit.empty() || asked.tokens.empty()) return Answer{"I see no " + nominal_of(p), {}};
    for (SchemaId id : fit) {
      const Answer one = has_property(a, id, asked.tokens.front());
      if (one.text != "yes") return Answer{"no: " + a.said(id) + " is not", fit};
    }
    return Answer{"yes", fit};
  }
  return std::nullopt;
}

// A question about the one object `id` the phrase `p` refers to ("is it on the table?", "what
// colour is it?", "is it a square?").
Answer about_one(const Asking& a, const ParseNode& q, const std::vector<const ParseNode*>& nps,
                 const Phrase& p, SchemaId id) {
  const Trisk& t = a.t;
  const BeliefContext& b = a.b;
  std::string instead;
  if (q.child("Holding")) return {held_object(b) == id ? "yes" : "no", {id}};
  if (q.child("Loc") && q.child("Be")) {  // "is the green square on the table?"
    const bool on_table = number_of(b, id, kSupport).value_or(0.0) < 0.02;
    return {on_table ? "yes" : "no, it is on top of something", {id}};
  }
  if (q.child("Than") && nps.size() == 2) {  // "is the big green circle bigger than the small one?"
    const SchemaId other = a.one(read_phrase(*nps[1]), instead);
    if (other == kNoSchema) return {instead, {id}};
    Phrase both;
    both.rank = q.child("Rank")->entry->feature("rank");
    both.definite = true;
    std::vector<SchemaId> pair = {id, other};
    const Referents r = resolve_among(b, both, pair);
    return {r.referent == id          ? "yes"
            : r.referent == kNoSchema ? "they are alike"
                                      : "no",
            {id, other}};
  }
  if (q.child("WhereBe") || q.child("Where")) return where(a, id, p.text);  // "… where X is"
  if (const ParseNode* attr = q.child("Attribute")) {
    return attribute_of(a, id, attr->entry->feature("field"), p);
  }
  if (const ParseNode* how = q.child("HowAttr")) {
    return attribute_of(a, id, how->entry->feature("field"), p);
  }
  if (const ParseNode* aff = q.child("Affordance")) {
    return {can_do(t, aff->entry->feature("fragment"), id), {id}};
  }
  if (const ParseNode* relation = q.child("Relation"); relation && nps.size() < 2) {
    // "what is the white circle sitting on?": what it rests on
    Phrase under;
    under.definite = true;
    under.relation = relation->entry->feature("relation") == "on" ? "under" : "on";
    under.landmark = std::make_shared<const Phrase>(p);
    const Referents r = resolve(b, under, true);
    if (r.referent == kNoSchema) return {"it is on the table", {id}};
    return {"it is on " + a.said(r.referent), {id, r.referent}};
  }
  if (const ParseNode* relation = q.child("Relation")) {
    const SchemaId landmark = a.one(read_phrase(*nps[1]), instead);
    if (landmark == kNoSchema) return {instead, {id}};
    return in_relation(a, id, relation->entry->feature("relation"), landmark);
  }
  if (const ParseNode* property = q.child("Property")) {
    const Phrase asked = read_phrase(*property);
    if (asked.tokens.empty()) return {"I don't know", {id}};
    return has_property(a, id, asked.tokens.front());
  }
  if (const ParseNode* nominal = q.child("Nominal")) {  // is the white circle a (big) square
    ParseNode np{"NP", nullptr, "", {*nominal}};
    for (const DescriptionToken& asked : read_phrase(np).tokens) {
      const Answer one = has_property(a, id, asked);
      if (one.text != "yes") return one;
    }
    return {"yes", {id}};
  }
  if (q.child("Describe") || q.child("WhatBe")) {
    std::string text = "that is " + a.said(id);
    if (const std::string* w = b.schema(id)->history.value(kWeight)) text += ", and it is " + *w;
    return {text, {id}};
  }
  return {"I don't know", {id}};
}

Answer answer(const Trisk& t, const BeliefContext& b, const ParseNode& q, const Refer& refer,
              const Vocabulary& words) {
  const Asking a{t, b, refer, words};
  const std::vector<const ParseNode*> nps = q.all("NP");
  if (std::optional<Answer> on_piles = about_piles(a, q, nps)) return *on_piles;
  if (std::optional<Answer> on_the_table = about_the_table(a, q, nps)) return *on_the_table;
  if (nps.empty()) return {"I don't know", {}};
  const Phrase p = read_phrase(*nps.front());
  if (std::optional<Answer> of_the_phrase = about_a_phrase(a, q, nps, p)) return *of_the_phrase;
  std::string instead;
  const SchemaId id = a.one(p, instead);
  if (id == kNoSchema) return {instead, {}};
  return about_one(a, q, nps, p, id);
}

}  // namespace osm::behaviors
