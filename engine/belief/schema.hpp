// thesis §3.3.1, §3.3.3: a schema — an object, a location or a part of the robot's body — is
// the set of behavior processes bound to it, its coordination process and its interaction
// history. A reference schema (§3.5.1) stands in for an object schema not yet identified: its
// coordinator is a reference process, processes bind to it as if it were an object, and when
// it resolves they are rebound to the referent (Engine::resolve_reference).
#pragma once
#include <set>
#include <string>

#include "engine/base/ids.hpp"
#include "engine/base/time.hpp"
#include "engine/belief/history.hpp"

namespace osm {

enum class SchemaType : std::uint8_t { Object, Location, Body, Reference };

const char* to_string(SchemaType t);

struct Schema {
  SchemaId id = kNoSchema;
  SchemaType type = SchemaType::Object;
  std::string label;                   // e.g. "obj", "arm.forearm", "left-of"
  ProcessId coordinator = kNoProcess;  // permanently bound coordination process
  std::set<ProcessId> processes;       // every live process bound to it, coordinator included
  InteractionHistory history;
  Tick created_at = 0;
};

}  // namespace osm
