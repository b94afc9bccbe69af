// thesis §3.5.2 (directive speech acts), in the simplest form until the parser and reference
// processes of the language perspective replace it: an utterance "VERB the A B [and the C D]" —
// "group", "pick up", "hand me", "touch" — whose noun phrases are a colour and a shape word. Each
// noun phrase is matched against the `color` and `shape` attributes of the object schemas (both
// must match, and only one schema may); the verb's plan fragment is then requested from the
// social motivation with the matched schemas. A phrase that matches nothing for `resolve_for`
// gets the reply "I can't find the …"; an utterance of any other form gets "I didn't understand
// …". The Commands process reads what Hearing writes.
#include <algorithm>
#include <cctype>
#include <optional>
#include <sstream>

#include "behaviors/belief_read.hpp"
#include "behaviors/trisk.hpp"
#include "engine/awaitables.hpp"

namespace osm::behaviors {
namespace {

struct Directive {
  std::string fragment;
  std::vector<std::string> phrases;  // "green block", …
};

// The verb's fragment and the noun phrases, or nothing for an utterance of another form.
std::optional<Directive> parse(const std::string& utterance) {
  std::string clean;
  for (char c : utterance) {
    if (std::isalpha(static_cast<unsigned char>(c)) || c == ' ') {
      clean += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
  }
  std::istringstream in(clean);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  static const std::vector<std::pair<std::vector<std::string>, std::string>> kVerbs = {
      {{"group"}, "Group"},
      {{"pick", "up"}, "PickUp"},
      {{"hand", "me"}, "HandMe"},
      {{"touch"}, "Tap"}};
  for (const auto& [verb, fragment] : kVerbs) {
    if (words.size() < verb.size() || !std::equal(verb.begin(), verb.end(), words.begin())) {
      continue;
    }
    Directive d{fragment, {}};
    std::size_t i = verb.size();
    while (i + 2 < words.size() && words[i] == "the") {
      d.phrases.push_back(words[i + 1] + " " + words[i + 2]);
      i += 3;
      if (i < words.size() && words[i] == "and") ++i;
    }
    const std::size_t wanted = fragment == "Group" ? 2 : 1;
    if (i == words.size() && d.phrases.size() == wanted) return d;
  }
  return std::nullopt;
}

bool has(const Schema& s, const char* field, const std::string& value) {
  const std::string* v = text_of(s.history.latest(field));
  return v && *v == value;
}

// The one object schema whose colour and shape are the phrase's two words.
SchemaId referent(const BeliefContext& b, const std::string& phrase) {
  const std::string color = phrase.substr(0, phrase.find(' '));
  const std::string shape = phrase.substr(phrase.find(' ') + 1);
  SchemaId found = kNoSchema;
  for (const auto& [id, s] : b.schemas()) {
    if (s.type != SchemaType::Object || !has(s, "color", color) || !has(s, "shape", shape))
      continue;
    if (found != kNoSchema) return kNoSchema;  // not unique
    found = id;
  }
  return found;
}

// Tries to resolve every phrase of a waiting directive: requests it once all resolve, replies
// and drops it once one has failed to for `resolve_for`. Whether it is done.
bool resolve(ProcessRef self, Trisk* t, const Directive& d, Tick asked) {
  std::vector<SchemaId> objects;
  for (const std::string& phrase : d.phrases) {
    const SchemaId s = referent(self.belief(), phrase);
    if (s != kNoSchema) {
      objects.push_back(s);
      continue;
    }
    if ((self.now() - asked) * self.engine().tick_period() < t->actions.resolve_for) return false;
    t->say("I can't find the " + phrase);
    return true;
  }
  t->say("okay");
  if (t->social) t->social->request(*t->planning, d.fragment, std::move(objects));
  return true;
}

Behavior Commands(ProcessRef self, Trisk* t) {
  Tick read = -1;
  std::vector<std::pair<Directive, Tick>> waiting;
  for (;;) {
    if (const InteractionHistory* heard = self.belief().unbound_history(t->hearing)) {
      for (const HistoryEntry* e : heard->since("heard", read + 1)) {
        const std::string& utterance = *text_of(e);
        if (std::optional<Directive> d = parse(utterance)) {
          waiting.emplace_back(std::move(*d), self.now());
        } else {
          t->say("I didn't understand \"" + utterance + "\"");
        }
      }
    }
    read = self.now();
    std::erase_if(waiting, [&](const auto& w) { return resolve(self, t, w.first, w.second); });
    co_await next_tick();
  }
}

}  // namespace

void define_commands(Trisk& t) {
  define(t, {.name = "Commands", .kind = ProcessKind::Sensory}, Commands);
}

}  // namespace osm::behaviors
