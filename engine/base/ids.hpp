// Identifiers of behavior processes, schemas, behavior classes and resources. 0 means "none"
// for processes and schemas, so an unbound slot or an absent owner is simply 0.
#pragma once
#include <cstdint>

namespace osm {

using ProcessId = std::uint32_t;
using SchemaId = std::uint32_t;
using ClassId = std::uint32_t;
using ResourceId = std::uint16_t;

constexpr ProcessId kNoProcess = 0;
constexpr SchemaId kNoSchema = 0;

}  // namespace osm
