// thesis §3.5, §4.9, §4.10: the language perspective of the Trisk instance.
//
//  - Language (unbound, always on): parses each utterance Hearing writes (the parser of
//    engine/language over behaviors/language/grammar.cfg and lexicon.txt) and acts on what it means
//    (understanding.hpp). A directive requests its verb's plan fragment from the social motivation
//    (0.6), bound to one reference schema per noun phrase — or, for a phrase that points back
//    ("it", "them", "the other one", "another one"), to the object it stands for in the discourse
//    (discourse.hpp: the objects the last utterance referred to, which Language writes to its
//    history as `referents`; what is held); when "it" could be two things it asks which
//    ("the red circle or the blue square?") and waits for the answer. A description — "the red
//    apple is heavy" — requests the weight's SetX fragment at the description score (0.7). The
//    robot says "okay"; an unknown word (named, with what was understood), an ungrammatical or
//    overlong utterance, or a verb given the wrong number of things gets a reply, and nothing else
//    changes. "Stop" withdraws every running request (the arm holds); "don't touch the red circle"
//    does nothing of it (and withdraws a running request that does it); "again" makes the last
//    request once more, "now the blue one" with another object; "if there is a black circle, …"
//    is done only if an object the robot has seen fits the phrase fully; "pick up the blue circle
//    or the red square" picks the one nearer the robot and says which; "stack the squares" puts
//    them on one pile, the largest at the bottom; "unstack them" puts what rests on another down
//    beside it. In a sequence, a pick-up another request follows on another object puts what it
//    lifted back where it was (one hand: free for the next); the last holds it. A request whose
//    object was not where it was believed (gone from view, or not found by the hand) is made once
//    more, its noun phrases resolved anew; a request that fails gets "I can't do that: " and the
//    innermost reason, and the hand goes home. Questions are answered (questions.hpp).
//  - Reference (the coordination process of a reference schema, §3.5.1): reads its noun phrase
//    from its label (meaning.hpp), finds its referent among the object schemas (referents.hpp)
//    and, on a match, resolves — every process bound to it is rebound to the referent (Figure
//    3-7). While the table has been in view for `resolve_for` without a unique match it gives up,
//    and what was bound to it fails with its reason ("I can't find the …"), which Language says.
//  - LookForReferent(ref): [LookingAtTable] [LookingAtTable, AwaitReferent(ref)] → Resolved(ref)
//    — a fragment waiting on a reference plans to look at the table first (§3.5.1: the
//    reference "competes to create a plan hierarchy to look at the table").

#include <cmath>
#include <limits>
#include <map>

#include "behaviors/belief_read.hpp"
#include "behaviors/class_names.hpp"
#include "behaviors/politeness.hpp"
#include "behaviors/questions.hpp"
#include "behaviors/trisk.hpp"
#include "behaviors/understanding.hpp"

namespace osm::behaviors {
namespace {

// The interpreter's state: the sequences being carried out, one request at a time, and what it
// keeps of the conversation to read what comes next.
struct Conversation {
  struct Running {
    std::vector<Request> rest;  // still to do, in order
    Request current;
    ProcessId root = kNoProcess;  // none while it waits for those asked before it to end
    bool retried = false;  // made again once because its object was not where it was believed
    std::map<int, std::vector<SchemaId>> resolved;  // by clause: the objects it was bound to
    std::map<int, Phrase> said;                     // by clause: its first phrase
  };
  std::vector<Running> running;
  std::vector<ProcessId> withdrawn;  // roots a correction cancelled: their end is not reported
  std::size_t answered = 0;          // social results looked at
  std::optional<Request> last;       // the last request made, its objects bound
  // Its noun phrase picked out no one object ("I don't know which one you mean by the red one:
  // there is a square and a circle"): the next phrase alone completes it ("the circle").
  bool last_unresolved = false;
  std::vector<Phrase> said;  // the last utterance's noun phrases, for "the blue one"
  // What the robot asked back ("the red circle or the blue square?"): the meaning the answer
  // completes, the phrase it is for, and the objects it could be.
  struct Asked {
    Understood meaning;
    std::size_t request = 0, object = 0;
    std::vector<SchemaId> candidates;
  };
  std::optional<Asked> asked;
  std::vector<SchemaId> referents;  // as last written
};

// Asks Speaking to say `text` to the person (the language perspective's speech output).
void say(ProcessRef self, std::string text) { self.write_own(kSay, std::move(text)); }

// The discourse's referents (discourse.hpp), written when they change.
void remember(ProcessRef self, Conversation& c, const std::vector<SchemaId>& ids) {
  if (ids.empty() || ids == c.referents) return;
  c.referents = ids;
  Vector v;
  for (SchemaId id : ids) v.push_back(static_cast<double>(id));
  self.write_own(kReferents, std::move(v));
}

// An engine parameter set for the request being made, or back to its default.
void set(ProcessRef self, Parameter<double> p, std::optional<double> value) {
  if (self.engine().parameters().find(p) != value) self.engine().set_parameter(p, value);
}

// Every arm move from now on in `manner` ("slow", "quick"; "" for the usual pace).
void pace(ProcessRef self, const Trisk* t, const std::string& manner) {
  set(self, kMoveTimeScale,
      manner == "slow"    ? t->actions.slow_moves
      : manner == "quick" ? t->actions.quick_moves
                          : std::optional<double>());
}

// The schema a phrase of the request is bound to: its object when known, else a new reference.
SchemaId referent_of(ProcessRef self, const Phrase& p, SchemaId bound) {
  if (bound != kNoSchema) return bound;
  return self.request_schema(SchemaType::Reference, p.text, kReference);
}

SchemaId referent_of(ProcessRef self, const std::optional<Phrase>& p, SchemaId bound,
                     SchemaId fallback) {
  if (bound != kNoSchema) return bound;
  return p ? self.request_schema(SchemaType::Reference, p->text, kReference) : fallback;
}

ProcessId request(ProcessRef self, Trisk* t, const Request& r) {
  pace(self, t, r.manner);  // the manner it is asked in, for every move it makes
  set(self, kPushDistance, r.distance > 0 ? std::optional<double>(r.distance) : std::nullopt);
  set(self, kTurnAngle, r.angle != 0 ? std::optional<double>(r.angle * M_PI / 180) : std::nullopt);
  std::vector<SchemaId> bindings;
  for (std::size_t i = 0; i < r.objects.size(); ++i) {
    bindings.push_back(
        referent_of(self, r.objects[i], i < r.bound.size() ? r.bound[i] : kNoSchema));
  }
  std::string fragment = r.fragment;
  auto place = [&](const std::string& label) {
    bindings.push_back(self.request_schema(SchemaType::Location, label, kPlaceCoordination));
  };
  if (fragment == kPush) {
    place(r.place);
  } else if (!r.place.empty()) {            // Move(obj, place, landmark), MoveBetween(…, other)
    const bool under = r.place == "under";  // MoveUnder(obj, place, landmark, aside, top)
    place(under ? "on" : r.place);
    bindings.push_back(referent_of(self, r.landmark, r.landmark_bound, bindings.front()));
    if (r.other) {
      bindings.push_back(referent_of(self, r.other, kNoSchema, kNoSchema));
      fragment = kMoveBetween;
    }
    if (under) {
      place("beside");
      place("on");
      fragment = kMoveUnder;
    }
  }
  return t->ids().social->request(*t->ids().planning, fragment, std::move(bindings), r.description);
}

// "Stop": every running request withdrawn (its processes cancelled: the arm holds where it is)
// and nothing done until the next.
std::string stop(ProcessRef self, const Trisk* t, Conversation& c) {
  if (c.running.empty()) return "I am not doing anything";
  for (const Conversation::Running& r : c.running) {
    if (r.root == kNoProcess) continue;  // still waiting: dropped
    c.withdrawn.push_back(r.root);
    self.engine().cancel(r.root, "told to stop");
  }
  c.running.clear();
  pace(self, t, "");
  return "okay, I stopped";
}

Vocabulary words_of(ProcessRef self, const Trisk* t) {
  return vocabulary(self.belief(), t->ids().hearing, t->parser.lexicon());
}

std::string described(ProcessRef self, const Trisk* t, SchemaId id) {
  return describe(self.belief(), *self.belief().schema(id), words_of(self, t));
}

// The phrase without its determiner ("a black circle" → "black circle").
std::string nominal(const std::string& phrase) {
  const std::size_t space = phrase.find(' ');
  return space == std::string::npos ? phrase : phrase.substr(space + 1);
}

// The object the phrase refers to now, if one is (what a reference would resolve to at once).
SchemaId now(ProcessRef self, const Phrase& p) { return resolve(self.belief(), p, true).referent; }

// What an anaphor stands for.
enum class Found { Objects, Later, Asked, Reply };

// "the circle you just touched": of the objects the robot did that to and the phrase fits, the
// newest (none if there is none).
std::vector<SchemaId> done_like(ProcessRef self, const Trisk* t, const Phrase& p) {
  std::vector<SchemaId> done = done_to(*t, self.belief(), p.done);
  const std::vector<SchemaId> like = find_every(self.belief(), p.tokens);
  std::erase_if(done,
                [&](SchemaId id) { return std::find(like.begin(), like.end(), id) == like.end(); });
  if (done.empty()) return {};
  return {done.back()};
}

// `p` with its landmark that points back ("the square nearest to it") said as what it points to,
// so that its reference reads it alone: "the square nearest to the blue square".
void ground(ProcessRef self, const Trisk* t, Phrase& p, SchemaId landmark) {
  const std::string it = " " + p.landmark->text;
  const std::size_t at = p.text.rfind(it);
  if (at == std::string::npos || self.belief().schema(landmark) == nullptr) return;
  const std::string said =
      describe(self.belief(), *self.belief().schema(landmark),
               vocabulary(self.belief(), t->ids().hearing, t->parser.lexicon()));
  p.text.replace(at, it.size(), " " + said);
  Phrase l;
  l.text = said;
  p.landmark = std::make_shared<const Phrase>(l);
}

// "The other one", "another circle": of the objects like `said` (the phrase before, when `p`'s noun
// is "one") — all its categories, then without its size, then without its colour, then only those
// `p` names itself — those not `before`; the definite "other" needs one, "another" takes the
// first. Found::Objects with it, or Found::Reply with what to say.
Found other_than(ProcessRef self, const Phrase& p, const Phrase* said,
                 const std::vector<SchemaId>& before, std::vector<SchemaId>& out,
                 std::string& reply) {
  const BeliefContext& b = self.belief();
  Phrase like = p.one && said ? inherit(p, *said) : p;
  like.anaphor = Anaphor::None;
  like.definite = p.anaphor == Anaphor::Other;
  const auto own = [&](const char* field) {
    return std::any_of(p.tokens.begin(), p.tokens.end(),
                       [&](const DescriptionToken& d) { return d.field == field; });
  };
  std::vector<Phrase> levels = {like};
  for (const char* less : {"size", "color"}) {
    Phrase fewer = levels.back();
    if (!own(less)) {
      std::erase_if(fewer.tokens, [&](const DescriptionToken& d) { return d.field == less; });
    }
    levels.push_back(fewer);
  }
  Phrase only_own = like;
  only_own.tokens = p.tokens;
  if (!p.tokens.empty()) levels.push_back(only_own);
  Referents last;
  for (const Phrase& level : levels) {
    last = resolve(b, level, true, before);
    if (last.referent != kNoSchema) {
      out = {last.referent};
      return Found::Objects;
    }
    if (last.ambiguous) break;
  }
  reply = last.ambiguous ? which_one(b, like, last.fit) : "I see no other " + nominal(like.text);
  return Found::Reply;
}

// The objects `p` (an anaphor of request `ri`'s object `oi`) stands for in the discourse: "it"
// the one just said (asking which, if two were), or the one held, or the one last touched;
// "them" the ones just said; "the other one" the one like it that was not; "another one" any
// like it but it. Within an utterance ("… and put it on the blue square") it is left to when
// the request is made, once the clause before is done (Later).
Found refer_back(ProcessRef self, Trisk* t, Conversation& c, Understood& u, std::size_t ri,
                 std::size_t oi, std::vector<SchemaId>& out, std::string& reply) {
  const BeliefContext& b = self.belief();
  Request& r = u.sequence[ri];
  const Phrase& p = r.objects[oi];
  if (!p.done.empty()) {  // "the circle you just touched": the newest such that fits
    out = done_like(self, t, p);
    if (!out.empty()) return Found::Objects;
    reply = "I haven't done that to anything yet";
    return Found::Reply;
  }
  if (r.antecedent[oi] >= 0) return Found::Later;
  std::vector<SchemaId> before = last_referents(b, t->ids().language);
  if (p.anaphor == Anaphor::It || p.anaphor == Anaphor::Them) {
    const std::vector<SchemaId> like = find_every(b, p.tokens);  // "that circle": a circle
    std::erase_if(
        before, [&](SchemaId id) { return std::find(like.begin(), like.end(), id) == like.end(); });
    if (before.empty() && held_object(b) != kNoSchema) before = {held_object(b)};
    if (const BehaviorClass* tap = t->engine.classes().find(kTap); before.empty() && tap) {
      const std::vector<SchemaId> touched = acted_on(b, tap->id);
      if (!touched.empty()) before = {touched.back()};
    }
    if (before.empty()) {
      reply = "I don't know what you mean by " + p.text;
      return Found::Reply;
    }
    if (p.anaphor == Anaphor::Them || before.size() == 1) {
      out = before;
      return Found::Objects;
    }
    const SchemaId held = held_object(b);
    if (std::find(before.begin(), before.end(), held) != before.end()) {
      out = {held};
      return Found::Objects;
    }
    std::vector<std::string> each;
    for (SchemaId id : before) each.push_back(described(self, t, id));
    reply = "which one do you mean: " + join(each, " or ") + "?";
    c.asked = Conversation::Asked{u, ri, oi, before};
    return Found::Asked;
  }
  // the other one, another one: like what was said before, but not it
  return other_than(self, p, c.said.empty() ? nullptr : &c.said.back(), before, out, reply);
}

// "Pick up the large blue circle // now put it beside the small one": a "one" that took no kind
// within its utterance (understanding.cpp `link`) is of the kind said last.
void of_the_kind_said(Phrase& p, const Conversation& c) {
  if (p.one && p.anaphor == Anaphor::None && !c.said.empty() && !c.said.back().anaphoric()) {
    p = inherit(p, c.said.back());
  }
}

// Binds the anaphors of every request (a "them" becomes one request per object); false with
// what to say when it cannot, or when it asked which one was meant.
bool bind_anaphors(ProcessRef self, Trisk* t, Conversation& c, Understood& u, std::string& reply) {
  for (std::size_t ri = 0; ri < u.sequence.size(); ++ri) {
    Request& q = u.sequence[ri];
    if (q.landmark) of_the_kind_said(*q.landmark, c);
    if (q.landmark && q.landmark_from < 0 && q.landmark_bound == kNoSchema &&
        (q.landmark->anaphor == Anaphor::It || q.landmark->anaphor == Anaphor::Them)) {
      // "give me the big red square // now put the small one beside it": what was just said
      const std::vector<SchemaId> before = last_referents(self.belief(), t->ids().language);
      if (before.empty() || (q.landmark->anaphor == Anaphor::It && before.size() != 1)) {
        reply = "I don't know what you mean by " + q.landmark->text;
        return false;
      }
      q.landmark_bound = before.front();
    }
    for (std::size_t oi = 0; oi < u.sequence[ri].objects.size(); ++oi) {
      Phrase& p = u.sequence[ri].objects[oi];
      of_the_kind_said(p, c);
      if (p.landmark && p.landmark->anaphor == Anaphor::It && u.sequence[ri].grounds[oi] < 0) {
        const std::vector<SchemaId> before = last_referents(self.belief(), t->ids().language);
        if (before.size() != 1) {
          reply = "I don't know what you mean by " + p.landmark->text;
          return false;
        }
        ground(self, t, p, before.front());
      }
      if (u.sequence[ri].objects[oi].anaphor == Anaphor::None) continue;
      if (u.sequence[ri].bound[oi] != kNoSchema) continue;
      if (u.sequence[ri].fragment == kUnstackAct && p.anaphor != Anaphor::Other &&
          p.anaphor != Anaphor::Another && c.said.empty() &&
          last_referents(self.belief(), t->ids().language).empty()) {
        p.pile = true;  // "unstack them", nothing said before: what is piled up
        continue;
      }
      std::vector<SchemaId> found;
      const Found f = refer_back(self, t, c, u, ri, oi, found, reply);
      if (f == Found::Asked || f == Found::Reply) return false;
      if (f == Found::Later) continue;
      Request& r = u.sequence[ri];
      if (r.fragment == kGroup && r.objects.size() == 1) {  // "group them": the two together
        if (found.size() != 2) {
          reply = "I can group 2 things at a time";
          return false;
        }
        r.objects.push_back(r.objects.front());
        r.bound = found;
        r.antecedent.push_back(r.antecedent.front());
        r.grounds.push_back(r.grounds.front());
        break;
      }
      r.bound[oi] = found.front();
      for (std::size_t k = 1; k < found.size(); ++k) {  // "them": each of them in turn
        Request each = r;
        each.bound[oi] = found[k];
        u.sequence.insert(u.sequence.begin() + static_cast<std::ptrdiff_t>(ri + k), each);
      }
    }
  }
  return true;
}

// Whether an object the robot has seen fits `phrase` fully ("a black circle": confirmed black
// and round).
bool there_is(const BeliefContext& b, const Phrase& phrase) {
  Phrase every = phrase;
  every.plural = true;
  return !resolve(b, every, false).fit.empty();
}

// "The blue circle or the red square": of the phrases that fit an object the robot has seen
// fully, the one whose object is nearest the robot (the shortest reach), bound to it; if none
// does yet, the first, left to its reference process to find. What to say: which one.
std::string choose(const BeliefContext& b, const std::vector<Phrase>& choices, Request& r) {
  double nearest = std::numeric_limits<double>::infinity();
  r.objects.front() = choices.front();
  for (const Phrase& phrase : choices) {
    const SchemaId id = resolve(b, phrase, false).referent;
    const std::optional<Eigen::Vector3d> at = location_of(b, id);
    if (at && at->head<2>().norm() < nearest) {
      nearest = at->head<2>().norm();
      r.objects.front() = phrase;
      r.bound.front() = id;
    }
  }
  return "okay: " + r.objects.front().text;
}

// Each request whose first phrase is plural made once for every object it fits but those its
// exception fits, from the robot's left to its right, each bound to its object; what to say if
// a plural fits nothing.
std::string expand_plurals(const BeliefContext& b, std::vector<Request>& sequence) {
  std::vector<Request> out;
  for (const Request& r : sequence) {
    if (r.objects.empty() || !r.objects.front().plural || r.bound.front() != kNoSchema ||
        r.fragment == kStackAct || r.fragment == kUnstackAct) {
      out.push_back(r);
      continue;
    }
    std::vector<SchemaId> every = resolve(b, r.objects.front(), false).fit;
    for (Phrase except : r.except) {
      except.plural = true;
      const std::vector<SchemaId> excepted = resolve(b, except, false).fit;
      std::erase_if(every, [&](SchemaId id) {
        return std::find(excepted.begin(), excepted.end(), id) != excepted.end();
      });
    }
    if (every.empty()) return "I see no " + nominal(r.objects.front().text);
    for (SchemaId id : every) {
      Request one = r;
      one.objects.front().plural = false;
      one.bound.front() = id;
      out.push_back(std::move(one));
    }
  }
  sequence = std::move(out);
  return {};
}

// The objects a stack or an unstack names, each resolved now; what to say if one is not seen.
std::string objects_now(ProcessRef self, const Request& r, std::vector<SchemaId>& out) {
  const BeliefContext& b = self.belief();
  for (std::size_t i = 0; i < r.objects.size(); ++i) {
    if (r.bound[i] != kNoSchema) {
      out.push_back(r.bound[i]);
      continue;
    }
    const Referents found = resolve(b, r.objects[i], true);
    if (r.objects[i].plural) {
      out.insert(out.end(), found.fit.begin(), found.fit.end());
    } else if (found.referent != kNoSchema) {
      out.push_back(found.referent);
    } else {
      return found.ambiguous ? which_one(b, r.objects[i], found.fit)
                             : "I can't find " + r.objects[i].text;
    }
  }
  return {};
}

Request bound_request(std::string fragment, std::vector<SchemaId> objects, const Request& like) {
  Request r;
  r.fragment = std::move(fragment);
  r.verb = like.verb;
  r.clause = like.clause;
  r.manner = like.manner;
  for (SchemaId id : objects) {
    r.objects.push_back(Phrase{});
    r.bound.push_back(id);
    r.antecedent.push_back(-1);
    r.grounds.push_back(-1);
  }
  return r;
}

// "Stack the squares": one pile, the largest at the bottom (of equal ones the first named), at
// most `kHighest` high — the requests that build it, each the next one put on the one before.
constexpr std::size_t kHighest = 3;
std::string stack(ProcessRef self, const Request& r, std::vector<Request>& out) {
  std::vector<SchemaId> pile;
  if (std::string why = objects_now(self, r, pile); !why.empty()) return why;
  if (pile.size() < 2) return "I need two things or more to make a pile";
  if (pile.size() > kHighest) return "I can stack at most three things: that is too high for me";
  const BeliefContext& b = self.belief();
  auto width = [&](SchemaId id) {
    return std::max(number_of(b, id, kVisualLength).value_or(0.0),
                    number_of(b, id, kVisualWidth).value_or(0.0));
  };
  // The largest at the bottom; "with the red one on top", "… at the bottom": as the person says
  // (of the pile's objects: "stack x, y and z with the circle on top").
  std::stable_sort(pile.begin(), pile.end(),
                   [&](SchemaId x, SchemaId y) { return width(x) > width(y) + 0.006; });
  if (r.landmark) {
    std::vector<SchemaId> others;
    for (const auto& [id, s] : b.schemas()) {
      if (s.type == SchemaType::Object && std::find(pile.begin(), pile.end(), id) == pile.end())
        others.push_back(id);
    }
    const SchemaId end = resolve(b, *r.landmark, true, others).referent;
    const auto it = std::find(pile.begin(), pile.end(), end);
    if (it == pile.end()) return "I don't know which of them you mean by " + r.landmark->text;
    pile.erase(it);
    const auto at = r.place == "top"                          ? pile.end()
                    : r.place == "middle" && pile.size() == 2 ? pile.begin() + 1
                                                              : pile.begin();
    pile.insert(at, end);
    if (r.other) {  // the other end named too
      const SchemaId other = resolve(b, *r.other, true, others).referent;
      const auto it2 = std::find(pile.begin(), pile.end(), other);
      if (it2 == pile.end() || other == end) {
        return "I don't know which of them you mean by " + r.other->text;
      }
      pile.erase(it2);
      pile.insert(r.place == "top" ? pile.begin() : pile.end(), other);
    }
  }
  for (std::size_t k = 1; k < pile.size(); ++k) {
    Request on = bound_request(kMove, {pile[k]}, r);
    on.place = "on";
    on.landmark_bound = pile[k - 1];
    out.push_back(std::move(on));
  }
  return {};
}

// "Unstack them", "take the red square off": each object named (or, none named, each resting on
// another), the highest first, put down on the table beside where it was (held: put down).
std::string unstack(ProcessRef self, const Trisk* t, Request r, std::vector<Request>& out) {
  const BeliefContext& b = self.belief();
  // "the pile", "both stacks": not an object but what rests on one
  std::erase_if(r.objects, [](const Phrase& p) { return p.pile; });
  r.bound.resize(r.objects.size());
  std::vector<SchemaId> tops;
  if (std::string why = objects_now(self, r, tops); !why.empty()) return why;
  const bool named = !tops.empty();
  const std::size_t before = out.size();
  if (!named) {
    for (const auto& [id, s] : b.schemas()) {
      if (s.type == SchemaType::Object && support_of(b, id) > t->actions.min_support) {
        tops.push_back(id);
      }
    }
  }
  std::stable_sort(tops.begin(), tops.end(), [&](SchemaId x, SchemaId y) {
    return location_of(b, x).value_or(Eigen::Vector3d::Zero()).z() >
           location_of(b, y).value_or(Eigen::Vector3d::Zero()).z();
  });
  for (SchemaId id : tops) {
    if (held_object(b) == id) {
      out.push_back(bound_request(kSetDown, {id}, r));
    } else if (support_of(b, id) > t->actions.min_support) {
      Request down = bound_request(kMove, {id}, r);
      down.place = "beside";
      out.push_back(std::move(down));
    } else if (named && tops.size() == 1) {
      return described(self, t, id) + " is on the table already";
    }
  }
  return out.size() == before ? "nothing is stacked" : std::string();
}

// The language's acts made plan fragments: a stack into the moves that build the pile, an
// unstack into those that take it apart, a put-down of what is not held refused, a turn of a
// round object refused. What to say when one cannot be done.
std::string expand_acts(ProcessRef self, const Trisk* t, std::vector<Request>& sequence,
                        const std::optional<Request>& last) {
  const std::optional<Request> last_turn =
      last && last->fragment == kTurn ? last : std::optional<Request>();
  std::vector<Request> out;
  const BeliefContext& b = self.belief();
  for (Request& r : sequence) {
    std::string why;
    const bool later = !r.antecedent.empty() && r.antecedent.front() >= 0;
    if (later) {  // its object is known once the clause before is done: "… and put it down"
      if (r.fragment == kUnstackAct) r.fragment = kSetDown;
      out.push_back(r);
    } else if (r.fragment == kStackAct) {
      why = stack(self, r, out);
    } else if (r.fragment == kUnstackAct) {
      why = unstack(self, t, r, out);
    } else {
      const SchemaId id = r.bound.empty()                ? kNoSchema
                          : r.bound.front() != kNoSchema ? r.bound.front()
                                                         : now(self, r.objects.front());
      const Schema* s = b.schema(id);
      const std::string* shape = s ? s->history.value(kShape) : nullptr;
      const bool held = id != kNoSchema && held_object(b) == id;
      if (r.fragment == kMove && (r.place == "back" || r.place == "where_it_was") &&
          held) {  // "put it back (where it was)"
        r.fragment = kSetDown;
        r.place.clear();
      } else if (r.fragment == kMove && r.place == "back" && r.distance == 0 && s &&
                 s->history.latest(kMovedFrom)) {  // "now put it back": where it was lifted from
        r.place = "where_it_was";
      }
      // "slide it back where it was": put there (a push goes along one direction); where it was
      // is known once it was moved
      if (r.place == "where_it_was" && r.fragment == kPush) r.fragment = kMove;
      if (r.place == "where_it_was" && !(s && s->history.latest(kMovedFrom))) {
        why = "I haven't moved " + (s ? described(self, t, id) : r.objects.front().text);
      }
      if (r.fragment == kTurn && r.place == "back") {  // "now turn it back"
        r.place.clear();
        r.angle = last_turn ? -last_turn->angle : 0;
        if (!last_turn) why = "I haven't turned it";
      }
      if (r.fragment == kSetDown && !held) {
        why = "I am not holding " + (s ? described(self, t, id) : r.objects.front().text);
      } else if (r.fragment == kTurn && shape && (*shape == "cylinder" || *shape == "ball")) {
        why = "I can't turn " + described(self, t, id) + " so that it looks different: it is round";
      }
      out.push_back(r);
    }
    if (!why.empty()) return why;
  }
  sequence = std::move(out);
  return {};
}

// One hand: a pick-up another request follows is a lift and a put-down where it was (the Explore
// fragment, §4.9), so that the hand is free for the next and nothing is dropped from the lift
// height — unless the next acts on what it lifted ("pick up the green circle and put it on the
// blue square"); the last pick-up of a sequence holds what it lifted — unless the engine
// parameter kPickUpShows is set (the Token Test's "pick up": lift, show, put back).
void put_back_before_the_next(std::vector<Request>& sequence, bool last_too) {
  for (std::size_t i = 0; i < sequence.size(); ++i) {
    if (sequence[i].fragment != kPickUp) continue;
    const bool next = i + 1 < sequence.size();
    const bool same = next && !sequence[i + 1].antecedent.empty() &&
                      sequence[i + 1].antecedent.front() == sequence[i].clause;
    if ((next && !same) || (!next && last_too)) sequence[i].fragment = kExplore;
  }
}

// `r` is the last request made.
void made(Conversation& c, const Request& r) {
  c.last = r;
  c.last_unresolved = false;
}

// The first sequence waiting for those before it, started once none of them runs any more.
void start_waiting(ProcessRef self, Trisk* t, Conversation& c) {
  const auto waiting = [](const Conversation::Running& r) { return r.root == kNoProcess; };
  if (!std::all_of(c.running.begin(), c.running.end(), waiting)) return;
  const auto next = std::find_if(c.running.begin(), c.running.end(), waiting);
  if (next != c.running.end()) next->root = request(self, t, next->current);
}

// Starts the first request of a sequence and keeps the rest for after it. What is asked while
// the robot acts on an earlier request waits for it to end ("touch the green square" … "and the
// red one too"): one arm does one thing at a time, and two requests at once would each take it
// from the other.
std::string start(ProcessRef self, Trisk* t, Conversation& c, const Understood& u) {
  Conversation::Running r;
  r.current = u.sequence.front();
  r.rest.assign(u.sequence.begin() + 1, u.sequence.end());
  if (!r.current.objects.empty()) r.said[r.current.clause] = r.current.objects.front();
  if (c.running.empty()) r.root = request(self, t, r.current);
  made(c, r.current);
  c.running.push_back(std::move(r));
  return u.note.empty() ? "okay" : u.note;
}

// "No, the red square": the running request withdrawn and made again with the new phrase; the
// last one made again so, when it is done already ("touch the blue square" … "no, I meant the
// blue circle").
std::string correct(ProcessRef self, Trisk* t, Conversation& c, const Understood& u) {
  if (c.running.empty() && !c.last) return "I am not doing anything to correct";
  const Request& corrected = c.running.empty() ? *c.last : c.running.back().current;
  if (u.corrected_place && corrected.place.empty()) return "I am not putting anything anywhere";
  if (c.running.empty()) {
    Conversation::Running again;
    again.current = *c.last;
    c.running.push_back(std::move(again));
  } else if (c.running.back().root != kNoProcess) {
    c.withdrawn.push_back(c.running.back().root);
    self.engine().cancel(c.running.back().root, "corrected");
  }
  const bool waits = c.running.size() > 1 && c.running.back().root == kNoProcess;
  Conversation::Running& r = c.running.back();
  if (u.correction && !r.current.objects.empty()) {
    Phrase& replaced = r.current.objects.back();
    replaced = u.correction->one ? inherit(*u.correction, replaced) : *u.correction;
    r.current.bound.back() = kNoSchema;  // (a plural's object: the correction names another)
  }
  if (u.corrected_place) correct_place(*u.corrected_place, r.current);
  r.root = waits ? kNoProcess : request(self, t, r.current);  // (one waiting keeps waiting)
  made(c, r.current);
  return "okay";
}

// "Don't touch the red circle": nothing of it is done, and a running request that does it to
// the same object is withdrawn.
std::string refuse(ProcessRef self, Trisk* t, Conversation& c, const Understood& u) {
  std::vector<SchemaId> named;
  std::vector<std::string> said;
  for (const Request& r : u.sequence) {
    for (const Phrase& p : r.objects) {
      said.push_back(p.text.empty() ? "anything" : p.text);
      if (p.text.empty()) continue;
      if (const SchemaId id = now(self, p); id != kNoSchema) named.push_back(id);
    }
  }
  const Request& r = u.sequence.front();
  for (std::size_t i = c.running.size(); i-- > 0;) {
    const Conversation::Running& run = c.running[i];
    const bool same_act = r.fragment.empty() || run.current.fragment == r.fragment ||
                          (r.fragment == kPickUp && run.current.fragment == kExplore);
    const auto bound = run.resolved.find(run.current.clause);
    const bool same_object =
        named.empty() || (bound != run.resolved.end() &&
                          std::find_first_of(bound->second.begin(), bound->second.end(),
                                             named.begin(), named.end()) != bound->second.end());
    if (same_act && same_object) {
      if (run.root != kNoProcess) {
        c.withdrawn.push_back(run.root);
        self.engine().cancel(run.root, "told not to");
      }
      c.running.erase(c.running.begin() + static_cast<std::ptrdiff_t>(i));
      pace(self, t, "");
    }
  }
  start_waiting(self, t, c);
  std::string verb = r.verb.empty() ? std::string("do that to") : r.verb;
  if (verb.ends_with(" me")) verb.replace(verb.size() - 2, 2, "you");  // "give me" → "give you"
  std::string where;
  if (r.landmark) where = " " + relation_words(r.place) + " " + r.landmark->text;
  return "okay, I won't " + verb + " " + join(said, u.sequence.size() > 1 ? " or " : " and ") +
         where;
}

// Acts on an understood utterance; what to say back.
std::string act(ProcessRef self, Trisk* t, Conversation& c, Understood u);

// Whether the last request's noun phrase has picked out no one object: it said which ones it
// could be, or, still running, it is still looking.
bool unresolved(const Conversation& c) {
  if (c.last_unresolved) return true;
  if (c.running.empty()) return false;
  const Conversation::Running& r = c.running.back();
  return r.root != kNoProcess && !r.current.objects.empty() &&
         !r.resolved.contains(r.current.clause);
}

// "Again", "now the blue one", "do the same with the blue square", or the answer to what the
// robot asked: the meaning it completes.
std::string follow_up(ProcessRef self, Trisk* t, Conversation& c, Understood& u) {
  if (c.asked && !u.objects_alone.empty() && !u.repeat) {  // "the red circle" — which one it was
    Conversation::Asked asked = std::move(*c.asked);
    c.asked.reset();
    Phrase answer = u.objects_alone.front();
    answer.plural = false;
    const std::vector<SchemaId> fit = find_every(self.belief(), answer.tokens);
    std::vector<SchemaId> meant;
    for (SchemaId id : asked.candidates) {
      if (std::find(fit.begin(), fit.end(), id) != fit.end()) meant.push_back(id);
    }
    if (meant.size() != 1) return "I still don't know which one you mean";
    asked.meaning.sequence[asked.request].bound[asked.object] = meant.front();
    return act(self, t, c, std::move(asked.meaning));
  }
  c.asked.reset();
  if (!c.last) return u.repeat ? "I haven't done anything yet" : "what should I do with it?";
  if (!u.repeat && !u.objects_alone.empty() && u.objects_alone.front().anaphor == Anaphor::None &&
      unresolved(c)) {  // "pick up the red one" … "the circle": the red circle
    Understood completed;
    completed.correction = u.objects_alone.front();
    completed.correction->one = true;  // it keeps what the phrase before said and it does not
    return correct(self, t, c, completed);
  }
  Request again = *c.last;
  again.clause = 0;
  if (!u.objects_alone.empty()) {  // with these objects instead
    Phrase p = u.objects_alone.front();
    if (p.one && p.anaphor == Anaphor::None && !again.objects.empty() &&
        !again.objects.front().text.empty()) {
      p = inherit(p, again.objects.front());
    }
    again.objects = {p};
    again.bound = {kNoSchema};
    again.antecedent = {-1};
    again.grounds = {-1};
  }
  Understood once;
  once.sequence = {again};
  return act(self, t, c, std::move(once));
}

std::string act(ProcessRef self, Trisk* t, Conversation& c, Understood u) {
  if (!u.reply.empty()) return u.reply;
  if (u.stop && u.sequence.empty()) return stop(self, t, c);
  if (u.stop && !c.running.empty()) stop(self, t, c);  // "wait, touch the red one instead"
  if (!t->ids().social || !t->ids().planning) return "I can't do that";
  if (u.repeat || !u.objects_alone.empty()) return follow_up(self, t, c, u);
  c.asked.reset();
  if (u.correction || u.corrected_place) return correct(self, t, c, u);
  if (u.negated) return refuse(self, t, c, u);
  std::string reply;
  if (!bind_anaphors(self, t, c, u, reply)) return reply;
  if (u.ability) {  // "can you lift the white square?"
    const Request& r = u.sequence.front();
    const SchemaId id =
        r.bound.front() != kNoSchema ? r.bound.front() : now(self, r.objects.front());
    if (id == kNoSchema) return "I don't see " + r.objects.front().text;
    remember(self, c, {id});
    return can_do(*t, r.fragment, id);
  }
  if (u.condition && !there_is(self.belief(), *u.condition)) {
    return "I see no " + nominal(u.condition->text) + ", so I won't do it";
  }
  if (std::string none = expand_plurals(self.belief(), u.sequence); !none.empty()) return none;
  if (std::string why = expand_acts(self, t, u.sequence, c.last); !why.empty()) return why;
  if (!u.choices.empty()) u.note = choose(self.belief(), u.choices, u.sequence.front());
  put_back_before_the_next(u.sequence, self.engine().parameters().get(kPickUpShows, false));
  if (u.sequence.front().description) {
    request(self, t, u.sequence.front());
    return "okay";
  }
  return start(self, t, c, u);
}

// Why a request failed, for a person: the innermost failure of the chain ("step 2: LiftUp
// failed: it slipped out of the hand" → "it slipped out of the hand"); a preempted action, and a
// condition no plan was left to try for (a class name is no word of theirs), in a person's words.
std::string why_for_a_person(const Failure& why) {
  const Failure& inner = innermost(why);
  if (inner.kind == Failure::Kind::LostResource) return "something else needed my " + inner.text;
  if (inner.kind == Failure::Kind::NoPlan) return "I found no way left to try";
  return words(inner);
}

// The objects each running request's phrases came to refer to (its root's bindings once its
// references resolved), kept by clause and written as the discourse's referents.
void watch_referents(ProcessRef self, Conversation& c) {
  for (Conversation::Running& run : c.running) {
    const Process* root = self.engine().process(run.root);
    if (root == nullptr) continue;
    std::vector<SchemaId> objects;
    for (std::size_t i = 0; i < run.current.objects.size() && i < root->bindings.size(); ++i) {
      const Schema* s = self.belief().schema(root->bindings[i]);
      if (s && s->type == SchemaType::Object) objects.push_back(s->id);
    }
    if (objects.size() != run.current.objects.size()) continue;
    run.resolved[run.current.clause] = objects;
    std::vector<SchemaId> all;
    for (const auto& [clause, ids] : run.resolved) all.insert(all.end(), ids.begin(), ids.end());
    remember(self, c, all);
  }
}

// The next request of a sequence, its phrases that point back bound to what the clause before
// came to mean ("… and put it on the blue square": what was picked up; "… then the other red
// circle": the red circle it was not). A put-down of what is no longer held is done already
// ("take it off and put it down"). False when nothing is left to do.
bool next_request(ProcessRef self, Trisk* t, Conversation& c, Conversation::Running& seq) {
  while (!seq.rest.empty()) {
    seq.current = seq.rest.front();
    seq.rest.erase(seq.rest.begin());
    Request& r = seq.current;
    for (std::size_t i = 0; i < r.objects.size(); ++i) {
      const auto grounding = seq.resolved.find(r.grounds[i]);
      if (r.grounds[i] >= 0 && grounding != seq.resolved.end() && !grounding->second.empty()) {
        ground(self, t, r.objects[i], grounding->second.front());
      }
      const auto meant = seq.resolved.find(r.antecedent[i]);
      if (r.antecedent[i] < 0 || meant == seq.resolved.end() || meant->second.empty()) continue;
      const Phrase& p = r.objects[i];
      if (p.anaphor == Anaphor::Other || p.anaphor == Anaphor::Another) {
        const auto said = seq.said.find(r.antecedent[i]);
        std::vector<SchemaId> found;
        std::string reply;
        if (other_than(self, p, said == seq.said.end() ? nullptr : &said->second, meant->second,
                       found, reply) == Found::Reply) {
          say(self, reply);
          return false;
        }
        r.bound[i] = found.front();
      } else {
        r.bound[i] = meant->second.front();
      }
    }
    const auto landmark = seq.resolved.find(r.landmark_from);
    if (r.landmark_from >= 0 && landmark != seq.resolved.end() && !landmark->second.empty()) {
      r.landmark_bound = landmark->second.front();
    }
    if (r.fragment == kSetDown && held_object(self.belief()) != r.bound.front()) continue;
    seq.said[r.clause] = r.objects.front();
    seq.root = request(self, t, r);
    made(c, r);
    return true;
  }
  return false;
}

// Follows the ends of requests: the next of a sequence once one is achieved; "I can't do that"
// with the reason once one fails (a reference that found nothing: its own reason).
void follow(ProcessRef self, Trisk* t, Conversation& c) {
  watch_referents(self, c);
  for (; t->ids().social && c.answered < t->ids().social->results().size(); ++c.answered) {
    const SocialMotivation::Result r = t->ids().social->results()[c.answered];
    const auto withdrawn = std::find(c.withdrawn.begin(), c.withdrawn.end(), r.root);
    if (withdrawn != c.withdrawn.end()) {
      c.withdrawn.erase(withdrawn);
      continue;
    }
    const auto seq = std::find_if(c.running.begin(), c.running.end(),
                                  [&](const Conversation::Running& s) { return s.root == r.root; });
    // Its object was not where it was believed: look for it again, once.
    const bool lost = innermost(r.why).code == kNotWhereSeen;
    if (!r.achieved && lost && seq != c.running.end() && !seq->retried) {
      seq->retried = true;
      seq->root = request(self, t, seq->current);
      continue;
    }
    if (!r.achieved && r.why.kind == Failure::Kind::Reply) {
      say(self, words(r.why));  // a reference found nothing: its reply is said as it is
      c.last_unresolved = true;
    } else if (!r.achieved) {
      say(self, "I can't do that: " + why_for_a_person(r.why));
      // Giving up, the hand goes home: out of the camera's view of the table, so what became
      // of the object is seen again.
      self.engine().instantiate(kRetractHome, {}, t->actions.give_up_priority);
    }
    if (seq == c.running.end()) continue;
    if (!(r.achieved && next_request(self, t, c, *seq))) {
      c.running.erase(seq);
      if (c.running.empty()) pace(self, t, "");
      start_waiting(self, t, c);
    }
  }
}

// The phrases of the request an utterance makes, for the next to point back to ("the blue
// one").
std::vector<Phrase> phrases_said(const Understood& u) {
  std::vector<Phrase> out;
  for (const Request& r : u.sequence) {
    for (const Phrase& p : r.objects) {  // ("one of the red ones" says what kind)
      if ((!p.anaphoric() || !p.tokens.empty()) && !p.text.empty()) out.push_back(p);
    }
  }
  return out;
}

// The phrases a question names, for what is said next to point back to ("how many squares are
// there?" … "touch the blue one": the blue square).
std::vector<Phrase> phrases_asked(const ParseNode& question) {
  std::vector<Phrase> out;
  for (const ParseNode& c : question.children) {
    if (c.category != "NP" && c.category != "Plural") continue;
    Phrase p = read_phrase(c);
    if (!p.anaphoric() || !p.tokens.empty()) out.push_back(std::move(p));
  }
  return out;
}

// A question's answer; its noun phrases that point back resolved from the discourse.
std::string ask(ProcessRef self, Trisk* t, Conversation& c, const ParseNode& question) {
  const BeliefContext& b = self.belief();
  const Refer refer = [&](const Phrase& p) {
    Referents r;
    if (!p.done.empty()) {
      r.fit = done_like(self, t, p);
      if (!r.fit.empty()) r.referent = r.fit.front();
      return r;
    }
    if (p.anaphor != Anaphor::It && p.anaphor != Anaphor::Them) return resolve(b, p, true);
    r.fit = last_referents(b, t->ids().language);
    if (r.fit.empty() && held_object(b) != kNoSchema) r.fit = {held_object(b)};
    if (r.fit.size() == 1) r.referent = r.fit.front();
    r.ambiguous = r.fit.size() > 1;
    return r;
  };
  const Answer a = answer(*t, b, question, refer, words_of(self, t));
  remember(self, c, a.about);
  return a.text;
}

// Words as one text, a space between each two.
std::string joined(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "" : " ") + w;
  return out;
}

// The utterance with a word the lexicon lacks replaced by one it relates it to (a lexical
// database, related_words.hpp), and what it took the word to mean; none if there is no such.
std::optional<std::pair<std::string, std::string>> related(const Trisk* t,
                                                           const std::string& utterance,
                                                           const ParseResult& r) {
  if (!t->models->related || r.unknown.size() != 1) return std::nullopt;
  for (const std::string& known : t->models->related->known_words_for(r.unknown.front())) {
    std::vector<std::string> words = Lexicon::words(utterance);
    std::replace(words.begin(), words.end(), r.unknown.front(), known);
    const std::string rewritten = joined(words);
    if (t->parser.parse(rewritten).ok()) {
      return std::pair{rewritten, "I take \"" + r.unknown.front() + "\" to mean \"" + known + "\""};
    }
  }
  return std::nullopt;
}

// The utterance with each word the lexicon lacks read as the word it is one slip from
// (spelling.hpp: "sqaure" as "square"), and what it took them to mean; none unless the utterance
// then parses (of a word's readings, the first that does). A word with no reading may be one the
// lexicon has only inside a longer entry ("to" of "to the right" in "slide it to the rigth").
std::optional<std::pair<std::string, std::string>> respelled(const Trisk* t,
                                                             const std::string& utterance,
                                                             const ParseResult& r) {
  std::vector<std::string> words = Lexicon::words(utterance);
  std::vector<std::string> readings_said;
  for (const std::string& unknown : r.unknown) {
    const std::vector<std::string> readings = t->models->spelling.known_words_for(unknown);
    if (readings.empty()) continue;
    const auto fits = std::find_if(readings.begin(), readings.end(), [&](const std::string& w) {
      std::vector<std::string> tried = words;
      std::replace(tried.begin(), tried.end(), unknown, w);
      const ParseResult p = t->parser.parse(joined(tried));
      return p.ok() || (p.status == ParseResult::Status::UnknownWord &&
                        std::find(p.unknown.begin(), p.unknown.end(), unknown) == p.unknown.end());
    });
    if (fits == readings.end()) return std::nullopt;
    std::replace(words.begin(), words.end(), unknown, *fits);
    readings_said.push_back("\"" + unknown + "\" to mean \"" + *fits + "\"");
  }
  std::string said;  // "a" to mean "b", "c" to mean "d" and "e" to mean "f"
  for (std::size_t i = 0; i < readings_said.size(); ++i) {
    said += (i == 0 ? "" : i + 1 == readings_said.size() ? " and " : ", ") + readings_said[i];
  }
  if (said.empty() || !t->parser.parse(joined(words)).ok()) return std::nullopt;
  return std::pair{joined(words), "I take " + said};
}

// The utterance without the question marks inside it ("could you slide it back 5 cm? then touch
// the yellow square": one request of two clauses), if it has any; the last one stays.
std::optional<std::string> without_inner_marks(const std::string& utterance) {
  std::vector<std::string> words = Lexicon::words(utterance);
  if (words.size() < 2) return std::nullopt;
  const auto inner = std::remove(words.begin(), words.end() - 1, std::string("?"));
  if (inner == words.end() - 1) return std::nullopt;
  words.erase(inner, words.end() - 1);
  return joined(words);
}

// What to say to one utterance, after acting on it.
std::string hear(ProcessRef self, Trisk* t, Conversation& c, const std::string& utterance) {
  ParseResult r = t->parser.parse(utterance);
  if (r.status == ParseResult::Status::Ungrammatical) {
    if (const auto one = without_inner_marks(utterance)) {
      if (ParseResult whole = t->parser.parse(*one); whole.ok()) r = std::move(whole);
    }
  }
  std::string meant;  // what a word it did not know was taken to mean
  if (r.status == ParseResult::Status::UnknownWord) {
    if (const auto guess = related(t, utterance, r)) {
      meant = guess->second + ": ";
      r = t->parser.parse(guess->first);
    } else if (const auto typed = respelled(t, utterance, r)) {
      meant = typed->second + ": ";
      r = t->parser.parse(typed->first);
    }
  }
  if (r.status == ParseResult::Status::UnknownWord ||
      r.status == ParseResult::Status::Ungrammatical) {
    if (std::optional<ParseResult> within = request_within(t->parser, utterance)) {
      // done, saying what it was taken to be
      meant = "I take it you mean \"" + within->tree->child("Core")->text + "\"" +
              (r.unknown.empty() ? "" : " (I don't know " + r.unknown_named + ")") + ": ";
      r = std::move(*within);
    }
  }
  if (!r.ok()) {
    self.write_own(kNotUnderstood, r.message);
    return r.message;
  }
  self.write_own(kUnderstood, r.tree->text);
  Understood u = understand(*r.tree);
  const std::vector<Phrase> said = u.question ? phrases_asked(*u.question) : phrases_said(u);
  const std::string reply =
      u.question ? ask(self, t, c, *u.question) : act(self, t, c, std::move(u));
  if (!said.empty()) c.said = said;
  return meant + reply;
}

Behavior Language(ProcessRef self, Trisk* t) {
  Tick read = -1;
  Conversation conversation;
  for (;;) {
    if (const InteractionHistory* heard = self.belief().unbound_history(t->ids().hearing)) {
      std::vector<std::string> utterances;  // read before anything writes to a history
      for (const HistoryEntry* e : heard->since(kHeard, read + 1))
        utterances.push_back(*value_in(e, kHeard));
      read = self.now();
      for (const std::string& u : utterances) {
        // A fault in reading one utterance (a bug) is traced and answered; the robot still hears.
        try {
          say(self, hear(self, t, conversation, u));
        } catch (const std::exception& e) {
          self.write_own(kFault, std::string(e.what()));
          say(self, "something went wrong as I thought about that: " + std::string(e.what()));
        }
      }
    }
    follow(self, t, conversation);
    co_await next_tick();
  }
}

Behavior Reference(ProcessRef self, Trisk* t) {
  const SchemaId me = self.binding(0);
  const std::string label = self.belief().schema(me)->label;
  const std::optional<Phrase> phrase = read_phrase(t->parser, label);
  if (!phrase) {
    const Failure reply = Failure::reply("I don't understand " + label);
    self.engine().delete_schema(me, reply);
    co_return Outcome::failure(reply);
  }
  const SimTime tick = self.engine().tick_period();
  Tick looked = 0;  // ticks with the table in view
  for (;;) {
    // Nothing bound to it any more (its request was corrected or cancelled): not needed.
    if (self.belief().schema(me)->processes.size() <= 1) {
      self.engine().delete_schema(me, "no longer needed");
      co_return Outcome::success();
    }
    const bool settle = looked * tick >= t->actions.resolve_for;
    // An order or a place is judged among what is seen: after a first look at the table.
    const bool ready = !phrase->ranked() || looked * tick >= t->actions.rank_after || settle;
    const Referents found = ready ? resolve(self.belief(), *phrase, settle) : Referents{};
    if (found.referent != kNoSchema) {
      self.engine().resolve_reference(me, found.referent);
      co_return Outcome::success();
    }
    // Two or more that fit, seen a second: which one is asked at once; nothing that fits, only
    // after the full look.
    if (settle || (found.ambiguous && looked * tick >= t->actions.rank_after)) {
      const Failure reply = Failure::reply(
          found.ambiguous     ? which_one(self.belief(), *phrase, found.fit, words_of(self, t))
          : found.no_landmark ? "I can't find " + phrase->landmark->text
                              : "I can't find " + phrase->text);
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

void define_language(Trisk& trisk, TriskStart& start) {
  if (start.planning == nullptr) return;  // its requests are planned
  Planning& planning = *start.planning;
  define(trisk, {.name = kLanguage, .kind = ProcessKind::Sensory}, Language);
  define(trisk,
         {.name = kReference, .kind = ProcessKind::Coordination, .slots = {{"reference", {}}}},
         Reference);
  const BindingSlot ref{"ref", SchemaType::Reference};
  trisk.engine.define({.name = kAwaitReferent,
                       .kind = ProcessKind::Sensory,
                       .slots = {{"ref", std::nullopt}},
                       .function = AwaitReferent});
  planning.define(PlanFragmentClass{
      .name = kLookForReferent,
      .slots = {ref},
      .steps = {{{kLookingAtTable, {}}}, {{kLookingAtTable, {}}, {kAwaitReferent, {"ref"}}}},
      .effects = {{std::string(Planning::kResolved), {"ref"}}}});
}

}  // namespace osm::behaviors
