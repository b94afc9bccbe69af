// thesis §3.5.2 (speech output: "object descriptions ... from the category labels within the
// interaction history"), §1.1.4 and §3.4.4 (affordances as predicted outcomes): answering
// questions from the belief context as it stands.
//
//   what color is the ball        the referent's latest `color` ("the ball is red")
//   is the green block heavy      its `weight` against the asked one ("yes" / "no, it is light" /
//                                 "I don't know")
//   what is heavy                 every object schema with that weight, described
//   what did you touch            every object the verb's fragment (Tap) succeeded on, oldest
//                                 first
//   is the battery liftable       the predicted success of the affordance's fragment (Lift):
//                                 above one half "yes", below "probably not", the prior (no
//                                 experience at all) "I don't know yet"
//
// The noun phrase is matched now (a unique best match, engine/reference.hpp); a question about
// something not in view is answered "I don't see …".
#include <algorithm>
#include <array>

#include "behaviors/belief_read.hpp"
#include "behaviors/trisk.hpp"
#include "engine/reference.hpp"

namespace osm::behaviors {
namespace {

const std::string* category(const Schema& s, const std::string& field) {
  return text_of(s.history.latest(field));
}

// The referent of a noun phrase now, or null.
const Schema* referent(const Trisk& t, const BeliefContext& b, const std::string& phrase) {
  const NounPhrase np = read_noun_phrase(t.parser.lexicon(), phrase, kCategories);
  const ReferentSearch found = find_referent(b, np.tokens, np.definite, true);
  return b.schema(found.referent);
}

std::string join(const std::vector<std::string>& parts) {
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    out += (i == 0 ? "" : i + 1 == parts.size() ? " and " : ", ") + parts[i];
  }
  return out;
}

}  // namespace

std::string describe(const Schema& s) {
  const std::string* color = category(s, "color");
  const std::string* shape = category(s, "shape");
  return "the " + (color ? *color + " " : "") + (shape ? *shape : "thing");
}

std::string answer(const Trisk& t, const BeliefContext& b, const ParseNode& question) {
  const ParseNode* np = question.child("NP");
  const Schema* s = np ? referent(t, b, np->text) : nullptr;
  if (np && s == nullptr) return "I don't see " + np->text;
  if (const ParseNode* attr = question.child("Attribute")) {  // what color is the ball
    const std::string& field = attr->entry->feature("field");
    const std::string* v = category(*s, field);
    if (v == nullptr) return "I don't know its " + attr->text;
    return np->text + " is " + *v;
  }
  if (const ParseNode* affordance = question.child("Affordance")) {  // is the battery liftable
    const BehaviorClass* cls = t.engine.classes().find(affordance->entry->feature("fragment"));
    if (cls == nullptr || t.planning == nullptr) return "I don't know";
    const std::array<SchemaId, 1> bound = {s->id};
    const double p = t.planning->predict(cls->id, bound).likelihood;
    if (p == t.planning->config().prediction.prior_likelihood) return "I don't know yet";
    return p > 0.5 ? "yes" : "probably not";
  }
  const ParseNode* property = question.child("Property");
  if (np && property) {  // is the green block heavy
    const LexicalEntry& asked = *property->all("Weight").front()->entry;
    const std::string* v = category(*s, "weight");
    if (v == nullptr) return "I don't know";
    return *v == asked.feature("weight") ? "yes" : "no, it is " + *v;
  }
  std::vector<std::string> found;
  if (property) {  // what is heavy
    const std::string& weight = property->all("Weight").front()->entry->feature("weight");
    for (const auto& [id, o] : b.schemas()) {
      const std::string* v = category(o, "weight");
      if (o.type == SchemaType::Object && v && *v == weight) found.push_back(describe(o));
    }
    return found.empty() ? "nothing I know of" : join(found);
  }
  // what did you touch: the objects the verb's fragment succeeded on, in the order it did.
  const ParseNode* verb = question.child("Verb");
  const BehaviorClass* done =
      verb ? t.engine.classes().find(verb->entry->feature("fragment")) : nullptr;
  if (done == nullptr) return "I don't know";
  std::vector<std::pair<Tick, std::string>> acted_on;
  for (const auto& [id, o] : b.schemas()) {
    if (o.type != SchemaType::Object) continue;
    for (const HistoryEntry* e : o.history.outcomes()) {
      if (e->outcome()->cls == done->id && e->outcome()->success) {
        acted_on.emplace_back(e->tick, describe(o));
      }
    }
  }
  std::sort(acted_on.begin(), acted_on.end());
  for (const auto& [tick, d] : acted_on) found.push_back(d);
  return found.empty() ? "nothing" : join(found);
}

}  // namespace osm::behaviors
