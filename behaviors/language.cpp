// thesis §3.5, §4.9, §4.10: the language perspective of the Trisk instance.
//
//  - Language (unbound, always on): parses each utterance Hearing writes (engine/parser.hpp over
//    behaviors/language/grammar.cfg and lexicon.txt). A directive — a verb and its noun phrases —
//    requests the verb's plan fragment from the social motivation (0.6), bound to one reference
//    schema per noun phrase; a description — "the red apple is heavy" — requests the weight's
//    SetX fragment the same way, at the description score (0.7). The robot says "okay"; an
//    unknown word, an ungrammatical or overlong utterance, or a verb given the wrong number of
//    things gets a reply naming what was not understood, and nothing else changes.
//  - Reference (the coordination process of a reference schema, §3.5.1): matches its noun
//    phrase's description tokens against the object schemas (engine/reference.hpp) and, on a
//    match, resolves — every process bound to it is rebound to the referent (Figure 3-7). While
//    the table has been in view for `resolve_for` without a unique match it gives up: the robot
//    says "I can't find the …", and what was bound to it fails with that reason.
//  - LookForReferent(ref): [LookingAtTable] [LookingAtTable, AwaitReferent(ref)] → Resolved(ref)
//    — a fragment waiting on a reference plans to look at the table first (§3.5.1: the
//    reference "competes to create a plan hierarchy to look at the table").
#include <array>
#include <cmath>

#include "behaviors/belief_read.hpp"
#include "behaviors/trisk.hpp"
#include "engine/reference.hpp"

namespace osm::behaviors {
namespace {

// The history fields a description token may name: the categorical attributes.
const std::array<std::string, 3> kAttributes = {"color", "shape", "weight"};

bool table_in_view(const Trisk& t, const BeliefContext& b) {
  const Schema* neck = b.schema(t.neck_schema);
  const Vector* q = neck ? vector_of(neck->history.latest("joints")) : nullptr;
  return q && q->size() == 2 && std::abs((*q)[0] - hal::kLookAtTable[0]) < 0.05 &&
         std::abs((*q)[1] - hal::kLookAtTable[1]) < 0.05;
}

// Requests what an understood utterance asks for; what to say back.
std::string interpret(ProcessRef self, Trisk* t, const ParseNode& utterance) {
  const ParseNode* directive = utterance.child("Directive");
  const ParseNode* description = utterance.child("Description");
  std::vector<const ParseNode*> phrases;
  std::string fragment;
  if (directive) {
    const LexicalEntry& verb = *directive->child("Verb")->entry;
    phrases = directive->all("NP");
    fragment = verb.feature("fragment");
    const std::size_t wanted = std::stoul(verb.feature("objects"));
    if (phrases.size() != wanted) {
      return "I can " + directive->child("Verb")->text + " " +
             (wanted == 1 ? "one thing" : std::to_string(wanted) + " things") + " at a time";
    }
  } else if (description) {
    phrases = {description->child("NP")};
    fragment = description->child("Property")->all("Weight").front()->entry->feature("set");
  }
  if (fragment.empty() || !t->social || !t->planning) return "I can't do that";
  std::vector<SchemaId> references;
  for (const ParseNode* np : phrases) {
    references.push_back(self.request_schema(SchemaType::Reference, np->text, "Reference"));
  }
  t->social->request(*t->planning, fragment, std::move(references), description != nullptr);
  return "okay";
}

Behavior Language(ProcessRef self, Trisk* t) {
  Tick read = -1;
  for (;;) {
    if (const InteractionHistory* heard = self.belief().unbound_history(t->hearing)) {
      std::vector<std::string> utterances;  // read before anything writes to a history
      for (const HistoryEntry* e : heard->since("heard", read + 1))
        utterances.push_back(*text_of(e));
      read = self.now();
      for (const std::string& u : utterances) {
        const ParseResult r = t->parser.parse(u);
        if (r.ok()) {
          self.write_own("understood", r.tree->text);
          t->say(interpret(self, t, *r.tree));
        } else {
          self.write_own("not_understood", r.message);
          t->say(r.message);
        }
      }
    }
    co_await next_tick();
  }
}

Behavior Reference(ProcessRef self, Trisk* t) {
  const SchemaId me = self.binding(0);
  const std::string phrase = self.belief().schema(me)->label;
  const NounPhrase np = read_noun_phrase(t->parser.lexicon(), phrase, kAttributes);
  const SimTime tick = self.engine().tick_period();
  Tick looked = 0;  // ticks with the table in view
  for (;;) {
    const bool settle = looked * tick >= t->actions.resolve_for;
    const ReferentSearch found = find_referent(self.belief(), np.tokens, np.definite, settle);
    if (found.referent != kNoSchema) {
      self.engine().resolve_reference(me, found.referent);
      co_return Outcome::success();
    }
    if (settle) {
      const std::string reply = found.ambiguous ? "I don't know which one you mean by " + phrase
                                                : "I can't find " + phrase;
      t->say(reply);
      self.engine().delete_schema(me, reply);
      co_return Outcome::failure(reply);
    }
    if (table_in_view(*t, self.belief())) ++looked;
    co_await next_tick();
  }
}

// Waits, bound to a reference, until the reference resolves (and so rebinds it).
Behavior AwaitReferent(ProcessRef self) {
  for (;;) {
    const Schema* s = self.belief().schema(self.binding(0));
    if (s && s->type == SchemaType::Object) co_return Outcome::success();
    co_await next_tick();
  }
}

}  // namespace

void define_language(Trisk& trisk, Planning& planning) {
  define(trisk, {.name = "Language", .kind = ProcessKind::Sensory}, Language);
  define(trisk,
         {.name = "Reference", .kind = ProcessKind::Coordination, .slots = {{"reference", {}}}},
         Reference);
  const BindingSlot ref{"ref", SchemaType::Reference};
  trisk.engine.define({.name = "AwaitReferent",
                       .kind = ProcessKind::Sensory,
                       .slots = {{"ref", std::nullopt}},
                       .function = AwaitReferent});
  planning.define(PlanFragmentClass{
      .name = "LookForReferent",
      .slots = {ref},
      .steps = {{{"LookingAtTable", {}}}, {{"LookingAtTable", {}}, {"AwaitReferent", {"ref"}}}},
      .effects = {{std::string(Planning::kResolved), {"ref"}}}});
}

}  // namespace osm::behaviors
