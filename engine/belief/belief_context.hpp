// thesis §3.3.1: the belief context C = (S, B_u, H_s, H_u, H_p) — schemas, and the interaction
// histories of schemas, of unbound processes and of plan-fragment classes. This is the data;
// the Engine owns it, enforces who may write where, and traces every change.
#pragma once
#include <map>

#include "engine/base/ids.hpp"
#include "engine/belief/history.hpp"
#include "engine/belief/schema.hpp"

namespace osm {

class BeliefContext {
 public:
  Schema& add_schema(SchemaType type, std::string label, Tick now);
  void remove_schema(SchemaId id) { schemas_.erase(id); }

  Schema* schema(SchemaId id);
  const Schema* schema(SchemaId id) const;
  const std::map<SchemaId, Schema>& schemas() const { return schemas_; }

  InteractionHistory& unbound_history(ProcessId process) { return unbound_[process]; }
  const InteractionHistory* unbound_history(ProcessId process) const;
  const std::map<ProcessId, InteractionHistory>& unbound_histories() const { return unbound_; }

  InteractionHistory& class_history(ClassId cls) { return by_class_[cls]; }
  const InteractionHistory* class_history(ClassId cls) const;

 private:
  SchemaId next_schema_ = 1;
  std::map<SchemaId, Schema> schemas_;               // ordered: iteration order is id order
  std::map<ProcessId, InteractionHistory> unbound_;  // H_u
  std::map<ClassId, InteractionHistory> by_class_;   // H_p
};

}  // namespace osm
