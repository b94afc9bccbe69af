// thesis §3.2: the handle a behavior function gets to its own process — its bindings, the
// belief context, and the operations a process may perform (write to the histories of the
// schemas it is bound to, spawn processes it owns, request new schemas, cancel itself).
// A handle holds ids, never references, so it stays safe across rebinding and deletion.
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "engine/base/ids.hpp"
#include "engine/base/time.hpp"
#include "engine/base/value.hpp"
#include "engine/belief/field.hpp"
#include "engine/belief/schema.hpp"

namespace osm {

class Engine;
class BeliefContext;
struct Process;

class ProcessRef {
 public:
  ProcessRef(Engine& engine, ProcessId id) : engine_(&engine), id_(id) {}

  ProcessId id() const { return id_; }
  Engine& engine() const { return *engine_; }
  const Process& process() const;
  Tick now() const;
  const BeliefContext& belief() const;

  // The schema bound to a slot (by index or by name); kNoSchema if unbound.
  SchemaId binding(std::size_t slot) const;
  SchemaId binding(std::string_view slot) const;

  // thesis §3.3.1: a bound process writes only to the histories of the schemas it is bound to;
  // an unbound process (a class with no slots) writes to its own. Anything else throws
  // PermissionError, which fails the process.
  // The value is of the field's type (engine/belief/field.hpp's WritableAs).
  template <FieldValue T, class U>
  requires WritableAs<T, U>
  void write(SchemaId schema, Field<T> field, U&& value,
             std::optional<double> confidence = std::nullopt) const {
    write_value(schema, field.name, Value(T(std::forward<U>(value))), confidence);
  }
  template <FieldValue T, class U>
  requires WritableAs<T, U>
  void write_own(Field<T> field, U&& value, std::optional<double> confidence = std::nullopt) const {
    write_own_value(field.name, Value(T(std::forward<U>(value))), confidence);
  }
  // thesis §4.6: a tracker that lost its object says so — the vector field holds "unknown".
  void write_unknown(SchemaId schema, Field<Vector> field) const {
    write_value(schema, field.name, Value(std::string("unknown")), std::nullopt);
  }

  // A process owned by this one: it is cancelled when this one finishes.
  ProcessId spawn(std::string_view class_name, std::vector<SchemaId> bindings = {},
                  double priority = 0.0) const;
  // thesis §3.3.1 "New Schema Creation".
  SchemaId request_schema(SchemaType type, std::string label,
                          std::string_view coordination_class) const;

  // Self-cancellation: takes effect when the behavior next suspends.
  void cancel(std::string reason = "cancelled") const;

 private:
  void write_value(SchemaId schema, std::string_view field, Value value,
                   std::optional<double> confidence) const;
  void write_own_value(std::string_view field, Value value, std::optional<double> confidence) const;

  Engine* engine_;
  ProcessId id_;
};

}  // namespace osm
