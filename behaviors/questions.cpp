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
//   which tokens are red          every object the plural and the description fit fully, from
//                                 the robot's left to its right, described
//   how many circles are there    how many objects the plural fits fully ("there are five")
//   where is the green square     the referent's place by its nearest neighbour ("the green
//                                 square is to the left of the red cylinder")
//
// The Token Test's questions (thesis §5.2) are the last three. An object is described by its
// colour and shape, and by its size too where another object of that colour and shape is seen
// ("the small red cylinder"). The noun phrase is matched now (a unique best match,
// engine/reference.hpp); a question about something not in view is answered "I don't see …".
#include <algorithm>
#include <array>
#include <cmath>

#include "behaviors/belief_read.hpp"
#include "behaviors/trisk.hpp"
#include "engine/reference.hpp"

namespace osm::behaviors {
namespace {

const std::string* category(const Schema& s, const std::string& field) {
  return text_of(s.history.latest(field));
}

bool same(const std::string* a, const std::string* b) { return a && b && *a == *b; }

// The referent of a noun phrase now, or null.
const Schema* referent(const Trisk& t, const BeliefContext& b, const std::string& phrase) {
  const NounPhrase np = read_noun_phrase(t.parser.lexicon(), phrase, kCategories);
  const ReferentSearch found = find_referent(b, np.tokens, np.definite, true);
  return b.schema(found.referent);
}

// The object schemas a plural phrase fits fully, from the robot's left to its right.
std::vector<const Schema*> every(const Trisk& t, const BeliefContext& b, const std::string& words) {
  const NounPhrase np = read_noun_phrase(t.parser.lexicon(), "the " + words, kCategories);
  std::vector<const Schema*> out;
  for (SchemaId id : find_every(b, np.tokens)) out.push_back(b.schema(id));
  auto leftward = [&](const Schema* s) {
    return location_of(b, s->id).value_or(Eigen::Vector3d::Zero()).y();
  };
  std::stable_sort(out.begin(), out.end(),
                   [&](const Schema* x, const Schema* y) { return leftward(x) > leftward(y); });
  return out;
}

std::string join(const std::vector<std::string>& parts) {
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    out += (i == 0 ? "" : i + 1 == parts.size() ? " and " : ", ") + parts[i];
  }
  return out;
}

std::string number_word(std::size_t n) {
  static const std::array<const char*, 21> kWords = {
      "no",       "one",     "two",     "three",     "four",     "five",     "six",
      "seven",    "eight",   "nine",    "ten",       "eleven",   "twelve",   "thirteen",
      "fourteen", "fifteen", "sixteen", "seventeen", "eighteen", "nineteen", "twenty"};
  return n < kWords.size() ? kWords[n] : std::to_string(n);
}

// what color is the ball
std::string attribute_of(const Schema& s, const ParseNode& np, const ParseNode& attr) {
  const std::string* v = category(s, attr.entry->feature("field"));
  if (v == nullptr) return "I don't know its " + attr.text;
  return np.text + " is " + *v;
}

// is the battery liftable
std::string affordance_of(const Trisk& t, const Schema& s, const ParseNode& affordance) {
  const BehaviorClass* cls = t.engine.classes().find(affordance.entry->feature("fragment"));
  if (cls == nullptr || t.planning == nullptr) return "I don't know";
  const std::array<SchemaId, 1> bound = {s.id};
  const double p = t.planning->predict(cls->id, bound).likelihood;
  if (p == t.planning->config().prediction.prior_likelihood) return "I don't know yet";
  return p > 0.5 ? "yes" : "probably not";
}

// is the green block heavy
std::string has_property(const Schema& s, const ParseNode& property) {
  const LexicalEntry& asked = *property.all("Weight").front()->entry;
  const std::string* v = category(s, "weight");
  if (v == nullptr) return "I don't know";
  return *v == asked.feature("weight") ? "yes" : "no, it is " + *v;
}

// what is heavy
std::string having(const BeliefContext& b, const ParseNode& property) {
  const std::string& weight = property.all("Weight").front()->entry->feature("weight");
  std::vector<std::string> found;
  for (const auto& [id, o] : b.schemas()) {
    const std::string* v = category(o, "weight");
    if (o.type == SchemaType::Object && v && *v == weight) found.push_back(describe(b, o));
  }
  return found.empty() ? "nothing I know of" : join(found);
}

// what did you touch: the objects the verb's fragment succeeded on, in the order it did.
std::string done_on(const Trisk& t, const BeliefContext& b, const ParseNode& verb) {
  const BehaviorClass* done = t.engine.classes().find(verb.entry->feature("fragment"));
  if (done == nullptr) return "I don't know";
  std::vector<std::pair<Tick, std::string>> acted_on;
  for (const auto& [id, o] : b.schemas()) {
    if (o.type != SchemaType::Object) continue;
    for (const HistoryEntry* e : o.history.outcomes()) {
      if (e->outcome()->cls == done->id && e->outcome()->success) {
        acted_on.emplace_back(e->tick, describe(b, o));
      }
    }
  }
  std::sort(acted_on.begin(), acted_on.end());
  std::vector<std::string> found;
  for (const auto& [tick, d] : acted_on) found.push_back(d);
  return found.empty() ? "nothing" : join(found);
}

// which tokens are red
std::string which(const Trisk& t, const BeliefContext& b, const ParseNode& plural,
                  const ParseNode& modifier) {
  std::vector<std::string> found;
  for (const Schema* s : every(t, b, modifier.text + " " + plural.text)) {
    found.push_back(describe(b, *s));
  }
  return found.empty() ? "none that I see" : join(found);
}

// how many circles are there
std::string how_many(const Trisk& t, const BeliefContext& b, const ParseNode& plural) {
  const std::size_t n = every(t, b, plural.text).size();
  if (n == 0) return "I see no " + plural.text;
  return std::string(n == 1 ? "there is " : "there are ") + number_word(n);
}

// where is the green square: the relation to the nearest other object that the robot sees, from
// its point of view (x away from it, y to its left), as places.cpp reads the relations.
std::string where(const BeliefContext& b, const Schema& s, const std::string& phrase) {
  const auto at = location_of(b, s.id);
  if (!at) return "I don't know where " + phrase + " is";
  const Schema* nearest = nullptr;
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();
  for (const auto& [id, o] : b.schemas()) {
    const auto there =
        o.type == SchemaType::Object && id != s.id ? location_of(b, id) : std::nullopt;
    if (!there) continue;
    const Eigen::Vector2d d = at->head<2>() - there->head<2>();
    if (nearest == nullptr || d.norm() < offset.norm()) {
      nearest = &o;
      offset = d;
    }
  }
  if (nearest == nullptr) return phrase + " is the only thing I see";
  const char* relation = std::abs(offset.y()) >= std::abs(offset.x())
                             ? (offset.y() > 0 ? " is to the left of " : " is to the right of ")
                             : (offset.x() > 0 ? " is behind " : " is in front of ");
  return phrase + relation + describe(b, *nearest);
}

}  // namespace

std::string describe(const BeliefContext& b, const Schema& s) {
  const std::string* color = category(s, "color");
  const std::string* shape = category(s, "shape");
  const std::string* size = category(s, "size");
  bool twin = false;  // another object of its colour and shape: its size tells them apart
  for (const auto& [id, o] : b.schemas()) {
    twin = twin || (o.type == SchemaType::Object && id != s.id &&
                    same(category(o, "color"), color) && same(category(o, "shape"), shape));
  }
  return "the " + (twin && size ? *size + " " : "") + (color ? *color + " " : "") +
         (shape ? *shape : "thing");
}

std::string answer(const Trisk& t, const BeliefContext& b, const ParseNode& question) {
  if (const ParseNode* plural = question.child("Plural")) {
    const ParseNode* modifier = question.child("Modifier");
    return modifier ? which(t, b, *plural, *modifier) : how_many(t, b, *plural);
  }
  const ParseNode* np = question.child("NP");
  const Schema* s = np ? referent(t, b, np->text) : nullptr;
  if (np && s == nullptr) return "I don't see " + np->text;
  const ParseNode* property = question.child("Property");
  if (np) {
    if (question.child("Where")) return where(b, *s, np->text);
    if (const ParseNode* attr = question.child("Attribute")) return attribute_of(*s, *np, *attr);
    if (const ParseNode* aff = question.child("Affordance")) return affordance_of(t, *s, *aff);
    if (property) return has_property(*s, *property);
  }
  if (property) return having(b, *property);
  const ParseNode* verb = question.child("Verb");
  return verb ? done_on(t, b, *verb) : "I don't know";
}

}  // namespace osm::behaviors
