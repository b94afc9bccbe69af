// Understanding a parse tree — see understanding.hpp.
#include "behaviors/understanding.hpp"

#include <algorithm>

namespace osm::behaviors {
namespace {

// Whether a noun phrase names every object it fits: a plural noun ("the circles", "all the
// squares", "both circles").
bool plural(const ParseNode& np) { return np.child("Plural") != nullptr; }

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

// The requests of a verb (or gerund) and its objects: one per object for a one-object verb,
// one for all of them for a verb of more.
bool requests_of(const ParseNode& verb, const ParseNode& objects, std::vector<Request>& out,
                 std::string& reply) {
  const std::vector<const ParseNode*> phrases = objects.all("NP");
  const std::string& fragment = verb.entry->feature("fragment");
  if (verb.entry->feature("place") == "yes") {
    reply = "where should I " + verb.text + " it?";
    return false;
  }
  const std::size_t wanted = std::stoul(verb.entry->feature("objects"));
  if (wanted == 1) {
    for (const ParseNode* np : phrases) {
      Request& r = out.emplace_back(Request{fragment, {np->text}});
      r.plural = plural(*np);
      r.manner = manner_of(objects, np);
    }
    return true;
  }
  if (std::any_of(phrases.begin(), phrases.end(),
                  [](const ParseNode* np) { return plural(*np); })) {
    reply = "I can " + verb.text + " only things I can tell apart, one by one";
    return false;
  }
  if (phrases.size() != wanted) {
    reply = "I can " + verb.text + " " + std::to_string(wanted) + " things at a time";
    return false;
  }
  Request r{fragment, {}};
  for (const ParseNode* np : phrases) r.phrases.push_back(np->text);
  out.push_back(std::move(r));
  return true;
}

}  // namespace

void read_place(const ParseNode& place, Request& r) {
  r.other.clear();
  if (place.child("Between")) {
    const std::vector<const ParseNode*> nps = place.all("NP");
    r.place = "between";
    r.landmark = nps.front()->text;
    r.other = nps.back()->text;
  } else if (const ParseNode* rel = place.child("Relation")) {
    r.place = rel->entry->feature("relation");
    r.landmark = place.child("NP")->text;
  } else {
    r.place = place.child("Direction")->entry->feature("direction");
    r.landmark.clear();
  }
}

Understood understand(const ParseNode& utterance) {
  Understood u;
  const ParseNode* top = &utterance.children.front();
  if (top->category == "Description") {
    const std::string& set = top->child("Property")->all("Weight").front()->entry->feature("set");
    u.sequence.push_back({set, {top->child("NP")->text}, true});
    return u;
  }
  if (top->category == "Correction") {
    if (const ParseNode* np = top->child("NP")) u.correction = np->text;
    u.corrected_place = top->child("Place");
    return u;
  }
  if (top->category == "Stop") {
    u.stop = true;
    return u;
  }
  if (utterance.child("Without")) {  // "touch the white circle without using your right hand"
    u.reply = "I have only one hand, my right one: I can't do that without it";
    return u;
  }
  if (top->category == "Choice") {  // "pick up the blue circle or the red square": one of them
    const ParseNode& verb = *top->child("Verb");
    if (verb.entry->feature("place") == "yes" || verb.entry->feature("objects") != "1") {
      u.reply = "I can't " + verb.text + " one thing or another";
      return u;
    }
    for (const ParseNode* np : top->all("NP")) u.choices.push_back(np->text);
    u.sequence.push_back({verb.entry->feature("fragment"), {u.choices.front()}});
    return u;
  }
  // Directives in the order they are to be done: "before touching x, touch y" does y first.
  std::vector<const ParseNode*> directives;
  if (top->category == "Sequence") {
    for (const ParseNode& c : top->children) {
      if (c.category == "Directive" || c.category == "Done") directives.push_back(&c);
    }
    // "before touching x, touch y" and "touch y after touching x": the x first ("after
    // touching x, touch y" and "touch y before touching x" keep the order said).
    const std::string& opening = top->children.front().category;
    if (opening == "Before" || (top->child("After") && opening != "After")) {
      std::reverse(directives.begin(), directives.end());
    }
  } else if (top->category == "Addition") {  // together with x, do it to y: both, as said
    const ParseNode& verb = *top->child("Directive")->child("Verb");
    if (!requests_of(verb, *top, u.sequence, u.reply)) return u;
    if (const std::string& f = verb.entry->feature("fragment"); f == "PickUp" || f == "HandMe") {
      u.note = "I have one hand: " + u.sequence.front().phrases.front() + " first, then " +
               u.sequence.back().phrases.front();
    }
  } else if (top->category == "Replacement") {  // instead of x, do it to y: y only
    directives.push_back(top->child("Directive"));
  } else if (top->category == "Exclusion") {  // every one the plural fits but the exception
    if (!requests_of(*top->child("Directive")->child("Verb"), *top->child("Directive"), u.sequence,
                     u.reply)) {
      return u;
    }
    for (Request& r : u.sequence) r.except = top->child("NP")->text;
    if (std::none_of(u.sequence.begin(), u.sequence.end(),
                     [](const Request& r) { return r.plural; })) {
      u.reply = "I can make an exception only among several things";
    }
    return u;
  } else if (top->category == "Instrument") {  // touch x with y: y lowered onto x, put back
    const std::vector<const ParseNode*> nps = top->all("NP");
    const bool with_first = top->children[1].category == "With";
    if (top->child("Verb")->entry->feature("fragment") != "Tap") {
      u.reply = "I can only touch something with something";
      return u;
    }
    Request r{"TouchWith", {nps[with_first ? 0 : 1]->text}};
    r.place = "on";
    r.landmark = nps[with_first ? 1 : 0]->text;
    u.sequence.push_back(std::move(r));
    return u;
  } else if (top->category == "Conditional") {
    u.condition = top->child("NP")->text;
    directives.push_back(top->child("Directive"));
  } else {
    directives.push_back(top);
  }
  for (const ParseNode* d : directives) {
    const ParseNode* verb = d->child("Verb") ? d->child("Verb") : d->child("Gerund");
    if (const ParseNode* place = d->child("Place")) {  // "move the red block to the left"
      if (verb->entry->feature("place") != "yes") {
        u.reply = "I can't " + verb->text + " something somewhere";
        return u;
      }
      Request r{verb->entry->feature("fragment"), {d->child("NP")->text}};
      read_place(*place, r);
      if (r.place == "under" && r.landmark.empty()) {
        u.reply = "under what?";
        return u;
      }
      u.sequence.push_back(std::move(r));
    } else if (!requests_of(*verb, *d->child("Objects"), u.sequence, u.reply)) {
      return u;
    }
  }
  if (const ParseNode* c = utterance.child("Correction")) {  // "touch the blue … no, the red"
    if (const ParseNode* np = c->child("NP")) u.sequence.back().phrases.back() = np->text;
    if (const ParseNode* place = c->child("Place")) read_place(*place, u.sequence.back());
  }
  return u;
}

}  // namespace osm::behaviors
