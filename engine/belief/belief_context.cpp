// thesis §3.3.1 — see belief_context.hpp.
#include "engine/belief/belief_context.hpp"

namespace osm {

const char* to_string(SchemaType t) {
  switch (t) {
    case SchemaType::Object: return "object";
    case SchemaType::Location: return "location";
    case SchemaType::Body: return "body";
    case SchemaType::Reference: return "reference";
  }
  return "?";
}

Schema& BeliefContext::add_schema(SchemaType type, std::string label, Tick now) {
  const SchemaId id = next_schema_++;
  Schema& s = schemas_[id];
  s.id = id;
  s.type = type;
  s.label = std::move(label);
  s.created_at = now;
  return s;
}

Schema* BeliefContext::schema(SchemaId id) {
  auto it = schemas_.find(id);
  return it == schemas_.end() ? nullptr : &it->second;
}

const Schema* BeliefContext::schema(SchemaId id) const {
  auto it = schemas_.find(id);
  return it == schemas_.end() ? nullptr : &it->second;
}

const InteractionHistory* BeliefContext::unbound_history(ProcessId process) const {
  auto it = unbound_.find(process);
  return it == unbound_.end() ? nullptr : &it->second;
}

const InteractionHistory* BeliefContext::class_history(ClassId cls) const {
  auto it = by_class_.find(cls);
  return it == by_class_.end() ? nullptr : &it->second;
}

}  // namespace osm
