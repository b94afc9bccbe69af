// thesis §3.5, §4.9, §4.10: the language perspective of the Trisk instance.
//
//  - Language (unbound, always on): parses each utterance Hearing writes (engine/parser.hpp over
//    behaviors/language/grammar.cfg and lexicon.txt). A directive — a verb and its noun phrases —
//    requests the verb's plan fragment from the social motivation (0.6), bound to one reference
//    schema per noun phrase; a description — "the red apple is heavy" — requests the weight's
//    SetX fragment the same way, at the description score (0.7). The robot says "okay"; an
//    unknown word, an ungrammatical or overlong utterance, or a verb given the wrong number of
//    things gets a reply naming what was not understood, and nothing else changes. "Stop"
//    withdraws every running request (the arm holds); "if there is a black circle, …" is done
//    only if an object the robot has seen fits the phrase fully (else it says it sees none);
//    "pick up the blue circle or the red square" picks the one nearer the robot and says which. In
//    a sequence, a pick-up another request follows puts what it lifted back where it was (one
//    hand: free for the next); the last holds it. A request whose object was not where it was
//    believed (gone from view, or not found by the hand) is made once more, its noun phrases
//    resolved anew; a request that fails gets "I can't do that: " and the innermost reason, and
//    the hand goes home.
//  - Reference (the coordination process of a reference schema, §3.5.1): matches its noun
//    phrase's description tokens against the object schemas (engine/reference.hpp) and, on a
//    match, resolves — every process bound to it is rebound to the referent (Figure 3-7). While
//    the table has been in view for `resolve_for` without a unique match it gives up, and what
//    was bound to it fails with its reason ("I can't find the …"), which Language says.
//  - LookForReferent(ref): [LookingAtTable] [LookingAtTable, AwaitReferent(ref)] → Resolved(ref)
//    — a fragment waiting on a reference plans to look at the table first (§3.5.1: the
//    reference "competes to create a plan hierarchy to look at the table").

#include "behaviors/belief_read.hpp"
#include "behaviors/trisk.hpp"
#include "behaviors/understanding.hpp"
#include "engine/reference.hpp"

#include <limits>

namespace osm::behaviors {
namespace {

// The interpreter's state: the sequences being carried out, one request at a time.
struct Conversation {
  struct Running {
    std::vector<Request> rest;  // still to do, in order
    Request current;
    ProcessId root = kNoProcess;
    bool retried = false;  // made again once because its object was not where it was believed
  };
  std::vector<Running> running;
  std::vector<ProcessId> withdrawn;  // roots a correction cancelled: their end is not reported
  std::size_t answered = 0;          // social results looked at
};

// Asks Speaking to say `text` to the person (the language perspective's speech output).
void say(ProcessRef self, std::string text) { self.write_own("say", std::move(text)); }

// Every arm move from now on in `manner` ("slow", "quick"; "" for the usual pace).
void pace(ProcessRef self, const Trisk* t, const std::string& manner) {
  const std::optional<double> scale = manner == "slow"    ? t->actions.slow_moves
                                      : manner == "quick" ? t->actions.quick_moves
                                                          : std::optional<double>();
  if (self.engine().parameters().find(kMoveTimeScale) != scale) {
    self.engine().set_parameter(kMoveTimeScale, scale);
  }
}

ProcessId request(ProcessRef self, Trisk* t, const Request& r) {
  pace(self, t, r.manner);  // the manner it is asked in, for every move it makes
  std::vector<SchemaId> references;
  for (const std::string& phrase : r.phrases) {
    references.push_back(references.empty() && r.object != kNoSchema
                             ? r.object
                             : self.request_schema(SchemaType::Reference, phrase, "Reference"));
  }
  std::string fragment = r.fragment;
  auto place = [&](const std::string& label) {
    references.push_back(self.request_schema(SchemaType::Location, label, "PlaceCoordination"));
  };
  if (!r.place.empty()) {  // Move(obj, place, landmark), MoveBetween(obj, place, landmark, other)
    const bool under = r.place == "under";  // MoveUnder(obj, place, landmark, aside, top)
    place(under ? "on" : r.place);
    references.push_back(r.landmark.empty()
                             ? references.front()
                             : self.request_schema(SchemaType::Reference, r.landmark, "Reference"));
    if (!r.other.empty()) {
      references.push_back(self.request_schema(SchemaType::Reference, r.other, "Reference"));
      fragment = "MoveBetween";
    }
    if (under) {
      place("beside");
      place("on");
      fragment = "MoveUnder";
    }
  }
  return t->social->request(*t->planning, fragment, std::move(references), r.description);
}

// "Stop": every running request withdrawn (its processes cancelled: the arm holds where it is)
// and nothing done until the next.
std::string stop(ProcessRef self, const Trisk* t, Conversation& c) {
  if (c.running.empty()) return "I am not doing anything";
  for (const Conversation::Running& r : c.running) {
    c.withdrawn.push_back(r.root);
    self.engine().cancel(r.root, "told to stop");
  }
  c.running.clear();
  pace(self, t, "");
  return "okay, I stopped";
}

// Whether an object the robot has seen fits `phrase` fully ("a black circle": confirmed black
// and round).
bool there_is(const BeliefContext& b, const Trisk& t, const std::string& phrase) {
  const NounPhrase np = read_noun_phrase(t.parser.lexicon(), phrase, kCategories);
  return find_referent(b, np.tokens, false, false).referent != kNoSchema;
}

// "The blue circle or the red square": of the phrases that fit an object the robot has seen
// fully, the one whose object is nearest the robot (the shortest reach), bound to it; if none
// does yet, the first, left to its reference process to find. What to say: which one.
std::string choose(const BeliefContext& b, const Trisk& t, const std::vector<std::string>& choices,
                   Request& r) {
  double nearest = std::numeric_limits<double>::infinity();
  r.phrases.front() = choices.front();
  for (const std::string& phrase : choices) {
    const NounPhrase np = read_noun_phrase(t.parser.lexicon(), phrase, kCategories);
    const SchemaId id = find_referent(b, np.tokens, np.definite, false).referent;
    const std::optional<Eigen::Vector3d> at = location_of(b, id);
    if (at && at->head<2>().norm() < nearest) {
      nearest = at->head<2>().norm();
      r.phrases.front() = phrase;
      r.object = id;
    }
  }
  return "okay: " + r.phrases.front();
}

// The phrase without its determiner ("a black circle" → "black circle").
std::string nominal(const std::string& phrase) {
  const std::size_t space = phrase.find(' ');
  return space == std::string::npos ? phrase : phrase.substr(space + 1);
}

// Each request whose phrase is plural made once for every object it fits but those its
// exception fits, from the robot's left to its right, each bound to its object; what to say if
// a plural fits nothing.
std::string expand_plurals(const BeliefContext& b, const Trisk& t, std::vector<Request>& sequence) {
  std::vector<Request> out;
  for (const Request& r : sequence) {
    if (!r.plural) {
      out.push_back(r);
      continue;
    }
    const Lexicon& lexicon = t.parser.lexicon();
    std::vector<SchemaId> every =
        find_every(b, read_noun_phrase(lexicon, r.phrases.front(), kCategories).tokens);
    if (!r.except.empty()) {
      const std::vector<SchemaId> excepted =
          find_every(b, read_noun_phrase(lexicon, r.except, kCategories).tokens);
      std::erase_if(every, [&](SchemaId id) {
        return std::find(excepted.begin(), excepted.end(), id) != excepted.end();
      });
    }
    if (every.empty()) return "I see no " + nominal(r.phrases.front());
    auto leftward = [&](SchemaId id) {
      return location_of(b, id).value_or(Eigen::Vector3d::Zero()).y();
    };
    std::stable_sort(every.begin(), every.end(),
                     [&](SchemaId x, SchemaId y) { return leftward(x) > leftward(y); });
    for (SchemaId id : every) {
      Request one = r;
      one.plural = false;
      one.object = id;
      out.push_back(std::move(one));
    }
  }
  sequence = std::move(out);
  return {};
}

// One hand: a pick-up another request follows is a lift and a put-down where it was (the Explore
// fragment, §4.9), so that the hand is free for the next and nothing is dropped from the lift
// height; the last pick-up of a sequence holds what it lifted — unless the engine parameter
// kPickUpShows is set (the Token Test's "pick up": lift, show, put back), when it is one too.
void put_back_before_the_next(std::vector<Request>& sequence, bool last_too) {
  for (std::size_t i = 0; i < sequence.size(); ++i) {
    if (sequence[i].fragment == "PickUp" && (i + 1 < sequence.size() || last_too)) {
      sequence[i].fragment = "Explore";
    }
  }
}

// Acts on an understood utterance; what to say back.
std::string act(ProcessRef self, Trisk* t, Conversation& c, Understood u) {
  if (!u.reply.empty()) return u.reply;
  if (u.stop) return stop(self, t, c);
  if (!t->social || !t->planning) return "I can't do that";
  if (!u.condition.empty() && !there_is(self.belief(), *t, u.condition)) {
    return "I see no " + nominal(u.condition) + ", so I won't do it";
  }
  if (std::string none = expand_plurals(self.belief(), *t, u.sequence); !none.empty()) return none;
  if (!u.choices.empty()) u.note = choose(self.belief(), *t, u.choices, u.sequence.front());
  put_back_before_the_next(u.sequence, self.engine().parameters().get(kPickUpShows, 0.0) != 0.0);
  if (!u.correction.empty() || u.corrected_place) {
    if (c.running.empty()) return "I am not doing anything to correct";
    Conversation::Running& r = c.running.back();
    if (u.corrected_place && r.current.place.empty()) return "I am not putting anything anywhere";
    c.withdrawn.push_back(r.root);
    self.engine().cancel(r.root, "corrected");
    if (!u.correction.empty()) {
      r.current.phrases.back() = u.correction;
      r.current.object = kNoSchema;  // (a plural's object: the correction names another)
    }
    if (u.corrected_place) read_place(*u.corrected_place, r.current);
    r.root = request(self, t, r.current);
    return "okay";
  }
  if (u.sequence.front().description) {
    request(self, t, u.sequence.front());
    return "okay";
  }
  Conversation::Running r;
  r.current = u.sequence.front();
  r.rest.assign(u.sequence.begin() + 1, u.sequence.end());
  r.root = request(self, t, r.current);
  c.running.push_back(std::move(r));
  return u.note.empty() ? "okay" : u.note;
}

// Why a request failed, for a person: the innermost reason of the failure chain
// ("step 2: LiftUp failed: it slipped out of the hand" → "it slipped out of the hand").
std::string innermost(const std::string& reason) {
  static const std::string kFailed = "failed: ";
  const std::size_t at = reason.rfind(kFailed);
  const std::string inner = at == std::string::npos ? reason : reason.substr(at + kFailed.size());
  // The engine's words for a preempted action, in a person's.
  if (inner.starts_with("lost resource ")) return "something else needed my " + inner.substr(14);
  return inner;
}

// Follows the ends of requests: the next of a sequence once one is achieved; "I can't do that"
// with the reason once one fails (a reference that found nothing: its own reason).
void follow(ProcessRef self, Trisk* t, Conversation& c) {
  for (; t->social && c.answered < t->social->results().size(); ++c.answered) {
    const SocialMotivation::Result r = t->social->results()[c.answered];
    const auto withdrawn = std::find(c.withdrawn.begin(), c.withdrawn.end(), r.root);
    if (withdrawn != c.withdrawn.end()) {
      c.withdrawn.erase(withdrawn);
      continue;
    }
    const auto seq = std::find_if(c.running.begin(), c.running.end(),
                                  [&](const Conversation::Running& s) { return s.root == r.root; });
    // Its object was not where it was believed: look for it again, once.
    const bool lost = r.reason.ends_with(kObjectGone) || r.reason.ends_with(kFoundNothing);
    if (!r.achieved && lost && seq != c.running.end() && !seq->retried) {
      seq->retried = true;
      seq->root = request(self, t, seq->current);
      continue;
    }
    if (!r.achieved && r.reason.starts_with("I ")) {
      say(self, r.reason);  // a reference found nothing: its reason is said as it is
    } else if (!r.achieved) {
      say(self, "I can't do that: " + innermost(r.reason));
      // Giving up, the hand goes home: out of the camera's view of the table, so what became
      // of the object is seen again.
      self.engine().instantiate("RetractHome", {}, t->actions.give_up_priority);
    }
    if (seq == c.running.end()) continue;
    if (r.achieved && !seq->rest.empty()) {
      seq->current = seq->rest.front();
      seq->rest.erase(seq->rest.begin());
      seq->root = request(self, t, seq->current);
    } else {
      c.running.erase(seq);
      if (c.running.empty()) pace(self, t, "");
    }
  }
}

Behavior Language(ProcessRef self, Trisk* t) {
  Tick read = -1;
  Conversation conversation;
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
          const ParseNode& top = r.tree->children.front();
          say(self, top.category == "Question" ? answer(*t, self.belief(), top)
                                               : act(self, t, conversation, understand(*r.tree)));
        } else {
          self.write_own("not_understood", r.message);
          say(self, r.message);
        }
      }
    }
    follow(self, t, conversation);
    co_await next_tick();
  }
}

// What to say when a definite noun phrase fits several objects equally: which attribute tells
// them apart ("there is a large one and a small one"), or which of the phrase's words the robot
// cannot tell of them ("I can't tell which one is small"), rather than picking one.
std::string ambiguity(const BeliefContext& b, const Lexicon& lexicon, const NounPhrase& np,
                      const std::string& phrase, const ReferentSearch& found) {
  const std::string start = "I don't know which one you mean by " + phrase;
  auto value = [&](SchemaId id, const std::string& field) -> std::string {
    const Schema* s = b.schema(id);
    const std::string* v = s ? text_of(s->history.latest(field)) : nullptr;
    return v ? *v : std::string();
  };
  for (const std::string& field : kCategories) {
    const bool named = std::any_of(np.tokens.begin(), np.tokens.end(),
                                   [&](const DescriptionToken& d) { return d.field == field; });
    if (named) continue;
    std::vector<std::string> seen;
    for (SchemaId id : found.candidates) {
      const std::string v = value(id, field);
      if (!v.empty() && std::find(seen.begin(), seen.end(), v) == seen.end()) seen.push_back(v);
    }
    if (seen.size() < 2) continue;
    std::string which;
    for (std::size_t i = 0; i < seen.size(); ++i) {
      which += std::string(i == 0 ? "" : i + 1 == seen.size() ? " and " : ", ") + "a " + seen[i] +
               (field == "shape" ? "" : " one");
    }
    return start + ": there is " + which;
  }
  for (const DescriptionToken& d : np.tokens) {
    const bool unsure = std::any_of(found.candidates.begin(), found.candidates.end(),
                                    [&](SchemaId id) { return !d.admits(value(id, d.field)); });
    if (!unsure) continue;
    for (const Token& word : lexicon.tokenize(phrase).tokens) {  // the phrase's own word for it
      for (const LexicalEntry* e : word.entries) {
        if (e->feature(d.field) == d.value) {
          return start + ": I can't tell which one is " + (d.field == "shape" ? "a " : "") +
                 word.text;
        }
      }
    }
  }
  return start;
}

Behavior Reference(ProcessRef self, Trisk* t) {
  const SchemaId me = self.binding(0);
  const std::string phrase = self.belief().schema(me)->label;
  const NounPhrase np = read_noun_phrase(t->parser.lexicon(), phrase, kCategories);
  const SimTime tick = self.engine().tick_period();
  Tick looked = 0;  // ticks with the table in view
  for (;;) {
    // Nothing bound to it any more (its request was corrected or cancelled): not needed.
    if (self.belief().schema(me)->processes.size() <= 1) {
      self.engine().delete_schema(me, "no longer needed");
      co_return Outcome::success();
    }
    const bool settle = looked * tick >= t->actions.resolve_for;
    const ReferentSearch found = find_referent(self.belief(), np.tokens, np.definite, settle);
    if (found.referent != kNoSchema) {
      self.engine().resolve_reference(me, found.referent);
      co_return Outcome::success();
    }
    if (settle) {
      const std::string reply =
          found.ambiguous ? ambiguity(self.belief(), t->parser.lexicon(), np, phrase, found)
                          : "I can't find " + phrase;
      self.engine().delete_schema(me, reply);
      co_return Outcome::failure(reply);
    }
    if (looking_at_table(*t, self.belief())) ++looked;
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

void define_language(Trisk& trisk, const TriskStart& start) {
  if (start.planning == nullptr) return;  // its requests are planned
  Planning& planning = *start.planning;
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
