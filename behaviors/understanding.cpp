// Understanding a parse tree — see understanding.hpp.
#include "behaviors/understanding.hpp"

#include <algorithm>
#include <cstdlib>

namespace osm::behaviors {
namespace {

double number(const LexicalEntry& e, const char* key) {
  return std::strtod(e.feature(key).c_str(), nullptr);
}

// What a verb the robot knows but cannot do would need ("throw", "break", "upside down").
std::string cannot(const std::string& what, const std::string& verb) {
  if (what == "throw") return "I can't throw things: I can only put them down where you say";
  if (what == "break") return "I can't " + verb + " anything: I only move things";
  if (what == "eat") return "I can't " + verb + " anything";
  if (what == "kick") return "I can't kick: I have only an arm and a hand";
  if (what == "flip") {
    return "I can't turn a token upside down: I can only turn it about the vertical";
  }
  if (what == "paint") return "I can't change a token's colour";
  if (what == "roll") return "I can't roll it: I can push it or pick it up";
  return "I can't " + verb + " anything";
}

// The manner said right after the noun phrase `np` among `objects` ("the squares slowly and the
// circles quickly"): "slow", "quick", or "".
std::string manner_of(const ParseNode& objects, const ParseNode* np) {
  for (std::size_t i = 0; i < objects.children.size(); ++i) {
    const ParseNode& c = objects.children[i];
    if (&c == np) {
      const bool next =
          i + 1 < objects.children.size() && objects.children[i + 1].category == "Manner";
      return next ? objects.children[i + 1].entry->feature("manner") : "";
    }
    if (c.category != "NP") {
      if (std::string m = manner_of(c, np); !m.empty()) return m;
    }
  }
  return {};
}

// The noun phrases of `node` (not those inside another noun phrase), as said.
std::vector<Phrase> phrases_of(const ParseNode& node) {
  std::vector<Phrase> out;
  for (const ParseNode* np : node.all("NP")) out.push_back(read_phrase(*np));
  return out;
}

// The requests of a verb (or gerund) and its objects: one per object for a one-object verb,
// one for all of them for a verb of more.
bool requests_of(const ParseNode& verb, const ParseNode& objects, std::vector<Request>& out,
                 std::string& reply) {
  if (const std::string& what = verb.entry->feature("cannot"); !what.empty()) {
    reply = cannot(what, verb.text);
    return false;
  }
  const std::vector<const ParseNode*> nps = objects.all("NP");
  const std::string& fragment = verb.entry->feature("fragment");
  const std::size_t wanted = std::strtoul(verb.entry->feature("objects").c_str(), nullptr, 10);
  if (wanted <= 1) {
    for (const ParseNode* np : nps) {
      Request& r = out.emplace_back(Request{fragment, {read_phrase(*np)}});
      r.manner = manner_of(objects, np);
      r.verb = verb.text;
    }
    return true;
  }
  std::vector<Phrase> phrases;
  for (const ParseNode* np : nps) phrases.push_back(read_phrase(*np));
  if (std::any_of(phrases.begin(), phrases.end(), [](const Phrase& p) { return p.plural; })) {
    reply = "I can " + verb.text + " only things I can tell apart, one by one";
    return false;
  }
  if (phrases.size() != wanted) {
    reply = "I can " + verb.text + " " + std::to_string(wanted) + " things at a time";
    return false;
  }
  Request& r = out.emplace_back(Request{fragment, std::move(phrases)});
  r.verb = verb.text;
  return true;
}

// A push's or a turn's ways: its direction, how far, which sense ("to the left a little",
// "a quarter turn clockwise"); false with a reply when it cannot be done.
bool read_ways(const ParseNode* ways, Request& r, std::string& reply) {
  double sense = 0, angle = 0;
  for (const ParseNode* w : ways ? ways->all("Way") : std::vector<const ParseNode*>{}) {
    if (const ParseNode* d = w->child("Direction")) {
      r.place = d->entry->feature("direction");
      sense = r.place == "left" ? 1 : r.place == "right" ? -1 : sense;
    }
    if (const ParseNode* s = w->child("Sense")) {
      if (!s->entry->feature("cannot").empty()) {
        reply = cannot(s->entry->feature("cannot"), s->text);
        return false;
      }
      sense = number(*s->entry, "sense");
    }
    const ParseNode* distance = w->child("Distance");
    const ParseNode* amount = distance ? distance->child("Amount") : w->child("Angle");
    if (distance && amount) {
      r.distance = number(*amount->entry, "distance");
      angle = number(*amount->entry, "angle");
    } else if (distance) {
      r.distance = number(*distance->child("Number")->entry, "value") *
                   number(*distance->child("Unit")->entry, "metres");
    }
    if (const ParseNode* a = w->child("Angle")) {
      if (const ParseNode* turns = a->child("Turns")) angle = number(*turns->entry, "angle");
      if (const ParseNode* n = a->child("Number")) angle = number(*n->entry, "value");
    }
  }
  if (r.fragment == "Turn") {
    r.angle = (angle > 0 ? angle : 45.0) * (sense < 0 ? -1 : 1);
    r.place.clear();
  } else if (r.place.empty()) {
    r.place = "back";  // pushed with no direction said: away from the robot
  }
  return true;
}

// The requests a directive makes ("put the red block on the blue one", "push it to the left a
// little", "stack the squares", "take the red square off"); false with a reply when it cannot
// be done.
bool directive_requests(const ParseNode& d, std::vector<Request>& out, std::string& reply);

bool directive(const ParseNode& d, std::vector<Request>& out, std::string& reply) {
  if (d.children.front().category == "Polite") return directive(d.children.back(), out, reply);
  const std::size_t before = out.size();
  if (!directive_requests(d, out, reply)) return false;
  for (std::size_t i = before; i < out.size(); ++i) {
    if (out[i].verb.empty()) out[i].verb = d.children.front().text;
  }
  return true;
}

bool directive_requests(const ParseNode& d, std::vector<Request>& out, std::string& reply) {
  const ParseNode& head = d.children.front();
  const std::string& cat = head.category;
  const std::vector<Phrase> nps = phrases_of(d);
  const std::string& fragment = head.entry->feature("fragment");
  if (const std::string& what = head.entry->feature("cannot"); !what.empty()) {
    reply = cannot(what, head.text);
    return false;
  }
  const ParseNode* place = d.child("Place");
  const ParseNode* particle = d.child("Particle");
  if (cat == "PutVerb" && place) {  // "put the red block on the blue one", "... to the left"
    Request r{fragment, {nps.front()}};
    read_place(*place, r);
    if (r.place == "under" && !r.landmark) {
      reply = "under what?";
      return false;
    }
    out.push_back(std::move(r));
  } else if (cat == "PutVerb" && d.child("Ways")) {  // "move it a little to the left": a push
    Request r{"Push", {nps.front()}};
    if (!read_ways(d.child("Ways"), r, reply)) return false;
    out.push_back(std::move(r));
  } else if (cat == "PushVerb" || cat == "TurnVerb") {
    Request r{fragment, {nps.front()}};
    if (!read_ways(d.child("Ways"), r, reply)) return false;
    if (particle && particle->entry->feature("particle") == "around") r.angle = 180;
    out.push_back(std::move(r));
  } else if (cat == "StackVerb" && place) {  // "stack the red square on the blue one"
    Request r{"Move", {nps.front()}};
    read_place(*place, r);
    out.push_back(std::move(r));
  } else if (cat == "StackVerb" || d.child("OnEachOther")) {
    out.push_back(Request{"Stack", nps});
  } else if (cat == "TakeVerb" || cat == "Unstack") {  // "take the red square off (the blue)"
    Request r{"Unstack", nps.empty() ? std::vector<Phrase>{} : std::vector<Phrase>{nps.front()}};
    if (nps.size() > 1) r.landmark = nps.back();
    if (cat == "Unstack") r.objects = nps;
    out.push_back(std::move(r));
  } else if (cat == "Give") {  // "give the red circle to me", "hand it over"
    out.push_back(Request{fragment, {nps.front()}});
  } else if (d.child("Together")) {  // "put the red square and the blue circle together"
    if (nps.size() != 2 || nps.front().plural) {
      reply = "I can put 2 things together at a time";
      return false;
    }
    out.push_back(Request{"Group", nps});
  } else if (cat == "PutVerb" && particle) {  // "put it down", "put it back"
    out.push_back(Request{"SetDown", {nps.front()}});
  } else if (cat == "PutVerb") {
    reply = "where should I " + head.text + " it?";
    return false;
  } else {  // Verb Objects, Verb Objects Particle, Stem Objects Particle
    return requests_of(head, *d.child("Objects"), out, reply);
  }
  return true;
}

// The requests of the directives of an act, in the order they are to be done: "before touching
// x, touch y" does y first.
bool act(const ParseNode& a, Understood& u) {
  std::vector<const ParseNode*> directives;
  const ParseNode& top = a.children.front();
  const std::string& form = top.category;
  if (form == "Sequence") {
    for (const ParseNode* s = &top; s;) {
      const ParseNode* nested = nullptr;
      for (const ParseNode& c : s->children) {
        if (c.category == "Directive" || c.category == "Done") directives.push_back(&c);
        if (c.category == "Sequence") nested = &c;
      }
      s = nested;
    }
    // "before touching x, touch y" and "touch y after touching x": the x first ("after
    // touching x, touch y" and "touch y before touching x" keep the order said).
    const std::string& opening = top.children.front().category;
    if (opening == "Before" || (top.child("After") && opening != "After")) {
      std::reverse(directives.begin(), directives.end());
    }
  } else if (form == "Addition") {  // together with x, do it to y: both, as said
    const ParseNode& verb = top.child("Directive")->children.front();
    if (verb.category != "Verb" || !requests_of(verb, top, u.sequence, u.reply)) {
      if (u.reply.empty()) u.reply = "I can only do one thing at a time";
      return false;
    }
    if (const std::string& f = verb.entry->feature("fragment"); f == "PickUp" || f == "HandMe") {
      u.note = "I have one hand: " + u.sequence.front().objects.front().text + " first, then " +
               u.sequence.back().objects.front().text;
    }
  } else if (form == "Replacement") {  // instead of x, do it to y: y only
    directives.push_back(top.child("Directive"));
  } else if (form == "Exclusion") {  // every one the plural fits but the exception
    if (!directive(*top.child("Directive"), u.sequence, u.reply)) return false;
    for (Request& r : u.sequence) {
      r.except = read_phrase(*top.child("NP"));
      if (r.except->one && !r.objects.empty()) r.except = inherit(*r.except, r.objects.front());
    }
    const auto plural = [](const Request& r) {
      return !r.objects.empty() && r.objects.front().plural;
    };
    if (std::none_of(u.sequence.begin(), u.sequence.end(), plural)) {
      for (Request& r : u.sequence) r.except.reset();  // "touch x, not y": just x
    }
    return true;
  } else if (form == "Instrument") {  // touch x with y: y lowered onto x, put back
    const std::vector<Phrase> nps = phrases_of(top);
    const bool with_first = top.children[1].category == "With";
    if (top.child("Verb")->entry->feature("fragment") != "Tap") {
      u.reply = "I can only touch something with something";
      return false;
    }
    Request r{"TouchWith", {nps[with_first ? 0 : 1]}};
    r.place = "on";
    r.landmark = nps[with_first ? 1 : 0];
    u.sequence.push_back(std::move(r));
    return true;
  } else if (form == "Conditional") {
    u.condition = read_phrase(*top.child("NP"));
    directives.push_back(top.child("Directive"));
  } else if (form == "Choice") {  // "pick up the blue circle or the red square": one of them
    const ParseNode& verb = *top.child("Verb");
    if (verb.entry->feature("objects") != "1" || !verb.entry->feature("cannot").empty()) {
      u.reply = "I can't " + verb.text + " one thing or another";
      return false;
    }
    u.choices = phrases_of(top);
    u.sequence.push_back({verb.entry->feature("fragment"), {u.choices.front()}});
    u.sequence.back().verb = verb.text;
    return true;
  } else if (form == "Mind") {  // "would you mind touching the red circle"
    directives.push_back(a.child("Done"));
  } else {
    directives.push_back(&top);
  }
  for (const ParseNode* d : directives) {
    if (d->category == "Done") {
      const ParseNode& verb = d->children.front();
      if (verb.category == "PutGerund") {
        Request r{verb.entry->feature("fragment"), {read_phrase(*d->child("NP"))}};
        read_place(*d->child("Place"), r);
        u.sequence.push_back(std::move(r));
      } else if (!requests_of(verb, *d->child("Objects"), u.sequence, u.reply)) {
        return false;
      }
    } else if (!directive(*d, u.sequence, u.reply)) {
      return false;
    }
  }
  return true;
}

// Numbers each request by its clause, and gives each "one" the kind of the phrase before it
// ("touch the red circle and then the blue one": the blue circle).
void link(std::vector<Request>& sequence) {
  std::optional<Phrase> before;
  const auto kind = [&](Phrase& p) {
    if (p.one && p.anaphor == Anaphor::None && before) p = inherit(p, *before);
    if (!p.anaphoric()) before = p;
  };
  for (std::size_t i = 0; i < sequence.size(); ++i) {
    Request& r = sequence[i];
    r.clause = static_cast<int>(i);
    r.bound.assign(r.objects.size(), kNoSchema);
    r.antecedent.assign(r.objects.size(), -1);
    for (std::size_t k = 0; k < r.objects.size(); ++k) {
      Phrase& p = r.objects[k];
      kind(p);
      // "pick up the green circle and put it on the blue square": what the clause before meant
      if (i > 0 && p.anaphor != Anaphor::None) r.antecedent[k] = static_cast<int>(i) - 1;
    }
    for (std::optional<Phrase>* p : {&r.landmark, &r.other}) {
      if (*p) kind(**p);
    }
  }
}

// Whether the utterance asks if the robot can do something ("can you lift the white square?",
// with no "please"), rather than asking it to.
bool asks_ability(const ParseNode& utterance) {
  bool can = false, asked = false, please = false;
  for (const ParseNode& c : utterance.children) {
    if (c.category == "Core") continue;
    for (const ParseNode* p : c.all("Polite")) {
      can = can || p->entry->feature("ability") == "yes";
      please = please || p->text == "please";
    }
    for (const ParseNode* t : c.all("Tail")) please = please || t->text == "please";
    asked = asked || !c.all("QMark").empty();
  }
  return can && asked && !please;
}

// The manner said at the end ("… slowly"), if any.
std::string closing_manner(const ParseNode& utterance) {
  const ParseNode* end = utterance.child("End");
  const std::vector<const ParseNode*> m = end ? end->all("Manner") : std::vector<const ParseNode*>{};
  return m.empty() ? "" : m.front()->entry->feature("manner");
}

}  // namespace

void read_place(const ParseNode& place, Request& r) {
  r.other.reset();
  r.landmark.reset();
  if (place.child("Between")) {
    const std::vector<Phrase> nps = phrases_of(place);
    r.place = "between";
    r.landmark = nps.front();
    r.other = nps.back();
  } else if (const ParseNode* rel = place.child("Relation")) {
    r.place = rel->entry->feature("relation");
    r.landmark = read_phrase(*place.child("NP"));
  } else if (place.child("OnTable")) {
    r.fragment = "Unstack";  // down on the table
    r.place.clear();
  } else {
    r.place = place.child("Direction")->entry->feature("direction");
  }
}

Understood understand(const ParseNode& utterance) {
  Understood u;
  const ParseNode& core = *utterance.child("Core");
  const ParseNode& top = core.children.front();
  const std::string& form = top.category;
  if (form == "Question") {
    u.question = &top;
    return u;
  }
  if (form == "Description") {
    const std::string& set = top.child("Weight")->entry->feature("set");
    u.sequence.push_back({set, {read_phrase(*top.child("NP"))}, true});
    link(u.sequence);
    return u;
  }
  if (form == "Correction") {
    if (const ParseNode* np = top.child("NP")) u.correction = read_phrase(*np);
    u.corrected_place = top.child("Place");
    return u;
  }
  if (form == "Stop") {
    u.stop = true;
    return u;
  }
  if (form == "Repeat") {
    u.repeat = true;
    return u;
  }
  if (form == "Same" || form == "Objects") {  // "do the same with x", "the red one", "now x"
    u.repeat = form == "Same";
    u.objects_alone = phrases_of(core);
    return u;
  }
  if (form == "Negation") {  // "don't touch x": what not to do; "…, touch y": that instead
    Understood instead;
    if (const ParseNode* a = core.child("Act"); a && !act(*a, instead)) {
      return instead;
    }
    Understood not_done;
    const ParseNode* d = top.child("Directive");
    if (d && !directive(*d, not_done.sequence, not_done.reply)) return not_done;
    if (!d) not_done.sequence.push_back({top.child("Verb")->entry->feature("fragment"), {}});
    if (!instead.sequence.empty()) {
      link(instead.sequence);
      return instead;
    }
    link(not_done.sequence);
    not_done.negated = true;
    return not_done;
  }
  // An act: a directive, a sequence of them, or one of the Token Test's Part V forms.
  if (top.child("Without")) {  // "touch the white circle without using your right hand"
    u.reply = "I have only one hand, my right one: I can't do that without it";
    return u;
  }
  if (!act(top, u)) return u;
  if (const ParseNode* c = core.child("Correction")) {  // "touch the blue … no, the red"
    if (const ParseNode* np = c->child("NP")) u.sequence.back().objects.back() = read_phrase(*np);
    if (const ParseNode* place = c->child("Place")) read_place(*place, u.sequence.back());
  }
  link(u.sequence);
  if (const std::string m = closing_manner(utterance); !m.empty()) {
    for (Request& r : u.sequence) {
      if (r.manner.empty()) r.manner = m;
    }
  }
  u.ability = asks_ability(utterance);
  return u;
}

}  // namespace osm::behaviors
