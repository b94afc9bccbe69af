// The discourse as the belief context keeps it — see discourse.hpp.
#include "behaviors/discourse.hpp"

#include <algorithm>

#include "behaviors/belief_read.hpp"
#include "engine/belief/reference.hpp"

namespace osm::behaviors {
namespace {

bool same(const std::string* a, const std::string* b) { return a && b && *a == *b; }

// The singular Shape entry of a plural noun ("circles" → the entry of "circle").
const LexicalEntry* singular_of(const Lexicon& lexicon, const LexicalEntry& plural) {
  const std::string& word = plural.words.front();
  for (const LexicalEntry& e : lexicon.entries()) {
    if (e.category == "Shape" && e.words.size() == 1 && word.starts_with(e.words.front()) &&
        e.feature("shape") == plural.feature("shape")) {
      return &e;
    }
  }
  return nullptr;
}

void add(Vocabulary& v, const LexicalEntry& e) {
  for (const char* field : {"shape", "size"}) {
    if (e.feature(field).empty()) continue;
    v.words.push_back({field, e.feature(field), e.words.front()});
  }
}

}  // namespace

std::vector<SchemaId> last_referents(const BeliefContext& b, ProcessId language) {
  const InteractionHistory* h = b.unbound_history(language);
  const Vector* ids = h ? h->value(kReferents) : nullptr;
  std::vector<SchemaId> out;
  for (double id : ids ? *ids : Vector{}) {
    const auto s = static_cast<SchemaId>(id);
    const Schema* schema = b.schema(s);
    if (schema && schema->type == SchemaType::Object) out.push_back(s);
  }
  return out;
}

SchemaId held_object(const BeliefContext& b) {
  for (const auto& [id, s] : b.schemas()) {
    if (s.type == SchemaType::Object && s.history.is_true(kHeld)) {
      return id;
    }
  }
  return kNoSchema;
}

std::vector<SchemaId> ever_held(const BeliefContext& b) {
  std::vector<std::pair<Tick, SchemaId>> held;
  for (const auto& [id, o] : b.schemas()) {
    if (o.type != SchemaType::Object) continue;
    for (const HistoryEntry* e : o.history.since(kHeld, 0)) {
      if (const bool* h = value_in(e, kHeld); h && *h) {
        held.emplace_back(e->tick, id);
        break;
      }
    }
  }
  std::sort(held.begin(), held.end());
  std::vector<SchemaId> out;
  for (const auto& [tick, id] : held) out.push_back(id);
  return out;
}

std::vector<SchemaId> acted_on(const BeliefContext& b, ClassId fragment) {
  std::vector<std::pair<Tick, SchemaId>> done;
  for (const auto& [id, o] : b.schemas()) {
    if (o.type != SchemaType::Object) continue;
    for (const HistoryEntry* e : o.history.outcomes()) {
      if (e->outcome()->cls == fragment && e->outcome()->success) done.emplace_back(e->tick, id);
    }
  }
  std::sort(done.begin(), done.end());
  std::vector<SchemaId> out;
  for (const auto& [tick, id] : done) out.push_back(id);
  return out;
}

std::string Vocabulary::word_for(const std::string& field, const std::string& value) const {
  for (const Word& w : words) {
    if (w.field == field && DescriptionToken{field, w.value}.admits(value)) return w.word;
  }
  return {};
}

Vocabulary vocabulary(const BeliefContext& b, ProcessId hearing, const Lexicon& lexicon) {
  Vocabulary v;
  const InteractionHistory* h = b.unbound_history(hearing);
  const std::vector<const HistoryEntry*> heard =
      h ? h->since(kHeard, 0) : std::vector<const HistoryEntry*>{};
  for (auto it = heard.rbegin(); it != heard.rend(); ++it) {
    const std::string* text = value_in(*it, kHeard);
    if (text == nullptr) continue;
    const Lattice lattice = lexicon.lattice(*text);
    for (const std::vector<Lattice::Edge>& at : lattice.from) {
      std::size_t longest = 0;  // a word inside a longer entry is that entry's ("can you see")
      for (const Lattice::Edge& edge : at) longest = std::max(longest, edge.words);
      for (const Lattice::Edge& edge : at) {
        const LexicalEntry& e = *edge.entry;
        if ((e.category == "Shape" || e.category == "Size") && edge.words == longest) add(v, e);
        if (e.category == "Nouns") {
          if (const LexicalEntry* one = singular_of(lexicon, e)) add(v, *one);
        }
        // "tokens", "circle": the words the test names them by
        const std::string& calls = e.feature("calls");
        for (std::size_t from = 0; from < calls.size();) {
          const std::size_t comma = std::min(calls.find(',', from), calls.size());
          const std::string word = calls.substr(from, comma - from);
          for (const LexicalEntry& named : lexicon.entries()) {
            if (named.category == "Shape" && named.words == std::vector<std::string>{word}) {
              add(v, named);
            }
          }
          from = comma + 1;
        }
      }
    }
  }
  for (const LexicalEntry& e : lexicon.entries()) {  // the robot's own words, after the person's
    if (e.category == "Shape" && e.feature("default") == "yes") add(v, e);
  }
  return v;
}

std::string describe(const BeliefContext& b, const Schema& s, const Vocabulary& words) {
  const std::string* color = s.history.value(kColor);
  const std::string* shape = s.history.value(kShape);
  const std::string* size = s.history.value(kSize);
  bool twin = false;  // another object of its colour and shape: its size tells them apart
  for (const auto& [id, o] : b.schemas()) {
    twin = twin || (o.type == SchemaType::Object && id != s.id &&
                    same(o.history.value(kColor), color) && same(o.history.value(kShape), shape));
  }
  std::string noun = shape ? words.word_for("shape", *shape) : "";
  if (noun.empty()) noun = shape ? *shape : "thing";
  std::string sized = size ? words.word_for("size", *size) : "";
  if (sized.empty() && size) sized = *size;
  return "the " + (twin && size ? sized + " " : "") + (color ? *color + " " : "") + noun;
}

std::string join(const std::vector<std::string>& parts, const char* last) {
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    out += (i == 0 ? "" : i + 1 == parts.size() ? last : ", ") + parts[i];
  }
  return out;
}

}  // namespace osm::behaviors
