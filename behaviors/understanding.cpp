// Understanding a parse tree — see understanding.hpp.
#include "behaviors/understanding.hpp"

#include <algorithm>

namespace osm::behaviors {
namespace {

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
    for (const ParseNode* np : phrases) out.push_back({fragment, {np->text}});
    return true;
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
  if (const ParseNode* rel = place.child("Relation")) {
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
  // Directives in the order they are to be done: "before touching x, touch y" does y first.
  std::vector<const ParseNode*> directives;
  if (top->category == "Sequence") {
    for (const ParseNode& c : top->children) {
      if (c.category == "Directive" || c.category == "Done") directives.push_back(&c);
    }
    // "before touching x, touch y" and "touch y after touching x": the x first.
    if (top->child("Before") || top->child("After")) {
      std::reverse(directives.begin(), directives.end());
    }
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
