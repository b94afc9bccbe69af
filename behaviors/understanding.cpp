// Understanding a parse tree — see understanding.hpp.
#include "behaviors/understanding.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>

#include "behaviors/class_names.hpp"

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
  if (what == "paint") return "I can't " + verb + " things: I can't change a token's colour";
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

// `node`'s noun phrases (not those inside one) and the words between them, in order.
void units(const ParseNode& node, std::vector<const ParseNode*>& out) {
  for (const ParseNode& c : node.children) {
    if (c.category == "NP" || c.entry != nullptr) {
      out.push_back(&c);
    } else {
      units(c, out);
    }
  }
}

// The noun phrases of `node` (not those inside another noun phrase), as said — "the yellow and
// the white squares" one for each; "the green piece, the square one" (nothing between them) one;
// "the squares: the yellow one and the red one" the two it lists — each with the manner said
// after it.
std::vector<std::pair<Phrase, std::string>> phrases_with_manners(const ParseNode& node) {
  std::vector<const ParseNode*> in_order;
  units(node, in_order);
  std::vector<std::pair<Phrase, std::string>> out;
  bool next_to = false;          // the last unit was a noun phrase
  std::optional<Phrase> listed;  // a plural its "ones" go on to list
  for (const ParseNode* u : in_order) {
    if (u->category != "NP") {
      next_to = false;
      continue;
    }
    for (Phrase& p : each_of(*u)) {
      if (listed && p.one && p.anaphor == Anaphor::None) {
        if (!out.empty() && out.back().first.plural) out.pop_back();
        p = inherit(p, *listed);
      } else if (next_to && !out.empty() && restates(out.back().first, p)) {
        out.back().first = merged(out.back().first, p);
        continue;
      } else if (next_to && !out.empty() && restates(p, out.back().first)) {
        out.back().first = merged(p, out.back().first);
        continue;
      }
      if (p.plural) listed = p;
      out.emplace_back(std::move(p), manner_of(node, u));
    }
    next_to = true;
  }
  return out;
}

std::vector<Phrase> phrases_of(const ParseNode& node) {
  std::vector<Phrase> out;
  for (auto& [p, manner] : phrases_with_manners(node)) out.push_back(std::move(p));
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
  const std::string& fragment = verb.entry->feature("fragment");
  const std::size_t wanted = std::strtoul(verb.entry->feature("objects").c_str(), nullptr, 10);
  if (wanted <= 1) {
    for (auto& [phrase, manner] : phrases_with_manners(objects)) {
      Request& r = out.emplace_back(Request{fragment, {std::move(phrase)}});
      r.manner = manner;
      r.verb = verb.text;
    }
    return true;
  }
  std::vector<Phrase> phrases = phrases_of(objects);
  if (phrases.size() == 1 && phrases.front().anaphor == Anaphor::Them) {
    // "group them": the two just said, bound when the request is made (language.cpp)
    Request& r = out.emplace_back(Request{fragment, std::move(phrases)});
    r.verb = verb.text;
    return true;
  }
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
  if (const ParseNode* shove = ways ? ways->child("Shove") : nullptr) {  // "give it a push"
    r.distance = number(*shove->entry, "distance");
  }
  for (const ParseNode* w : ways ? ways->all("Way") : std::vector<const ParseNode*>{}) {
    while (const ParseNode* inner = w->child("Way")) w = inner;  // "just a little"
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
  if (r.fragment == kTurn) {
    // "turn it back" with no angle or sense said: the turn before undone (language.cpp)
    const bool back = r.place == "back" && angle == 0 && sense == 0;
    r.angle = (angle > 0 ? angle : 45.0) * (sense < 0 ? -1 : 1);
    r.place = back ? "back" : "";
    r.distance = 0;  // ("a bit to the right": a turn has no distance)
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

// What a directive says, read once for the readers of its kinds below.
struct Directive {
  const ParseNode& d;
  const std::string& cat;  // its verb's category
  const std::vector<Phrase>& nps;
  const std::string& fragment;  // its verb's
  const ParseNode* place;
  const ParseNode* particle;
};

// The requests of a directive that moves an object to a place or by a way (put, slide, push,
// turn, give it a push): true once read, false when refused (with `reply`), none for another.
std::optional<bool> moving_requests(const Directive& v, std::vector<Request>& out,
                                    std::string& reply) {
  const ParseNode& d = v.d;
  const std::string& cat = v.cat;
  const std::vector<Phrase>& nps = v.nps;
  const ParseNode* place = v.place;
  const ParseNode* particle = v.particle;
  const std::string& fragment = v.fragment;
  if (cat == "PutVerb" && place && d.child("Slide") && place->child("Direction")) {
    Request r{kPush, {nps.front()}};  // "move it to the right by sliding it": a push
    r.place = place->child("Direction")->entry->feature("direction");
    out.push_back(std::move(r));
  } else if (cat == "PutVerb" && place) {  // "put the red block on the blue one", "... to the left"
    // ("put the red circle, the one on the table, on the blue square": one phrase)
    ParseNode said{"Objects", nullptr, "", {}};
    for (const ParseNode& c : d.children) {  // ("put x, y and z next to w": each of them)
      if (c.category == "NP" || c.category == "Objects") said.children.push_back(c);
    }
    for (Phrase& p : phrases_of(said)) {
      Request r{fragment, {std::move(p)}};
      read_place(*place, r);
      if (r.place == "under" && !r.landmark) {
        reply = "under what?";
        return false;
      }
      out.push_back(std::move(r));
    }
  } else if (cat == "PutVerb" && d.child("Ways")) {  // "move it a little to the left": a push
    Request r{kPush, {nps.front()}};
    if (!read_ways(d.child("Ways"), r, reply)) return false;
    out.push_back(std::move(r));
  } else if (cat == "PushVerb" || cat == "TurnVerb" || (cat == "Give" && d.child("Ways"))) {
    // "give it a quarter turn": a turn; "give it a push to the left": a push
    // ("turn the white square and then the red one": each, the same way)
    const ParseNode* ways = d.child("Ways");
    const bool turn =
        cat == "TurnVerb" ||
        (cat == "Give" && (!ways->all("Angle").empty() || !ways->all("Sense").empty()));
    for (const Phrase& p : nps) {
      Request r{cat == "Give" ? (turn ? kTurn : kPush) : fragment, {p}};
      if (!read_ways(&d, r, reply)) return false;
      if (particle && particle->entry->feature("particle") == "around" && !ways) r.angle = 180;
      // "turn it back": the other way round from the turn before (language.cpp)
      if (particle && particle->entry->feature("particle") == "back") r.place = "back";
      out.push_back(std::move(r));
    }
  } else if (cat == "Give" && d.child("Shove")) {  // "give it a push"; "give it a tap": a touch
    const std::string& named = d.child("Shove")->entry->feature("fragment");
    Request r{named.empty() ? std::string(kPush) : named, {nps.front()}};
    if (named.empty() && !read_ways(&d, r, reply)) return false;
    out.push_back(std::move(r));
  } else {
    return std::nullopt;
  }
  return true;
}

// The requests of a directive about piles (stack, take off, unstack, pick up): true once read,
// none for another.
std::optional<bool> pile_requests(const Directive& v, std::vector<Request>& out) {
  const ParseNode& d = v.d;
  const std::string& cat = v.cat;
  const std::vector<Phrase>& nps = v.nps;
  const ParseNode* place = v.place;
  const ParseNode* particle = v.particle;
  if (cat == "StackVerb" && place) {  // "stack the red square on the blue one"
    Request r{kMove, {nps.front()}};
    read_place(*place, r);
    out.push_back(std::move(r));
  } else if (cat == "StackVerb" || d.child("OnEachOther")) {
    // ("stack the green square with the white square": both)
    Request r{kStackAct, d.child("Objects") ? phrases_of(*d.child("Objects")) : nps};
    if (const ParseNode* end = d.child("OnTop")) {  // "with the red one on top"
      // ("… with the blue one at the bottom and the yellow one on top": the other end too)
      const bool both = d.all("OnTop").size() == 2 && nps.size() >= 2;
      r.place = end->entry->feature("end");
      r.landmark = nps[nps.size() - (both ? 2 : 1)];
      if (both) r.other = nps.back();
      for (std::optional<Phrase>* p : {&r.landmark, &r.other}) {
        if (*p && (*p)->one && !r.objects.empty()) *p = inherit(**p, r.objects.front());
      }
    }
    out.push_back(std::move(r));
  } else if (cat == "TakeVerb" && particle && particle->entry->feature("particle") != "down") {
    Request r{kPickUp, {nps.front()}};  // "pick it up", "lift it up": not off something
    out.push_back(std::move(r));
  } else if (cat == "TakeVerb" || cat == "Unstack") {  // "take the red square off (the blue)"
    // the one on the other: "the blue one off the yellow one"; "the blue square and the red
    // square off the green one": each of them
    const bool off = nps.size() > 1 && !nps.back().pile;
    const std::size_t each = cat == "TakeVerb" && off ? nps.size() - 1 : 1;
    for (std::size_t i = 0; i < each; ++i) {
      Request r{kUnstackAct, nps.empty() ? std::vector<Phrase>{} : std::vector<Phrase>{nps[i]}};
      if (off) {
        r.landmark = nps.back();
        r.objects.front().relation = "on";
        r.objects.front().landmark = std::make_shared<const Phrase>(nps.back());
      }
      if (cat == "Unstack") r.objects = nps;
      out.push_back(std::move(r));
    }
  } else {
    return std::nullopt;
  }
  return true;
}

bool directive_requests(const ParseNode& d, std::vector<Request>& out, std::string& reply) {
  const ParseNode& head = d.children.front();
  const std::string& cat = head.category;
  const std::vector<Phrase> nps = phrases_of(d);
  const std::string& fragment = head.entry ? head.entry->feature("fragment") : "";
  if (head.entry == nullptr) {  // AnyVerb: the verb below
    reply = "I can't do that";
    return false;
  }
  if (const std::string& what = head.entry->feature("cannot"); !what.empty()) {
    reply = cannot(what, head.text);
    return false;
  }
  const ParseNode* place = d.child("Place");
  const ParseNode* particle = d.child("Particle");
  const Directive v{d, cat, nps, fragment, place, particle};
  if (const std::optional<bool> read = moving_requests(v, out, reply)) return *read;
  if (const std::optional<bool> read = pile_requests(v, out)) return *read;
  if (cat == "Give") {  // "give the red circle to me", "hand it over"
    out.push_back(Request{fragment, {nps.front()}});
  } else if (d.child("Together")) {  // "put the red square and the blue circle together"
    const bool them = nps.size() == 1 && nps.front().anaphor == Anaphor::Them;  // bound later
    if (!them && (nps.size() != 2 || nps.front().plural)) {
      reply = "I can put 2 things together at a time";
      return false;
    }
    out.push_back(Request{kGroup, nps});
  } else if (cat == "PutVerb" && particle) {  // "put it down", "put it back"
    out.push_back(Request{kSetDown, {nps.front()}});
  } else if (cat == "PutVerb") {
    reply = "where should I " + head.text + " it?";
    return false;
  } else if (place) {  // "touch the red ball to the left"
    reply = "I can't " + head.text + " something somewhere";
    return false;
  } else {  // Verb Objects, Verb Objects Particle, Stem Objects Particle
    return requests_of(head, *d.child("Objects"), out, reply);
  }
  return true;
}

// A gerund's phrase as the directive it names: "pushing the red circle to the left" as "push
// the red circle to the left".
ParseNode as_directive(const ParseNode& done) {
  ParseNode d = done;
  d.category = "Directive";
  // "once you've touched the red square": as "touch the red square"
  const std::string& first = d.children.front().category;
  if (first == "YouHave" || first == "You") d.children.erase(d.children.begin());
  std::string& verb = d.children.front().category;
  verb = verb == "Gerund" || verb == "Past" ? "Verb" : verb.substr(0, verb.size() - 6) + "Verb";
  return d;
}

// "touch every circle but the red one": every one the plural fits but the exceptions ("touch x,
// not y": just x).
bool exclusion(const ParseNode& top, Understood& u) {
  const ParseNode* d = top.child("Directive");
  if (!directive(*d, u.sequence, u.reply)) return false;
  std::vector<Phrase> except;
  for (const ParseNode& c : top.children) {
    if (&c == d) continue;
    for (const Phrase& p :
         c.category == "NP" ? std::vector<Phrase>{read_phrase(c)} : phrases_of(c)) {
      except.push_back(p);
    }
  }
  for (Request& r : u.sequence) {
    for (Phrase p : except) {
      if (p.one && !r.objects.empty()) p = inherit(p, r.objects.front());
      r.except.push_back(p);
    }
  }
  const auto plural = [](const Request& r) {
    return !r.objects.empty() && r.objects.front().plural;
  };
  if (std::none_of(u.sequence.begin(), u.sequence.end(), plural)) {
    for (Request& r : u.sequence) r.except.clear();  // "touch x, not y": just x
  }
  return true;
}

// "touch x with y": y lowered onto x and put back.
bool instrument(const ParseNode& top, Understood& u) {
  const std::vector<Phrase> nps = phrases_of(top);
  const bool with_first = top.children[1].category == "With";
  if (top.child("Verb")->entry->feature("fragment") != kTap) {
    u.reply = "I can only touch something with something";
    return false;
  }
  Request r{kTouchWith, {nps[with_first ? 0 : 1]}};
  r.place = "on";
  r.landmark = nps[with_first ? 1 : 0];
  u.sequence.push_back(std::move(r));
  return true;
}

// The requests of an act's directives, taken in `directives`' order, or the other way round
// (`reversed`: "before touching x, touch y" does y first); an elliptic one ("… and the yellow one
// on the red one", "touch the green square after the yellow circle") repeats the request said
// before it for its own object.
bool requests_in_order(const std::vector<const ParseNode*>& directives, Understood& u,
                       bool reversed) {
  std::vector<std::size_t> starts;  // where each directive's requests begin
  for (const ParseNode* d : directives) {
    starts.push_back(u.sequence.size());
    if (d->category == "Elliptic" ||
        d->category == "Elided") {  // "… and the yellow one on the red one": the verb before
      if (u.sequence.empty()) return false;
      // ("… and then the red one": the same place or way; "… and the blue one right": its own)
      Request r = u.sequence.back();
      // ("push the green circle back, then left": the same object)
      if (const ParseNode* np = d->child("NP")) r.objects = {read_phrase(*np)};
      if (const ParseNode* place = d->child("Place")) read_place(*place, r);
      if (const ParseNode* ways = d->child("Ways"); ways && !read_ways(ways, r, u.reply)) {
        return false;
      }
      u.sequence.push_back(std::move(r));
    } else if (d->category == "Done") {  // "touching x", "sliding x to the left": as "touch x"
      if (!directive(as_directive(*d), u.sequence, u.reply)) return false;
    } else if (!directive(*d, u.sequence, u.reply)) {
      return false;
    }
  }
  if (reversed) {
    std::vector<Request> order;
    starts.push_back(u.sequence.size());
    for (std::size_t k = directives.size(); k-- > 0;) {
      order.insert(order.end(), u.sequence.begin() + static_cast<std::ptrdiff_t>(starts[k]),
                   u.sequence.begin() + static_cast<std::ptrdiff_t>(starts[k + 1]));
    }
    u.sequence = std::move(order);
  }
  return true;
}

// The requests of the directives of an act, in the order they are to be done: "before touching
// x, touch y" does y first.
bool act(const ParseNode& a, Understood& u) {
  std::vector<const ParseNode*> directives;
  bool reversed = false;
  const ParseNode& top = a.children.front();
  const std::string& form = top.category;
  if (form == "Sequence") {
    for (const ParseNode* s = &top; s;) {
      const ParseNode* nested = nullptr;
      for (const ParseNode& c : s->children) {
        if (c.category == "Directive" || c.category == "Done" || c.category == "Elliptic" ||
            c.category == "Elided") {
          directives.push_back(&c);
        }
        if (c.category == "Sequence") nested = &c;
      }
      s = nested;
    }
    // "put x and y next to z": the place said once, after the last (not "put x" and "y next
    // to z": a put with no place is no request)
    if (directives.size() == 2 && directives[0]->category == "Directive" &&
        directives[0]->children.front().category == "PutVerb" && !directives[0]->child("Place") &&
        directives[0]->child("Objects") && directives[1]->category == "Elliptic" &&
        directives[1]->child("Place")) {
      const ParseNode together{"Directive",
                               nullptr,
                               top.text,
                               {directives[0]->children.front(), *directives[0]->child("Objects"),
                                *directives[1]->child("NP"), *directives[1]->child("Place")}};
      return directive(together, u.sequence, u.reply);
    }
    // "before touching x, touch y", "touch y after touching x", "touch y, but first touch x",
    // "don't touch y until you've touched x": the x first ("after touching x, touch y" and
    // "touch y before touching x" keep the order said).
    const std::string& opening = top.children.front().category;
    reversed = opening == "Before" || (top.child("After") && opening != "After") ||
               top.child("Later") || top.child("Until");
  } else if (form == "Addition") {  // together with x, do it to y: both, as said
    const ParseNode& verb = top.child("Directive")->children.front();
    if (verb.category != "Verb" || !requests_of(verb, top, u.sequence, u.reply)) {
      if (u.reply.empty()) u.reply = "I can only do one thing at a time";
      return false;
    }
    if (const std::string& f = verb.entry->feature("fragment"); f == kPickUp || f == kHandMe) {
      u.note = "I have one hand: " + u.sequence.front().objects.front().text + " first, then " +
               u.sequence.back().objects.front().text;
    }
  } else if (form == "Replacement") {  // instead of x, do it to y: y only
    directives.push_back(top.child("Directive"));
  } else if (form == "Exclusion") {  // every one the plural fits but the exceptions
    return exclusion(top, u);
  } else if (form == "Instrument") {  // touch x with y: y lowered onto x, put back
    return instrument(top, u);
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
  } else if (form == "First") {  // "first, touch the white circle": a first with no second
    directives.push_back(a.child("Directive"));
  } else if (form == "Of") {  // "of the circles, touch the red one": the one a circle
    directives.push_back(a.child("Directive"));
    u.context = read_phrase(*a.child("NP"));
  } else {
    directives.push_back(&top);
  }
  if (!requests_in_order(directives, u, reversed)) return false;
  if (u.condition) {  // "if there's a red circle, touch it": "it" is the one there is
    Phrase there = *u.condition;
    there.definite = true;
    for (const char* article : {"a ", "an "}) {
      if (there.text.starts_with(article)) {
        there.text = "the " + there.text.substr(std::strlen(article));
      }
    }
    for (Request& r : u.sequence) {
      for (Phrase& p : r.objects) {
        if (p.anaphor == Anaphor::It && p.tokens.empty()) p = there;
      }
    }
  }
  if (a.child("Except") && a.child("First") && !u.sequence.empty()) {
    // "touch the red circle and the green circle, but the green one first"
    Phrase first = read_phrase(*a.child("NP"));
    if (first.one && !u.sequence.front().objects.empty()) {
      first = inherit(first, u.sequence.front().objects.front());
    }
    std::stable_partition(u.sequence.begin(), u.sequence.end(), [&](const Request& r) {
      return !r.objects.empty() && r.objects.front().text == first.text;
    });
  }
  return true;
}

// Numbers each request by its clause, and gives each "one" the kind of the phrase before it
// ("touch the red circle and then the blue one": the blue circle).
void link(std::vector<Request>& sequence, std::optional<Phrase> before = std::nullopt) {
  const auto kind = [&](Phrase& p) {
    if (p.one && p.anaphor == Anaphor::None && before) p = inherit(p, *before);
    if (!p.anaphoric()) before = p;
  };
  for (std::size_t i = 0; i < sequence.size(); ++i) {
    Request& r = sequence[i];
    r.clause = static_cast<int>(i);
    r.bound.assign(r.objects.size(), kNoSchema);
    r.antecedent.assign(r.objects.size(), -1);
    r.grounds.assign(r.objects.size(), -1);
    for (std::size_t k = 0; k < r.objects.size(); ++k) {
      Phrase& p = r.objects[k];
      kind(p);
      // "pick up the green circle and put it on the blue square": what the clause before meant
      if (i > 0 && p.anaphor != Anaphor::None) r.antecedent[k] = static_cast<int>(i) - 1;
      // "pick up the blue square and then the square nearest to it"
      if (i > 0 && p.landmark && p.landmark->anaphor == Anaphor::It) {
        r.grounds[k] = static_cast<int>(i) - 1;
      }
    }
    // "put the white square on the red square and the green one on top of that"
    if (i > 0 && r.landmark && r.landmark->anaphor == Anaphor::It) {
      r.landmark_from = static_cast<int>(i) - 1;
    }
    for (std::optional<Phrase>* p : {&r.landmark, &r.other}) {
      if (*p) kind(**p);
    }
  }
}

// What "don't …" asks not to do: "don't touch the red circle", "don't move anything", "don't
// touch the red circle or the red square", "touch neither … nor …", "leave the green circle alone".
Understood not_to_do(const ParseNode& negation) {
  Understood u;
  const ParseNode* verb = negation.child("AnyVerb");
  if (const ParseNode* d = negation.child("Directive")) {
    if (!directive(*d, u.sequence, u.reply)) {  // "don't move the yellow circle": no place needed
      u.reply.clear();
      const ParseNode& v = d->children.front().category == "Polite"
                               ? d->children.back().children.front()
                               : d->children.front();
      for (const Phrase& p : phrases_of(*d)) {
        Request& r =
            u.sequence.emplace_back(Request{v.entry ? v.entry->feature("fragment") : "", {p}});
        r.verb = v.text;
      }
    }
  } else if (const ParseNode* choice = negation.child("Choice")) {
    for (const Phrase& p : phrases_of(*choice)) {
      Request& r =
          u.sequence.emplace_back(Request{choice->child("Verb")->entry->feature("fragment"), {p}});
      r.verb = choice->child("Verb")->text;
    }
  } else if (verb) {  // "don't move anything", "touch neither x nor y"
    const ParseNode& v = verb->children.front();
    std::vector<Phrase> objects = phrases_of(negation);
    if (objects.empty()) objects.push_back(Phrase{});
    for (const Phrase& p : objects) {
      Request& r = u.sequence.emplace_back(Request{v.entry->feature("fragment"), {p}});
      r.verb = v.text;
    }
  } else {  // "leave the green circle alone"
    for (const Phrase& p : phrases_of(negation)) {
      Request& r = u.sequence.emplace_back(Request{"", {p}});
      r.verb = "touch";
    }
  }
  link(u.sequence);
  u.negated = true;
  return u;
}

// Whether the utterance asks if the robot can do something ("can you lift the white square?",
// with no "please"), rather than asking it to.
bool asks_ability(const ParseNode& utterance, const std::vector<Request>& sequence) {
  bool can = false, other = false;
  for (const ParseNode* p : utterance.all("Polite")) {
    (p->entry->feature("ability") == "yes" ? can : other) = true;
  }
  for (const ParseNode* t : utterance.all("Tail")) other = other || t->text == "please";
  const bool asked = !utterance.all("QMark").empty();
  // "can you push it to the left?", "hey, can you …?", "can you … please?": a request
  const bool bare = sequence.size() == 1 && sequence.front().place.empty() &&
                    sequence.front().distance == 0 && sequence.front().angle == 0;
  return can && asked && !other && bare;
}

// The manner said before or after the request ("gently push …", "… slowly"), if any.
std::string closing_manner(const ParseNode& utterance) {
  for (const char* part : {"Lead", "End"}) {
    const ParseNode* p = utterance.child(part);
    const std::vector<const ParseNode*> m = p ? p->all("Manner") : std::vector<const ParseNode*>{};
    if (!m.empty()) return m.front()->entry->feature("manner");
  }
  return {};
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
    r.fragment = kUnstackAct;  // down on the table
    r.place.clear();
  } else if (const ParseNode* direction = place.child("Direction")) {
    r.place = direction->entry->feature("direction");
  }
}

void correct_place(const ParseNode& node, Request& r) {
  if (node.category == "Way") {  // "push it left, er, right I mean"
    const ParseNode ways{"Ways", nullptr, node.text, {node}};
    std::string unused;  // (a direction: always read)
    read_ways(&ways, r, unused);
    return;
  }
  static const std::map<std::string, std::string> kSide = {
      {"left", "left_of"}, {"right", "right_of"}, {"back", "behind"}, {"forward", "in_front_of"}};
  const ParseNode* direction = node.child("Direction");
  const bool beside_landmark = r.landmark && (r.place == "left_of" || r.place == "right_of" ||
                                              r.place == "behind" || r.place == "in_front_of");
  if (direction && beside_landmark && node.children.size() == 1) {
    r.place = kSide.at(direction->entry->feature("direction"));  // the same landmark
    return;
  }
  // "put it behind the white square, no, in front of it": "it" is the landmark said before
  const std::optional<Phrase> before = r.landmark;
  read_place(node, r);
  if (before && r.landmark && r.landmark->anaphor == Anaphor::It && r.landmark->tokens.empty()) {
    r.landmark = before;
  }
}

namespace {

// The phrase a correction names: its last ("no, not the circle, the white square").
const ParseNode* corrected_phrase(const ParseNode& correction) {
  const ParseNode* last = nullptr;
  for (const ParseNode& c : correction.children) {
    if (c.category == "NP") last = &c;
  }
  return last;
}

// What a correction changes: its phrase, place or way (`Correction -> No Correction`: the
// innermost).
const ParseNode* corrected_place(const ParseNode& correction) {
  if (const ParseNode* place = correction.child("Place")) return place;
  return correction.child("Way");
}

const ParseNode& innermost(const ParseNode& correction) {
  const ParseNode* c = &correction;
  while (const ParseNode* inner = c->child("Correction")) c = inner;
  return *c;
}

// "first the yellow square, then the green circle, touch them", "both white ones, touch them":
// the act's "them" (or "it") the objects named first, one request each for a one-object verb.
Understood topic(const ParseNode& core) {
  Understood u;
  if (!act(*core.child("Act"), u)) return u;
  const std::vector<Phrase> named = phrases_of(core.children.front());
  std::vector<Request> out;
  bool pointed = false;
  for (Request& r : u.sequence) {
    const bool pointing =
        r.objects.size() == 1 && r.objects.front().tokens.empty() &&
        (r.objects.front().anaphor == Anaphor::Them || r.objects.front().anaphor == Anaphor::It);
    pointed = pointed || pointing;
    if (!pointing) {
      out.push_back(r);
    } else if (const bool together =
                   r.fragment == kGroup || r.fragment == kStackAct || r.fragment == kUnstackAct;
               r.objects.front().anaphor == Anaphor::Them && !together) {
      for (const Phrase& p : named) {
        Request each = r;
        each.objects = {p};
        out.push_back(std::move(each));
      }
    } else {
      r.objects = named;
      out.push_back(r);
    }
  }
  if (!pointed || named.empty()) {  // "the block, touch the ball": the block left to no act
    Understood refused;
    refused.reply = "I don't know what you want done with " +
                    (named.empty() ? std::string("that") : named.front().text);
    return refused;
  }
  u.sequence = std::move(out);
  link(u.sequence);
  return u;
}

}  // namespace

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
    const ParseNode& c = innermost(top);
    if (c.child("Directive")) {  // "no, scratch that, touch the blue one": a request anew
      u.stop = true;             // instead of what runs ("never mind, put it back")
      if (requests_in_order({c.child("Directive")}, u, false)) link(u.sequence);
      return u;
    }
    if (const ParseNode* np = corrected_phrase(c)) u.correction = read_phrase(*np);
    u.corrected_place = corrected_place(c);
    return u;
  }
  if (form == "Stop") {  // "never mind the blue circle, just tap the green one": then the act
    u.stop = true;
    if (const ParseNode* a = core.child("Act"); a && act(*a, u)) link(u.sequence);
    return u;
  }
  if (form == "Repeat") {
    u.repeat = true;
    return u;
  }
  if (form == "Objects" && core.child("Act")) return topic(core);
  if (form == "Same" || form == "Objects") {  // "do the same with x", "the red one", "now x"
    u.repeat = form == "Same";
    u.objects_alone = phrases_of(core);
    return u;
  }
  if (form == "Remark") {  // "the red circle shouldn't be there, put it on the table"
    if (!act(*core.child("Act"), u)) return u;
    const Phrase said = read_phrase(*top.child("NP"));
    for (Request& r : u.sequence) {
      for (Phrase& p : r.objects) {
        if (p.anaphor == Anaphor::It && p.tokens.empty()) p = said;
      }
    }
    link(u.sequence, said);
    return u;
  }
  if (form == "Negation") {  // "don't touch x": what not to do; "…, touch y": that instead
    Understood instead;
    if (const ParseNode* a = core.child("Act"); a && !act(*a, instead)) {
      return instead;
    }
    const Understood not_done = not_to_do(top);
    if (instead.sequence.empty()) return not_done;
    // "don't touch the big blue circle, touch the little one"; "don't pick it up, touch it"
    const std::vector<Phrase> named = phrases_of(top);
    const std::optional<Phrase> context =
        named.empty() ? std::nullopt : std::optional<Phrase>(named.front());
    for (Request& r : instead.sequence) {
      for (Phrase& p : r.objects) {
        if (context && p.anaphor == Anaphor::It && p.tokens.empty()) p = *context;
      }
    }
    link(instead.sequence, context);
    return instead;
  }
  // An act: a directive, a sequence of them, or one of the Token Test's Part V forms.
  if (top.child("Without")) {  // "touch the white circle without using your right hand"
    u.reply = "I have only one hand, my right one: I can't do that without it";
    return u;
  }
  // ("touch the green square, but don't pick it up": the act; what follows it is not done —
  // "touch the squares, but don't touch the blue one": the same act's objects are exceptions.)
  if (!act(top, u)) return u;
  if (const ParseNode* n = core.child("Negation")) {
    const Understood not_done = not_to_do(*n);
    for (Request& r : u.sequence) {
      for (const Request& no : not_done.sequence) {
        // ("…, but leave the small one alone": no verb, an exception to every act)
        if (!no.fragment.empty() && no.fragment != r.fragment) continue;
        for (Phrase p : no.objects) {
          if (p.one && !r.objects.empty()) p = inherit(p, r.objects.front());
          if (!p.text.empty()) r.except.push_back(p);
        }
      }
    }
  }
  if (const ParseNode* said = core.child("Correction")) {  // "touch the blue … no, the red"
    const ParseNode& c = innermost(*said);
    Request& last = u.sequence.back();
    if (c.child("Directive")) {  // "hand me the red square, scratch that, hand me the blue one"
      std::vector<Request> anew;
      if (!directive(*c.child("Directive"), anew, u.reply)) return u;
      for (Request& r : anew) {
        for (Phrase& p : r.objects) {
          if (p.one && p.anaphor == Anaphor::None && !last.objects.empty()) {
            p = inherit(p, last.objects.front());
          }
        }
      }
      u.sequence.pop_back();
      u.sequence.insert(u.sequence.end(), anew.begin(), anew.end());
    } else {
      if (const ParseNode* np = corrected_phrase(c); np && !last.objects.empty()) {
        const Phrase p = read_phrase(*np);
        last.objects.back() = p.one ? inherit(p, last.objects.back()) : p;
      }
      if (const ParseNode* place = corrected_place(c)) correct_place(*place, last);
    }
  }
  link(u.sequence, u.context);
  if (const std::string m = closing_manner(utterance); !m.empty()) {
    for (Request& r : u.sequence) {
      if (r.manner.empty()) r.manner = m;
    }
  }
  u.ability = asks_ability(utterance, u.sequence);
  return u;
}

}  // namespace osm::behaviors
