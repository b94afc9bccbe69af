// thesis §3.2 — a behavior's handle to its own process; see process_ref.hpp.
#include "engine/core/process_ref.hpp"

#include <stdexcept>

#include "engine/base/errors.hpp"
#include "engine/core/engine.hpp"

namespace osm {

const Process& ProcessRef::process() const {
  const Process* p = engine_->process(id_);
  if (p == nullptr) throw LogicError("process " + std::to_string(id_) + " is gone");
  return *p;
}

Tick ProcessRef::now() const { return engine_->now(); }
const BeliefContext& ProcessRef::belief() const { return engine_->belief(); }

SchemaId ProcessRef::binding(std::size_t slot) const {
  const Process& p = process();
  return slot < p.bindings.size() ? p.bindings[slot] : kNoSchema;
}

SchemaId ProcessRef::binding(std::string_view slot) const {
  const Process& p = process();
  auto index = p.cls->slot_index(slot);
  if (!index) throw LogicError("no binding slot '" + std::string(slot) + "'");
  return p.bindings[*index];
}

void ProcessRef::write_value(SchemaId schema, std::string_view field, Value value,
                             std::optional<double> confidence) const {
  engine_->write(id_, schema, field, std::move(value), confidence);
}

void ProcessRef::write_own_value(std::string_view field, Value value,
                                 std::optional<double> confidence) const {
  engine_->write_own(id_, field, std::move(value), confidence);
}

ProcessId ProcessRef::spawn(std::string_view class_name, std::vector<SchemaId> bindings,
                            double priority) const {
  return engine_->instantiate(class_name, std::move(bindings), priority, id_);
}

SchemaId ProcessRef::request_schema(SchemaType type, std::string label,
                                    std::string_view coordination_class) const {
  return engine_->create_schema(type, std::move(label), coordination_class, id_);
}

void ProcessRef::cancel(std::string reason) const { engine_->cancel(id_, std::move(reason)); }

}  // namespace osm
